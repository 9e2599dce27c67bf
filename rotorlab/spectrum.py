"""Spectra on an axis of rotation orders, peak lists, spectrum cascades and orbits.

A rotor response is read against its rotation frequency ``f_r = Omega / 2 pi``:
the frequency axis of a :class:`Spectrum` is also available as ``order = f / f_r``,
so that a half-frequency whirl sits at 0.5 and the varying-compliance (VC)
frequency of the paper's bearing at ``N_b R_i / (R_i + R_o) = 2.83``.

The amplitude is the single-sided amplitude of each sinusoid (a signal
``a cos(2 pi f t)`` with ``f`` on a bin shows ``a`` at ``f``), computed with a
periodic Hann window (or none) and corrected for the window's coherent gain.
A record of ``n`` whole revolutions has bins at multiples of ``f_r / n``.

Examples
--------
>>> import numpy as np
>>> dt = 2 * np.pi / 64                       # 64 samples per revolution of f_r = 1/(2 pi)
>>> t = np.arange(100 * 64) * dt
>>> s = amplitude_spectrum(2e-5 * np.cos(t) + 5e-6 * np.cos(0.5 * t), dt, 1 / (2 * np.pi))
>>> [(round(p.order, 3), round(p.amplitude * 1e6, 2)) for p in s.peaks()]
[(0.5, 5.0), (1.0, 20.0)]
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import _checks
from .response import Orbit

WINDOWS = ("hann", "rect")


@dataclass(frozen=True)
class Peak:
    """One spectral line: ``order = frequency / f_r``, ``frequency`` in Hz, ``amplitude`` in signal units."""

    order: float
    frequency: float
    amplitude: float


@dataclass(frozen=True)
class Spectrum:
    """Single-sided amplitude spectrum of a signal, with its rotation frequency.

    Attributes
    ----------
    frequency : ndarray
        Bin frequencies, Hz (from 0).
    amplitude : ndarray
        Amplitude of each bin, signal units.
    rotation_frequency : float
        ``f_r``, Hz.
    label : str
        What was analysed (e.g. ``"disc1 x"``).
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    rotation_frequency: float
    label: str = ""

    @property
    def order(self) -> np.ndarray:
        """Frequency axis in multiples of ``f_r``."""
        return self.frequency / self.rotation_frequency

    @property
    def resolution(self) -> float:
        """Bin spacing, Hz."""
        return float(self.frequency[1] - self.frequency[0])

    def peaks(self, threshold: float = 0.01, max_order: float = None, max_peaks: int = None) -> list:
        """Spectral lines: local maxima at least ``threshold`` times the largest (DC excluded).

        The frequency and amplitude of each line are refined by a parabola through
        the log amplitudes of the three bins around the maximum.

        Parameters
        ----------
        threshold : float
            Relative level in ``(0, 1]``.
        max_order : float, optional
            Ignore lines above this order.
        max_peaks : int, optional
            Keep only the largest ones.

        Returns
        -------
        list of Peak
            Sorted by frequency.
        """
        threshold = _checks.in_range("threshold", threshold, 0.0, 1.0, low_open=True)
        a = self.amplitude
        if a.size < 3:
            return []
        top = np.max(a[1:])
        if top == 0.0:
            return []
        k = np.arange(1, a.size - 1)
        is_max = (a[k] > a[k - 1]) & (a[k] >= a[k + 1]) & (a[k] >= threshold * top)
        peaks = []
        for b in k[is_max]:
            la, lb, lc = np.log(np.maximum(a[b - 1:b + 2], top * 1e-300))
            den = la - 2.0 * lb + lc
            delta = 0.5 * (la - lc) / den if den < 0.0 else 0.0
            f = (b + delta) * self.resolution
            amp = math.exp(lb - 0.25 * (la - lc) * delta)
            if max_order is None or f / self.rotation_frequency <= max_order:
                peaks.append(Peak(float(f / self.rotation_frequency), float(f), float(amp)))
        if max_peaks is not None:
            peaks = sorted(peaks, key=lambda p: -p.amplitude)[:_checks.integer("max_peaks", max_peaks, minimum=1)]
        return sorted(peaks, key=lambda p: p.frequency)

    def line_fraction(self, orders, halfwidth: int = 3, max_order: float = None) -> float:
        """Share of the signal's power (DC excluded) within ``halfwidth`` bins of the given orders.

        Parameters
        ----------
        orders : array_like
            Line positions in multiples of ``f_r`` (e.g. :func:`combination_orders`).
        halfwidth : int
            Bins each side of a line (>= 0); 3 holds a Hann-windowed line's leakage.
        max_order : float, optional
            Only count power up to this order.
        """
        orders = _checks.finite_array("orders", orders, ndim=1)
        halfwidth = _checks.integer("halfwidth", halfwidth, minimum=0)
        o = self.order
        keep = o > 0.0 if max_order is None else (o > 0.0) & (o <= max_order)
        power = self.amplitude ** 2
        total = np.sum(power[keep])
        if total == 0.0 or orders.size == 0:
            return 1.0 if total == 0.0 else 0.0
        width = (halfwidth + 0.5) * self.resolution / self.rotation_frequency
        near = np.min(np.abs(o[:, None] - orders[None, :]), axis=1) <= width
        return float(np.sum(power[keep & near]) / total)

    def plot(self, ax=None, max_order: float = 5.0, **kw):
        """Amplitude against order; see :func:`rotorlab.figures.plotting_nonlinear.plot_spectrum`."""
        from .figures.plotting_nonlinear import plot_spectrum

        return plot_spectrum(self, ax=ax, max_order=max_order, **kw)


