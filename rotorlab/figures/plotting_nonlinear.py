"""Matplotlib figures of the nonlinear instruments: bifurcation diagrams, spectra, cascades, orbits.

The result objects call these from their ``.plot()`` methods (imported lazily, so
that computing never needs matplotlib). Every function takes an optional ``ax``
and returns the axes it drew on.
"""
from __future__ import annotations

import numpy as np

from ..classify import Motion
from .plotting import _axes, plot_orbit  # noqa: F401  (plot_orbit: the orbit of any response)

#: Colour of each kind of motion in the book's figures and explorers: the Okabe-Ito palette, told
#: apart with red-green colour blindness too (tests/test_accessibility.py simulates it).
KIND_COLORS = {Motion.PERIODIC: "#0072B2", Motion.QUASI_PERIODIC: "#E69F00", Motion.VC_QUASI_PERIODIC: "#009E73",
               Motion.CHAOTIC: "#D55E00", Motion.INDETERMINATE: "#000000", Motion.UNSETTLED: "#CC79A7"}
#: Marker of each kind (matplotlib), so that the kinds differ by shape as well as colour; all filled.
KIND_MARKERS = {Motion.PERIODIC: "o", Motion.QUASI_PERIODIC: "s", Motion.VC_QUASI_PERIODIC: "D",
                Motion.CHAOTIC: "^", Motion.INDETERMINATE: "P", Motion.UNSETTLED: "v"}
#: The same shapes by their Bokeh names (the explorers).
KIND_MARKERS_BOKEH = {Motion.PERIODIC: "circle", Motion.QUASI_PERIODIC: "square", Motion.VC_QUASI_PERIODIC: "diamond",
                      Motion.CHAOTIC: "triangle", Motion.INDETERMINATE: "plus", Motion.UNSETTLED: "inverted_triangle"}
#: Up and down sweeps of a ``sweep="both"`` diagram (Okabe-Ito blue and vermillion).
SWEEP_COLORS = {"up": "#0072B2", "down": "#D55E00"}

_UNITS = {"speed": "rad/s", "contact_stiffness": "N/m$^{1.5}$", "clearance": "m", "H": "",
          "n_balls": ""}


def _parameter_label(name):
    unit = _UNITS.get(name, "")
    return name.replace("_", " ") + (f" ({unit})" if unit else "")


def plot_bifurcation(bif, part: str, direction: str, ax=None, color_by_kind: bool = True,
                     marker_size: float = 1.5, scale: float = 1e6, legend: bool = True):
    """Poincare points against the swept value, as the paper draws its bifurcation diagrams.

    Parameters
    ----------
    bif : Bifurcation
    part, direction : str
    color_by_kind : bool
        Colour and mark each value by its motion class (:data:`KIND_COLORS`, :data:`KIND_MARKERS`);
        a ``sweep="both"`` result is drawn instead as up (blue) and down (vermillion) sweeps.
    scale : float
        Multiplier of the displacements (default 1e6: micrometres).
    """
    ax = _axes(ax)
    sweeps = [(bif, SWEEP_COLORS["up"], "up")] + ([(bif.down, SWEEP_COLORS["down"], "down")]
                                                  if bif.down is not None else [])
    n_pts = bif.points[part][direction].shape[1]
    for b, color, name in sweeps:
        pts = b.points[part][direction] * scale
        x = np.repeat(b.values, n_pts)
        if color_by_kind and b.down is None and len(sweeps) == 1:
            kinds = np.repeat([m.kind for m in b.motions[part]], n_pts)
            for kind, c in KIND_COLORS.items():
                sel = kinds == kind
                if np.any(sel):
                    # a filled shape of the point marker's size (matplotlib's "." is half an "o")
                    ax.plot(x[sel], pts.ravel()[sel], KIND_MARKERS[kind], ms=marker_size / 2, mew=0, color=c,
                            label=kind, ls="")
        else:
            ax.plot(x, pts.ravel(), ".", ms=marker_size, color=color, label=f"{name} sweep", alpha=0.7)
    ax.set_xlabel(_parameter_label(bif.parameter))
    unit = "µm" if scale == 1e6 else ("m" if scale == 1 else f"x{scale:g}")
    ax.set_ylabel(f"{part} {direction} ({unit})")
    if legend:
        ax.legend(markerscale=6, fontsize=8, loc="best")
    return ax


def plot_spectrum(spec, ax=None, max_order: float = 5.0, log: bool = True, scale: float = 1e6,
                  peaks: int = 0):
    """Amplitude against order ``f / f_r``; ``peaks`` labels the largest lines."""
    ax = _axes(ax)
    sel = spec.order <= max_order
    amp = spec.amplitude[sel] * scale
    (ax.semilogy if log else ax.plot)(spec.order[sel], amp, lw=0.8)
    for pk in spec.peaks(max_order=max_order, max_peaks=peaks) if peaks else []:
        ax.annotate(f"{pk.order:.2f}", (pk.order, pk.amplitude * scale), fontsize=7, ha="center",
                    xytext=(0, 3), textcoords="offset points")
    ax.set_xlabel("frequency / rotation frequency $f/f_r$")
    ax.set_ylabel(f"amplitude ({'µm' if scale == 1e6 else 'signal units'})")
    if spec.label:
        ax.set_title(spec.label, fontsize=9)
    return ax


def plot_directional_spectrum(dspec, ax=None, max_order: float = 5.0, log: bool = True, scale: float = 1e6):
    """The full spectrum: forward whirl at positive orders, backward whirl mirrored to negative ones."""
    ax = _axes(ax)
    fwd, bwd = dspec.forward, dspec.backward
    sel = fwd.order <= max_order
    plot = ax.semilogy if log else ax.plot
    plot(fwd.order[sel], fwd.amplitude[sel] * scale, lw=0.8, color="#0072B2", label="forward")
    plot(-bwd.order[sel], bwd.amplitude[sel] * scale, lw=0.8, color="#D55E00", ls="--", label="backward")
    ax.axvline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel("whirl frequency / rotation frequency $f/f_r$ (backward < 0 < forward)")
    ax.set_ylabel(f"radius ({'µm' if scale == 1e6 else 'signal units'})")
    ax.legend(fontsize=8, loc="best")
    return ax


def plot_waterfall(cascade, ax=None, scale: float = 1e6, max_order: float = None):
    """3-D spectrum cascade: one spectrum line per swept value."""
    ax = _axes(ax, projection="3d", figsize=(7.0, 5.0))
    sel = np.ones(cascade.orders.size, bool) if max_order is None else cascade.orders <= max_order
    for v, amp in zip(cascade.values, cascade.amplitude):
        ax.plot(cascade.orders[sel], np.full(sel.sum(), v), amp[sel] * scale, lw=0.6, color="tab:blue")
    ax.set_xlabel("$f/f_r$")
    ax.set_ylabel(_parameter_label(cascade.parameter))
    ax.set_zlabel("amplitude (µm)" if scale == 1e6 else "amplitude")
    return ax


def plot_poincare(samples, ax=None, scale: float = 1e6, labels=("x", "y"), **kw):
    """Poincare section: the first two columns of ``samples`` as points."""
    ax = _axes(ax, figsize=(4.5, 4.5))
    s = np.asarray(samples) * scale
    ax.plot(s[:, 0], s[:, 1], ".", ms=kw.pop("ms", 3), **kw)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    return ax