def _window(name, n):
    _checks.choice("window", name, set(WINDOWS))
    return _window_of_length(name, int(n))


@functools.lru_cache(maxsize=16)
def _window_of_length(name, n):
    """The window's samples, computed once per length (a classification reads the same lengths
    again and again); read-only, so no caller can change the shared copy."""
    w = np.ones(n) if name == "rect" else 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(n) / n)
    w.flags.writeable = False
    return w


def amplitude_spectrum(signal, dt: float, rotation_frequency: float, window: str = "hann",
                       remove_mean: bool = True, label: str = "") -> Spectrum:
    """Windowed FFT of a uniformly sampled signal, as single-sided amplitudes.

    Parameters
    ----------
    signal : array_like, shape (n,)
        Samples, n >= 8. A record of whole periods of ``f_r`` puts ``f_r`` on a bin.
    dt : float
        Sampling interval, s (> 0).
    rotation_frequency : float
        ``f_r``, Hz (> 0); sets the order axis.
    window : {"hann", "rect"}
    remove_mean : bool
        Subtract the mean first (the static deflection would otherwise leak).
    label : str

    Returns
    -------
    Spectrum

    Examples
    --------
    >>> t = np.arange(256) / 256.0
    >>> s = amplitude_spectrum(np.cos(2 * np.pi * 8 * t), 1 / 256.0, 4.0)
    >>> float(s.order[np.argmax(s.amplitude)]), round(float(s.amplitude.max()), 12)
    (2.0, 1.0)
    """
    x = _checks.finite_array("signal", signal, ndim=1)
    if x.size < 8:
        raise ValueError(f"signal must hold at least 8 samples, got {x.size}")
    dt = _checks.positive("dt", dt, "s")
    f_r = _checks.positive("rotation_frequency", rotation_frequency, "Hz")
    if remove_mean:
        x = x - np.mean(x)
    w = _window(window, x.size)
    X = np.fft.rfft(x * w)
    amp = np.abs(X) / np.sum(w)
    amp[1:] *= 2.0
    if x.size % 2 == 0:
        amp[-1] /= 2.0
    return Spectrum(np.fft.rfftfreq(x.size, dt), amp, f_r, label)


def _whole_revolutions(resp, x):
    """The last whole revolutions of a continuous record (so that ``f_r`` is on a bin)."""
    per_rev = resp.steps_per_rev / resp.decimate
    if per_rev == int(per_rev) and x.size >= per_rev:
        n = int(x.size // per_rev * per_rev)
        return x[x.size - n:]
    return x


def spectrum(resp, part: str, direction: str = "x", window: str = "hann") -> Spectrum:
    """Spectrum of one displacement of a :class:`rotorlab.TimeResponse`, on the order axis.

    Parameters
    ----------
    resp : TimeResponse
    part : str
        A recorded part (``"disc1"``, ``"bearing1"``, ``"ring1"`` ...).
    direction : str
        ``"x"``, ``"y"`` (or a rotation of a shaft node).
    window : {"hann", "rect"}

    Returns
    -------
    Spectrum
        Over the last whole revolutions of the continuous record (resolution ``f_r / n_rev``).

    Examples
    --------
    >>> import rotorlab as rl
    >>> resp = rl.simulate(rl.paper_rotor("table1", eccentricity=2e-5), 600.0, revolutions=60,
    ...                    discard=40, record=["disc1"])
    >>> s = rl.spectrum(resp, "disc1", "x")
    >>> round(s.peaks(threshold=0.5)[0].order, 3)
    1.0
    """
    x = _whole_revolutions(resp, resp.displacement(part, direction))
    dt = resp.dt * resp.decimate
    return amplitude_spectrum(x, dt, resp.speed / (2.0 * math.pi), window, label=f"{part} {direction}")


class WhirlRadii(NamedTuple):
    """An elliptic orbit split into a forward and a backward circle: their radii, m.

    ``x + i y = W_f e^{i w t} + W_b e^{-i w t}``; ``forward = |W_f|``, ``backward = |W_b|``
    (arrays when the orbit is given at several speeds).
    """

    forward: float
    backward: float

    @property
    def whirl(self) -> str:
        """``"forward"`` when the forward circle is the larger (or equal), else ``"backward"``."""
        if np.ndim(self.forward):
            raise ValueError("whirl needs one orbit (scalar radii), got arrays: compare forward and backward instead")
        return "forward" if self.forward >= self.backward else "backward"


def whirl_radii(X, Y) -> WhirlRadii:
    """The forward and backward circles of the orbit ``x = Re(X e^{i w t})``, ``y = Re(Y e^{i w t})``.

    Writing the cosines as exponentials, ``x + i y = (X + i Y)/2 e^{i w t} + (X* + i Y*)/2 e^{-i w t}``:
    the radii are ``|X + i Y| / 2`` (forward, in the sense of rotation, x towards y) and
    ``|conj(X) + i conj(Y)| / 2`` (backward). The same split is what :func:`directional_spectrum`
    finds at a line of the full spectrum. ``X, Y`` may be the complex amplitudes of an unbalance
    response or two entries of a mode shape.

    Parameters
    ----------
    X, Y : complex or array_like of complex
        Complex amplitudes of ``x`` and ``y``, m (finite; equal shapes).

    Returns
    -------
    WhirlRadii
        ``(forward, backward)``, m; ``.whirl`` names the larger.

    Examples
    --------
    >>> r = whirl_radii(2e-5, -1e-5j)      # x = 2e-5 cos wt, y = 1e-5 sin wt: forward
    >>> round(float(r.forward) * 1e6, 6), round(float(r.backward) * 1e6, 6), r.whirl
    (15.0, 5.0, 'forward')
    >>> whirl_radii(1.0, 1.0j).whirl       # y = -sin: the same ellipse the other way round
    'backward'
    """
    Xa, Ya = np.asarray(X), np.asarray(Y)
    if Xa.shape != Ya.shape:
        raise ValueError(f"X and Y must have the same shape, got {Xa.shape} and {Ya.shape}")
    for name, v in (("X", Xa), ("Y", Ya)):
        if not np.issubdtype(v.dtype, np.number) or np.issubdtype(v.dtype, np.bool_) or not np.all(np.isfinite(v)):
            raise ValueError(f"{name} must be finite (complex) amplitudes in m, got {v!r}")
    return WhirlRadii(abs(X + 1j * Y) / 2, abs(np.conj(X) + 1j * np.conj(Y)) / 2)


@dataclass(frozen=True)
class DirectionalSpectrum:
    """The full (directional) spectrum of an orbit: forward and backward whirl apart.

    The complex displacement ``z = x + i y`` of a point that whirls forward (in the sense of
    rotation, x towards y) on a circle of radius ``a`` at ``f`` is ``a exp(+2 pi i f t)``, and
    one that whirls backward is ``a exp(-2 pi i f t)``. The FFT of ``z`` therefore puts forward
    whirl at positive and backward whirl at negative frequencies. An ellipse is the sum of a
    forward and a backward circle: a straight-line motion ``x = a cos(2 pi f t)`` shows ``a/2``
    in each.

    Attributes
    ----------
    forward : Spectrum
        Radii of the forward circular components, m, over frequencies from 0 (Hz).
    backward : Spectrum
        Radii of the backward circular components, m, over the same frequencies.
    """

    forward: Spectrum
    backward: Spectrum

    def whirl(self, order: float, *, halfwidth: int = 2) -> str:
        """``"forward"`` or ``"backward"``: which component is the larger at ``order`` (± ``halfwidth`` bins).

        Examples
        --------
        >>> dt = 2 * np.pi / 64
        >>> t = np.arange(64 * 64) * dt
        >>> x, y = np.cos(t) + 0.3 * np.cos(0.4 * t), np.sin(t) - 0.3 * np.sin(0.4 * t)
        >>> d = directional_spectrum(x, y, dt, 1 / (2 * np.pi))
        >>> d.whirl(1.0), d.whirl(0.4)
        ('forward', 'backward')
        """
        order = _checks.positive("order", order)
        halfwidth = _checks.integer("halfwidth", halfwidth, minimum=0)
        k = int(np.argmin(np.abs(self.forward.order - order)))
        window = slice(max(k - halfwidth, 0), k + halfwidth + 1)
        fwd = float(self.forward.amplitude[window].max())
        bwd = float(self.backward.amplitude[window].max())
        return "forward" if fwd >= bwd else "backward"

    def radii(self, order: float) -> WhirlRadii:
        """The forward and backward radii (m) at the bin nearest to ``order``.

        Examples
        --------
        >>> dt = 2 * np.pi / 64
        >>> t = np.arange(64 * 64) * dt
        >>> d = directional_spectrum(2e-5 * np.cos(t), 1e-5 * np.sin(t), dt, 1 / (2 * np.pi))
        >>> r = d.radii(1.0)
        >>> round(r.forward * 1e6, 9), round(r.backward * 1e6, 9), r.whirl
        (15.0, 5.0, 'forward')
        """
        order = _checks.positive("order", order)
        k = int(np.argmin(abs(self.forward.order - order)))
        return WhirlRadii(float(self.forward.amplitude[k]), float(self.backward.amplitude[k]))

    def band_radii(self, order: float, *, relative_width: float) -> WhirlRadii:
        """The rms forward and backward radii (m) of the lines within ``order (1 ± relative_width)``.

        A line that wanders a little with the amplitude (a nonlinear mode) or falls between bins
        still counts whole: ``sqrt(sum a_k^2)`` over the band, forward and backward apart.

        Parameters
        ----------
        order : float
            Centre of the band, orders of ``f_r`` (> 0).
        relative_width : float
            Half-width of the band as a fraction of ``order`` (0 < width < 1).

        Examples
        --------
        >>> dt = 2 * np.pi / 64
        >>> t = np.arange(64 * 64) * dt
        >>> x, y = np.cos(t) + 0.3 * np.cos(0.4 * t), np.sin(t) - 0.3 * np.sin(0.4 * t)
        >>> b = directional_spectrum(x, y, dt, 1 / (2 * np.pi)).band_radii(0.4, relative_width=0.05)
        >>> b.whirl, bool(b.backward > 100 * b.forward)
        ('backward', True)
        """
        order = _checks.positive("order", order)
        width = _checks.in_range("relative_width", relative_width, 0.0, 1.0, low_open=True, high_open=True)
        sel = abs(self.forward.order / order - 1) < width
        return WhirlRadii(float(np.sqrt(np.sum(self.forward.amplitude[sel] ** 2))),
                          float(np.sqrt(np.sum(self.backward.amplitude[sel] ** 2))))

    def plot(self, ax=None, max_order: float = 5.0, **kw):
        """Forward whirl to the right, backward to the left (``rotorlab.figures.plotting_nonlinear``)."""
        from .figures.plotting_nonlinear import plot_directional_spectrum
        return plot_directional_spectrum(self, ax=ax, max_order=max_order, **kw)


def directional_spectrum(x, y, dt: float, rotation_frequency: float, *, window: str = "hann",
                         remove_mean: bool = True, label: str = "") -> DirectionalSpectrum:
    """The full spectrum of an orbit ``(x, y)``: the FFT of ``x + i y``, forward and backward whirl apart.

    Parameters
    ----------
    x, y : array_like, shape (n,)
        The two displacements of one point, m, uniformly sampled, n >= 8, equal lengths.
    dt : float
        Sampling interval, s (> 0).
    rotation_frequency : float
        ``f_r``, Hz (> 0); sets the order axis.
    window : {"hann", "rect"}
    remove_mean : bool
        Subtract the mean orbit centre first (the static deflection would otherwise leak).
    label : str

    Returns
    -------
    DirectionalSpectrum
        Radii of the forward and backward circular components (the window's coherent gain
        corrected, so a circle of radius ``a`` on a bin shows ``a``).

    Examples
    --------
    >>> dt = 2 * np.pi / 64                       # f_r = 1/(2 pi), 64 samples per revolution
    >>> t = np.arange(100 * 64) * dt
    >>> x, y = 2e-5 * np.cos(t), 1e-5 * np.sin(t)  # an ellipse whirling forward at 1x
    >>> d = directional_spectrum(x, y, dt, 1 / (2 * np.pi))
    >>> k = int(np.argmin(abs(d.forward.order - 1.0)))
    >>> round(float(d.forward.amplitude[k]) * 1e6, 3), round(float(d.backward.amplitude[k]) * 1e6, 3)  # (a+b)/2, (a-b)/2
    (15.0, 5.0)
    """
    xs = _checks.finite_array("x", x, ndim=1)
    ys = _checks.finite_array("y", y, ndim=1)
    if xs.size != ys.size:
        raise ValueError(f"x and y must have the same length, got {xs.size} and {ys.size}")
    if xs.size < 8:
        raise ValueError(f"x and y must hold at least 8 samples, got {xs.size}")
    dt = _checks.positive("dt", dt, "s")
    f_r = _checks.positive("rotation_frequency", rotation_frequency, "Hz")
    z = xs + 1j * ys
    if remove_mean:
        z = z - np.mean(z)
    w = _window(window, z.size)
    Z = np.fft.fft(z * w) / np.sum(w)
    n = z.size
    n_pos = n // 2 + 1                              # bins 0 .. floor(n/2), as rfft
    frequency = np.arange(n_pos) / (n * dt)
    forward = np.abs(Z[:n_pos])
    backward = np.abs(np.concatenate(([Z[0]], Z[::-1][:n_pos - 1])))   # bin -k is Z[n-k]
    return DirectionalSpectrum(Spectrum(frequency, forward, f_r, f"{label} forward".strip()),
                               Spectrum(frequency, backward, f_r, f"{label} backward".strip()))


def response_directional_spectrum(resp, part: str, *, window: str = "hann") -> DirectionalSpectrum:
    """The full spectrum of one part's orbit in a :class:`rotorlab.TimeResponse` (last whole revolutions).

    Examples
    --------
    >>> import rotorlab as rl
    >>> resp = rl.simulate(rl.paper_rotor("table1", eccentricity=2e-5), 600.0, revolutions=60,
    ...                    discard=40, record=["disc1"])
    >>> rl.response_directional_spectrum(resp, "disc1").whirl(1.0)   # unbalance drives forward whirl
    'forward'
    """
    x = _whole_revolutions(resp, resp.displacement(part, "x"))
    y = _whole_revolutions(resp, resp.displacement(part, "y"))
    return directional_spectrum(x, y, resp.dt * resp.decimate, resp.speed / (2.0 * math.pi), window=window,
                                label=part)


def synchronous_amplitude(resp, part: str, direction: str = "x") -> complex:
    """The complex amplitude ``X`` of the 1x motion ``Re(X e^{i Omega t})`` of a response, fitted by least squares, m.

    Over all recorded samples, ``x(t) ~ a cos(Omega t) - b sin(Omega t)`` with ``X = a + i b``:
    ``|X|`` is the synchronous amplitude and ``-arg X`` the phase lag behind the unbalance force
    (90 degrees at the critical speed of a damped linear rotor). On a steady linear orbit the fit
    is exact; a static offset or other frequencies leave their own part of the residual.

    Parameters
    ----------
    resp : TimeResponse
        A run; its ``speed`` sets ``Omega``.
    part : str
        A recorded part (``"disc"``, ``"disc1"``, ...).
    direction : {"x", "y"}

    Returns
    -------
    complex

    Examples
    --------
    >>> import rotorlab as rl
    >>> rotor = rl.paper_jeffcott(bearing=None, gravity=0.0)
    >>> speed = rotor.critical_speeds()[0]
    >>> resp = rl.simulate(rotor, speed, revolutions=200, discard=190)
    >>> X = synchronous_amplitude(resp, "disc")
    >>> bool(abs(np.degrees(-np.angle(X)) - 90.0) < 1.0)    # about 90 degrees behind at the critical speed
    True
    """
    direction = _checks.choice("direction", direction, ("x", "y"))
    t = resp.t
    A = np.column_stack([np.cos(resp.speed * t), -np.sin(resp.speed * t)])
    c, *_ = np.linalg.lstsq(A, resp.displacement(part, direction), rcond=None)
    return complex(c[0] + 1j * c[1])


def combination_orders(ratios, max_combination: int = 2, max_order: float = 10.0) -> np.ndarray:
    """Orders ``|m + n_1 r_1 + n_2 r_2 + ...|`` for integers ``m`` and ``|n_k| <= max_combination``.

    With ``ratios = [vc_ratio]`` these are the lines of a response driven only by the
    rotation and the varying compliance: ``m f_r + n f_vc``.

    Examples
    --------
    >>> [round(float(o), 3) for o in combination_orders([2.8266], 1, 2.0)]
    [0.0, 0.173, 0.827, 1.0, 1.173, 1.827, 2.0]
    """
    r = _checks.finite_array("ratios", ratios, ndim=1)
    nmax = _checks.integer("max_combination", max_combination, minimum=0)
    max_order = _checks.positive("max_order", max_order)
    grids = np.meshgrid(*[np.arange(-nmax, nmax + 1)] * r.size, indexing="ij")
    shifts = np.sum([g.ravel() * rk for g, rk in zip(grids, r)], axis=0) if r.size else np.zeros(1)
    m = np.arange(-math.ceil(max_order + np.max(np.abs(shifts))) - 1,
                  math.ceil(max_order + np.max(np.abs(shifts))) + 2)
    o = np.abs(m[:, None] + np.asarray(shifts)[None, :]).ravel()
    o = np.unique(np.round(o[o <= max_order], 12))
    return o


def orbit(resp, part: str, revolutions: int = None) -> Orbit:
    """Axis trajectory of ``part`` over the last ``revolutions`` of the record (default all):
    ``resp.orbit(part, revolutions=...)`` as a function (:meth:`rotorlab.TimeResponse.orbit`).

    Examples
    --------
    >>> import rotorlab as rl
    >>> resp = rl.simulate(rl.paper_rotor("table1", eccentricity=2e-5), 600.0, revolutions=30,
    ...                    discard=20, record=["disc1"])
    >>> o = rl.orbit(resp, "disc1", revolutions=2)
    >>> o.x.shape == (2 * resp.steps_per_rev,) and o.radius > 0
    True
    """
    return resp.orbit(part, revolutions=revolutions)


@dataclass(frozen=True)
class Cascade:
    """Spectrum cascade (waterfall) over a sweep: ``amplitude[i, k]`` at ``values[i]``, ``orders[k]``."""

    parameter: str
    values: np.ndarray
    orders: np.ndarray
    amplitude: np.ndarray
    part: str
    direction: str
    label: str = field(default="")

    def plot(self, ax=None, **kw):
        """3-D waterfall; see :func:`rotorlab.figures.plotting_nonlinear.plot_waterfall`."""
        from .figures.plotting_nonlinear import plot_waterfall

        return plot_waterfall(self, ax=ax, **kw)


def waterfall(source, part: str = None, direction: str = "x", values=None, parameter: str = "speed",
              max_order: float = 5.0) -> Cascade:
    """Spectrum cascade from a sweep, or from a list of responses.

    Parameters
    ----------
    source : Bifurcation or sequence of TimeResponse
        A :func:`rotorlab.bifurcation` result (its stored spectra are used), or responses.
    part : str, optional
        Default: the sweep's first part (required for responses).
    direction : str
    values : array_like, optional
        Swept values of the responses (default their speeds).
    parameter : str
        Name of the swept parameter, for labels (responses only).
    max_order : float
        Orders kept (responses only; a sweep keeps what it stored).

    Returns
    -------
    Cascade
    """
    if hasattr(source, "cascade"):
        return source.cascade(part, direction)
    responses = list(source)
    if not responses:
        raise ValueError("source must hold at least one response")
    if part is None:
        raise ValueError("part must be given for a list of responses")
    max_order = _checks.positive("max_order", max_order)
    vals = np.array([r.speed for r in responses] if values is None else values, dtype=float)
    if vals.shape != (len(responses),):
        raise ValueError(f"values must hold one value per response ({len(responses)})")
    specs = [spectrum(r, part, direction) for r in responses]
    grid = specs[0].order[specs[0].order <= max_order]
    amp = np.array([np.interp(grid, s.order, s.amplitude) for s in specs])
    return Cascade(parameter, vals, grid, amp, part, direction)
