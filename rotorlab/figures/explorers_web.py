"""Explorers for the browser: an explorer's states precomputed on a grid and drawn by Bokeh.

The static HTML book has no kernel, so its explorers cannot recompute anything.
Each explorer of the book is described once, in :mod:`rotorlab.figures.explorers_states`,
as a *state function* (slider values -> the arrays and the texts that its panels
draw) and a *layout* (which panel draws which array, how). :func:`web_explorer`
evaluates the state function on a grid of slider values, through rotorlab's cache
(:class:`rotorlab.cache.Cache`, namespace ``"web_explorer"``), and returns a
:class:`WebExplorer`: a Bokeh layout whose sliders (Bokeh widgets, running in the
browser) switch between the precomputed states with a short ``CustomJS`` callback. The same layout serves a live kernel:
:meth:`WebExplorer.live` computes the state for any slider value and replaces the
figure's data in place (``jupyter_bokeh``), so one figure definition draws both.
The explorers the book drives from code (:class:`rotorlab.figures.widgets.ModalExplorer`,
:class:`rotorlab.figures.explorers_study.StudyExplorer`) are live explorers of the same kind.

A grid is a union of *blocks*: each block is the tensor product of some axes
with every other axis at its base value (for the studies: speed x load factor at
the base bearing, and clearance, contact stiffness and ball number, one at a time,
at the base speed). Moving a slider to a value off the current block moves the
other sliders to their base values, and says so in the note.

Examples
--------
>>> ex = web_explorer("newmark", grid={"beta": [0.25], "gamma": [0.5, 0.6], "steps_per_period": [8, 16]},
...                   cache=False)
>>> ex.n_states
4
>>> "amplitude 1," in ex.state_data(gamma=0.5, steps_per_period=16)["texts"]["heading"]   # energy conserved
True
>>> "amplitude 1," in ex.state_data(gamma=0.6, steps_per_period=16)["texts"]["heading"]   # gamma > 1/2 damps
False
"""
from __future__ import annotations

import hashlib
import html
import itertools
import json
import math
import uuid

import numpy as np

from .. import _checks
from ..cache import Cache
from .explorers_states import KIND_COLORS, KIND_MARKERS, SPECS, Spec, _state_code  # noqa: F401  (Spec: the description)
from .explorers_controls import CONTROL_STYLE, ControlPanel

#: What a static page shows of a live explorer that has no precomputed grid.
LIVE_ONLY_NOTE = ("A live explorer: its figure is computed by a Python kernel. Run this notebook with "
                  "<code>make lab</code> to move its sliders.")

#: The sentence under every static explorer.
STATIC_NOTE = ("Precomputed grid of {n} states, drawn in your browser: the sliders step between "
               "the computed values{snap}. For the continuous live explorer, run this notebook with "
               "<code>make lab</code>.")

# ----------------------------------------------------------------------------- grid evaluation
def _grid_points(spec):
    """Index tuples of the grid: the union of the blocks (each a tensor product, other axes at base)."""
    names = [a.name for a in spec.axes]
    blocks = spec.blocks or [names]
    seen, points = set(), []
    for block in blocks:
        ranges = [range(len(a.values)) if a.name in block else [a.base_index] for a in spec.axes]
        for idx in itertools.product(*ranges):
            if idx not in seen:
                seen.add(idx)
                points.append(idx)
    return points


def _state_source_hash(spec):
    return _state_code(spec.state)


spec_code = _state_source_hash


def _values_at(spec, idx):
    out = {}
    for a, i in zip(spec.axes, idx):
        v = a.values[i]
        out[a.name] = v if isinstance(v, str) else int(v) if isinstance(v, (int, np.integer)) else float(v)
    return out


def _compute(spec, values, store):
    """One state, through the cache (arrays in the .npz, texts in the .json)."""
    key = None
    if store is not None:
        inputs = {"explorer": spec.name, "state_code": spec_code(spec), "values": values}
        key = store.key(inputs)
        hit = store.load(key)
        if hit is not None:
            arrays, meta = hit
            columns, texts = meta.get("columns"), meta.get("texts")
            if isinstance(columns, dict) and isinstance(texts, dict) and all(
                    f"{name}/{c}" in arrays for name, cols in columns.items() for c in cols):
                return {"series": {name: {c: arrays[f"{name}/{c}"] for c in cols} for name, cols in columns.items()},
                        "texts": texts}
            _stale(store, key, "does not hold a state's columns and texts")
    state = spec.state(**values)
    if store is not None:
        arrays = {f"{s}/{c}": np.asarray(v, dtype=float) for s, cols in state["series"].items() for c, v in cols.items()}
        meta = {"columns": {s: list(cols) for s, cols in state["series"].items()}, "texts": state["texts"]}
        try:
            store.save(key, arrays, meta, inputs=inputs)
        except OSError:
            pass
    return state


def _compute_job(spec_name, spec_kwargs, values, cache_dir):
    spec = SPECS[spec_name](**spec_kwargs)
    store = Cache(cache_dir, namespace="web_explorer") if cache_dir is not False else None
    return _compute(spec, values, store)


# ----------------------------------------------------------------------------- the figure
class WebExplorer:
    """An explorer's states on a grid, and the Bokeh figure that switches between them.

    Made by :func:`web_explorer`. Displayed in a notebook it is the static figure
    (HTML: a Bokeh document that the page's BokehJS renders, see
    ``book/_ext/web_pages.py``); :meth:`live` gives the live version.

    Attributes
    ----------
    spec : Spec
    points : list of tuple
        The grid, as one index per axis.
    states : list of dict
        The state of each grid point (``series`` and ``texts``).
    """

    def __init__(self, spec, points, states):
        self.spec, self.points, self.states = spec, points, states
        self._lookup = {p: i for i, p in enumerate(points)}

    @property
    def n_states(self) -> int:
        return len(self.points)

    def index(self, **values) -> int:
        """Grid index of the state at ``values`` (missing axes at their base; each value must be on the grid)."""
        idx = []
        for a in self.spec.axes:
            if a.name in values:
                hit = a.index_of(values[a.name])
                if hit is None:
                    raise ValueError(f"{a.name} must be one of the grid values {a.values}, got {values[a.name]!r}")
                idx.append(hit)
            else:
                idx.append(a.base_index)
        idx = tuple(idx)
        if idx not in self._lookup:
            raise ValueError(f"{values} is not a point of the grid (its blocks: {self.spec.blocks})")
        return self._lookup[idx]

    def state_data(self, **values) -> dict:
        """The stored state at ``values`` (see :meth:`index`)."""
        return self.states[self.index(**values)]

    # ------------------------------------------------------------ packing
    def packed(self):
        """Series data packed for the browser: per series and column one float32 array of all
        distinct states, with ``offsets`` and a per-state ``row`` (identical states are stored once)."""
        packs = {}
        for name in self.states[0]["series"]:
            cols = list(self.states[0]["series"][name])
            rows, seen, chunks, offsets = [], {}, {c: [] for c in cols}, [0]
            for st in self.states:
                data = st["series"][name]
                step = (self.spec.thin or {}).get(name, 1)
                arrays = [np.asarray(data[c], dtype=np.float32)[::step] for c in cols]
                h = hashlib.sha1(b"".join(a.tobytes() for a in arrays)).hexdigest()
                if h not in seen:
                    seen[h] = len(seen)
                    for c, a in zip(cols, arrays):
                        chunks[c].append(a)
                    offsets.append(offsets[-1] + len(arrays[0]))
                rows.append(seen[h])
            packs[name] = {"columns": {c: (np.concatenate(chunks[c]) if chunks[c] else np.zeros(0, np.float32))
                                       for c in cols},
                           "offsets": np.asarray(offsets, dtype=np.int32), "rows": np.asarray(rows, dtype=np.int32)}
        return packs

    def data_bytes(self) -> int:
        """Bytes of the packed arrays (before base64)."""
        return int(sum(a.nbytes for p in self.packed().values()
                       for a in list(p["columns"].values()) + [p["offsets"], p["rows"]]))

    # ------------------------------------------------------------ bokeh
    def _figures(self, state):
        from bokeh.models import ColumnDataSource, Div, Range1d
        from bokeh.plotting import figure

        figs, sources, titles = {}, {}, {}
        for p in self.spec.panels:
            kw = dict(width=p.width, height=p.height, x_axis_label=p.x_label, y_axis_label=p.y_label,
                      sizing_mode="scale_width",
                      tools="pan,wheel_zoom,box_zoom,reset,save", toolbar_location="right",
                      y_axis_type="log" if p.y_log else "linear", match_aspect=p.match_aspect)
            if p.x_range is not None:
                kw["x_range"] = Range1d(*p.x_range)
                if p.match_aspect:
                    kw["y_range"] = Range1d(*p.x_range)
            if p.y_range is not None:
                kw["y_range"] = Range1d(*p.y_range)
            f = figure(**kw)
            if p.y_tick_scale:
                from bokeh.models import CustomJSTickFormatter

                f.yaxis.formatter = CustomJSTickFormatter(
                    args=dict(scale=p.y_tick_scale), code="return String(Math.round(tick / scale * 1000) / 1000);")
            text = state["texts"].get(p.title, p.title) if p.title else ""
            f.title.text = text or ""
            f.title.text_font_size = "9pt"
            if p.name == "balls":
                f.axis.visible = False
                f.grid.visible = False
            figs[p.name] = f
            if p.title in state["texts"]:
                titles[p.title] = f.title
        for g in self.spec.glyphs:
            if g.series not in sources:
                step = (self.spec.thin or {}).get(g.series, 1)
                data = {c: np.asarray(v, dtype=np.float32)[::step] for c, v in state["series"][g.series].items()}
                if self.spec.name == "study" and g.series == "section":
                    data["color"] = [KIND_COLORS.get(state["texts"]["kind"], "#7f7f7f")] * len(data["x"])
                    data["marker"] = [KIND_MARKERS.get(state["texts"]["kind"], "circle")] * len(data["x"])
                sources[g.series] = ColumnDataSource(data)
            style = dict(g.style)
            if style.get("color") == "color":
                style["color"] = "color"
            getattr(figs[g.panel], g.kind)(source=sources[g.series], **g.fields, **style)
        heading = Div(text=html.escape(state["texts"][self.spec.heading]),
                      styles={"font-weight": "bold", "font-size": "10pt"})
        return figs, sources, titles, heading

    def _grid_layout(self, figs, heading, sliders, note):
        from bokeh.layouts import column, row

        rows = []
        for names in self.spec.rows:       # a tuple in a row is a column of panels
            items = [column(*(figs[m] for m in n), sizing_mode="scale_width") if isinstance(n, tuple) else figs[n]
                     for n in names]
            rows.append(row(*items, sizing_mode="scale_width"))
        return column(*(sliders + [heading] + rows + ([note] if note is not None else [])),
                      sizing_mode="stretch_width", max_width=1100)

    def _label(self, name):
        return next(a.label for a in self.spec.axes if a.name == name).split(" (")[0]

    def bokeh_layout(self):
        """The static figure: Bokeh sliders over the grid, a CustomJS callback, the note."""
        from bokeh.models import CustomJS, CustomJSTickFormatter, Div, Slider

        axes = [a for a in self.spec.axes]
        base = [a.base_index for a in axes]
        state = self.states[self._lookup[tuple(base)]]
        figs, sources, titles, heading = self._figures(state)
        sliders, slid = [], []          # an axis of one value has nothing to slide: no slider (the heading names it)
        for i, a in enumerate(axes):
            if len(a.values) < 2:
                continue
            slid.append(i)
            labels = a.labels()
            shown = CustomJSTickFormatter(args=dict(labels=labels), code="return labels[Math.round(tick)];")
            s = Slider(start=0, end=max(len(a.values) - 1, 1), step=1, value=a.base_index, format=shown,
                       title=a.label, width=420, name=f"slider:{a.name}")
            sliders.append(s)
        snap = ""
        if self.spec.blocks is not None:            # the sliders outside the first plane, once each
            off = [[n for n in b if n not in self.spec.blocks[0]] for b in self.spec.blocks[1:]]
            off = [b for b in off if b]
            if off:
                snap = ("; moving the " + ", the ".join(" or ".join(self._label(n) for n in b) for b in off) +
                        " slider from its base value sets the sliders outside its plane to their base values")
        note = Div(text=f"<em>{STATIC_NOTE.format(n=self.n_states, snap=snap)}</em>",
                   styles={"font-size": "9pt"}, width=860)
        packs = self.packed()
        lookup = {",".join(map(str, p)): i for i, p in enumerate(self.points)}
        blocks = [[i for i, a in enumerate(axes) if a.name in b] for b in (self.spec.blocks or [[a.name for a in axes]])]
        texts = {k: [st["texts"][k] for st in self.states] for k in self.states[0]["texts"]}
        extra = {}
        if self.spec.name == "study":
            extra["colors"] = [KIND_COLORS.get(k, "#7f7f7f") for k in texts["kind"]]
            extra["markers"] = [KIND_MARKERS.get(k, "circle") for k in texts["kind"]]
        store = {name: {"columns": p["columns"], "offsets": p["offsets"], "rows": p["rows"]}
                 for name, p in packs.items()}
        callback = CustomJS(args=dict(sliders=sliders, slid=slid, sources=sources, titles=titles, heading=heading,
                                      store=store, lookup=lookup, blocks=blocks, base=base, texts=texts,
                                      labels=[a.label for a in axes], value_labels=[a.labels() for a in axes],
                                      extra=extra), code=_JS)
        for s in sliders:
            s.js_on_change("value", callback)
        return self._grid_layout(figs, heading, sliders, note)

    def html(self) -> str:
        """The figure as an HTML fragment: a div and the Bokeh document as JSON, rendered by the page's BokehJS."""
        from bokeh.embed import json_item

        item = json.dumps(json_item(self.bokeh_layout()), separators=(",", ":")).replace("</", "<\\/")
        ident = f"rotorlab-web-{self.spec.name}-{uuid.uuid4().hex[:8]}"
        return (f'<div class="rotorlab-web-explorer" data-explorer="{self.spec.name}" '
                f'data-states="{self.n_states}"><div id="{ident}"></div>'
                f'<script type="application/json" id="{ident}-data">{item}</script>'
                f"<script>(function(){{var el=document.getElementById('{ident}');"
                f"if(window.Bokeh&&Bokeh.embed){{Bokeh.embed.embed_item(JSON.parse("
                f"document.getElementById('{ident}-data').textContent),'{ident}');}}"
                f"else{{el.textContent='(The precomputed explorer is drawn in the HTML book; here, use the live "
                f"explorer.)';}}}})();</script></div>")

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live explorer for a running kernel (widget view), the static figure for the HTML book."""
        _load_bokehjs_in_jupyterlab()
        bundle = self.live().widget()._repr_mimebundle_()
        bundle["text/html"] = self.html()
        bundle["text/plain"] = repr(self)
        return bundle

    def live(self) -> "LiveExplorer":
        """The same figure driven by a kernel: continuous sliders, each move recomputed and drawn in place."""
        if getattr(self, "_live", None) is None:
            self._live = LiveExplorer(self)
        return self._live

    def __repr__(self):
        return f"<WebExplorer {self.spec.name!r}: {self.n_states} states>"


def single_state(spec: Spec, state: dict) -> WebExplorer:
    """A :class:`WebExplorer` that holds only ``state``, the state at the base point of ``spec``
    (each axis's base a value of its grid): what a live explorer starts from without a grid.

    Examples
    --------
    >>> from rotorlab.figures.explorers_states import newmark_spec, newmark_state
    >>> web = single_state(newmark_spec(), newmark_state(0.25, 0.5, 20))
    >>> web.n_states, web.state_data()["texts"]["heading"][:9]
    (1, 'β = 0.250')
    """
    for a in spec.axes:
        if a.index_of(a.base) is None:
            raise ValueError(f"the base {a.name} = {a.base!r} must be one of its grid values {a.values}")
    return WebExplorer(spec, [tuple(a.base_index for a in spec.axes)], [state])


_BOKEHJS_LOADED = False


def _same_data(old, new) -> bool:
    return set(old) == set(new) and all(np.array_equal(np.asarray(old[k]), np.asarray(new[k])) for k in new)


def _load_bokehjs_in_jupyterlab():
    """Load BokehJS into JupyterLab once per kernel (``jupyter_bokeh`` draws with the page's BokehJS),
    unless the page has it already (``lab/install.py`` installs an extension that loads it at start-up,
    which a reopened notebook needs: its saved loader output runs too late for the restored figure).

    Published under Bokeh's load mime type only, which JupyterLab's jupyter_bokeh extension runs and
    the static book ignores (its pages load BokehJS from ``_static``; nothing is inlined there).
    """
    global _BOKEHJS_LOADED
    if _BOKEHJS_LOADED:
        return
    from bokeh.embed.bundle import bundle_for_objs_and_resources
    from bokeh.io.notebook import LOAD_MIME_TYPE, _loading_js
    from bokeh.resources import INLINE
    from IPython.display import publish_display_data

    import bokeh

    bundle = bundle_for_objs_and_resources(None, INLINE)
    loader = _loading_js(bundle, None, 5000, register_mime=False)
    # JupyterLab with lab/install.py has loaded BokehJS at start-up already: do not load it twice
    guard = f"if (window.Bokeh === undefined || window.Bokeh.version !== {json.dumps(bokeh.__version__)})"
    publish_display_data({LOAD_MIME_TYPE: f"{guard} {{\n{loader}\n}}"})
    _BOKEHJS_LOADED = True


def _batched_bokeh_model(layout):
    """A ``jupyter_bokeh.BokehModel`` that can send several changes of its document as one patch.

    ``jupyter_bokeh`` sends every change (each source's new data, each title) as its own
    PATCH-DOC message, of five comm messages each; a slider move of the modal explorer changes
    13 sources and 5 texts. Inside ``with model.batched():`` the changes are collected and sent as
    one PATCH-DOC message holding all of them, which BokehJS applies at once.
    """
    import contextlib

    from bokeh.protocol import Protocol
    from jupyter_bokeh import BokehModel

    class BatchedBokehModel(BokehModel):
        _batch = None

        def _document_patched(self, event):
            if event.setter is self:
                return
            if self._batch is not None:
                self._batch.append(event)
            else:
                super()._document_patched(event)

        @contextlib.contextmanager
        def batched(self):
            self._batch = []
            try:
                yield
            finally:
                events, self._batch = self._batch, None
                if events:
                    self._send_patch(Protocol().create("PATCH-DOC", events))

        def _send_patch(self, msg):                # as BokehModel._document_patched sends one
            self.send({"msg": "patch", "payload": msg.header_json})
            self.send({"msg": "patch", "payload": msg.metadata_json})
            self.send({"msg": "patch", "payload": msg.content_json})
            for buffer in msg.buffers:
                self.send({"msg": "patch", "payload": json.dumps(buffer.ref)})
                self.send({"msg": "patch"}, [buffer.to_bytes()])

    return BatchedBokehModel(layout)


class LiveExplorer(ControlPanel):
    """The figure of a :class:`WebExplorer` with ipywidgets sliders that recompute its state.

    Each slider move calls the explorer's state function for the exact slider values
    (no cache; a state of the grid is read from the grid) and replaces the data of the Bokeh
    figure's sources in place (``jupyter_bokeh`` sends only the new arrays to the browser).
    A subclass may start from a one-state explorer (:func:`single_state`), add controls
    (``extra_controls``, e.g. a checkbox) and compute its states with options of its own
    (:meth:`compute`): :class:`rotorlab.figures.widgets.ModalExplorer` and
    :class:`rotorlab.figures.explorers_study.StudyExplorer` do, so that the explorers the book
    drives from code draw the same figure, through the same state function, as its web explorers.

    Parameters
    ----------
    web : WebExplorer
        The explorer's description and its stored states (the base point's is drawn first).
    extra_controls : dict, optional
        Controls beside the sliders of the axes (ipywidgets value widgets, by name); moving one
        redraws, and :meth:`compute` reads it.

    Attributes
    ----------
    controls : dict
        The sliders, by parameter name.
    state : dict
        The state drawn.
    update_seconds : float
        Wall time of the last update in the kernel (state and data), s.
    """

    #: Seconds after the last move at which the figure's document in the widget state (what a saved
    #: notebook keeps) is brought up to date.
    SAVE_DELAY = 1.5

    def __init__(self, web: WebExplorer, extra_controls: dict = None):
        import ipywidgets as widgets

        self.web, spec = web, web.spec
        self.state = web.states[web._lookup[tuple(a.base_index for a in spec.axes)]]
        self.figures, self.sources, self.titles, self.heading = web._figures(self.state)
        self.layout = web._grid_layout(self.figures, self.heading, [], None)
        style, layout = CONTROL_STYLE, widgets.Layout(width="420px")
        controls = {}
        for a in spec.axes:
            common = dict(description=a.label, style=style, layout=layout)
            if a.choices:
                controls[a.name] = widgets.ToggleButtons(options=list(a.values), value=a.base,
                                                         description=a.label, style=style)
                continue
            lo, hi = min(a.values), max(a.values)
            common["continuous_update"] = False
            if a.scale != 1.0:                     # a slider in the label's unit (µm, 10⁹ N/m^1.5)
                lo, hi, value = lo * a.scale, hi * a.scale, a.base * a.scale
                if a.log:
                    c = widgets.FloatLogSlider(value=value, base=10, min=math.log10(lo), max=math.log10(hi),
                                               step=a.step, readout_format=".3g", **common)
                else:
                    c = widgets.FloatSlider(value=float(value), min=float(lo), max=float(hi),
                                            step=a.step or (float(hi) - float(lo)) / 40, readout_format=".3g",
                                            **common)
            elif a.log:
                c = widgets.FloatLogSlider(value=a.base, base=10, min=math.log10(lo), max=math.log10(hi),
                                           step=a.step, readout_format=".2e", **common)
            elif all(isinstance(v, (int, np.integer)) for v in a.values):
                c = widgets.IntSlider(value=int(a.base), min=int(lo), max=int(hi), step=int(a.step or 1), **common)
            else:
                c = widgets.FloatSlider(value=float(a.base), min=float(lo), max=float(hi),
                                        step=a.step or (float(hi) - float(lo)) / 40,
                                        readout_format=".2e" if float(hi) < 1e-3 else ".3g", **common)  # 5.0e-06 m, not 0.00000500
            controls[a.name] = c
        controls.update(extra_controls or {})
        super().__init__(controls)
        # an axis with one value (k_c and N_b in Studies 1 and 2) keeps its control, so that the
        # state always gets every value, but shows no slider: moving it could change nothing
        self.fixed = {a.name for a in spec.axes if not a.choices and len(set(a.values)) == 1}
        self.update_seconds = 0.0
        self._widget = None
        self._pending_save = None

    def update(self, **values) -> None:
        """Set sliders and redraw once; values in SI, as the state function takes them (a slider that
        shows another unit, µm or 10⁹ N/m^1.5, is set to the value in its unit)."""
        axes = {a.name: a for a in self.web.spec.axes}
        shown = {name: (round(float(v) * axes[name].scale, 9)
                        if name in axes and axes[name].scale != 1.0 and not isinstance(v, str) else v)
                 for name, v in values.items()}
        super().update(**shown)

    def widget(self):
        """The sliders above the Bokeh figure (a ``jupyter_bokeh.BokehModel``)."""
        if self._widget is None:
            import ipywidgets as widgets

            self.model = _batched_bokeh_model(self.layout)
            shown = [c for name, c in self.controls.items() if name not in self.fixed]
            box = widgets.HBox(shown, layout=widgets.Layout(flex_flow="row wrap"))
            self._widget = widgets.VBox([box, self.model])
        return self._widget

    def redraw(self) -> None:
        """Recompute the state for the slider values and replace the figure's data."""
        import time

        tic = time.perf_counter()
        self.state = self.compute(self.axis_values())
        with self._one_patch():
            self._set_data()
        self.update_seconds = time.perf_counter() - tic
        self._schedule_save()

    def axis_values(self) -> dict:
        """The value of each slider of the explorer's axes, in SI units, as its state function takes them."""
        v = {}
        for a in self.web.spec.axes:
            x = self.controls[a.name].value
            if all(isinstance(g, (int, np.integer)) for g in a.values):
                x = int(x)
            elif a.scale != 1.0:                   # the slider shows the label's unit; the state takes SI,
                x = float(f"{float(x) / a.scale:.12g}")   # to 12 digits (1.0 / 1e-9 is 999999999.9999999)
            v[a.name] = x
        return v

    def compute(self, values: dict) -> dict:
        """The state at ``values`` (SI): the stored grid state when every value is on the grid, else
        the explorer's state function (a subclass may add options or a starting point)."""
        return self._grid_state(values) or self.web.spec.state(**values)

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget; a static page (no kernel) gets a sentence saying that it needs one."""
        _load_bokehjs_in_jupyterlab()
        bundle = self.widget()._repr_mimebundle_()
        bundle["text/html"] = f"<p><em>{LIVE_ONLY_NOTE}</em></p>"
        bundle["text/plain"] = f"<{type(self).__name__}: {self.axis_values()}>"
        return bundle

    def _one_patch(self):
        import contextlib

        return self.model.batched() if self._widget is not None else contextlib.nullcontext()

    def _set_data(self):
        for name, src in self.sources.items():
            data = {c: np.asarray(x, dtype=np.float32) for c, x in self.state["series"][name].items()}
            if "color" in src.data:
                data["color"] = [KIND_COLORS.get(self.state["texts"].get("kind"), "#7f7f7f")] * len(data["x"])
                data["marker"] = [KIND_MARKERS.get(self.state["texts"].get("kind"), "circle")] * len(data["x"])
            if not _same_data(src.data, data):           # send only what changed to the browser
                src.data = data
        for key, title in self.titles.items():
            title.text = self.state["texts"][key]
        self.heading.text = html.escape(self.state["texts"][self.web.spec.heading])

    def _schedule_save(self):
        """Call :meth:`_save_figure` :attr:`SAVE_DELAY` s after the last move (in a kernel's event loop)."""
        import asyncio

        if self._widget is None:
            return
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:                       # not in a kernel's event loop (a script, a test)
            return
        if self._pending_save is not None:
            self._pending_save.cancel()
        self._pending_save = loop.call_later(self.SAVE_DELAY, self._save_figure)

    def _save_figure(self):
        """Bring the figure's whole document in the widget state up to date.

        Moves send only the changed arrays (a patch); the widget state that JupyterLab saves
        with the notebook holds the document as it was first drawn. Re-sending the document
        once the reader pauses makes a saved and reopened notebook draw the last figure, in
        step with its sliders (the browser redraws the figure once, unchanged).
        """
        self._pending_save = None
        if self._widget is not None:
            self.model.render_bundle = self.model._model_to_traits(self.layout)

    def _grid_state(self, values):
        """The precomputed state when every value is a grid value (to 0.2 %), else None."""
        idx = [a.index_of(values[a.name], rel_tol=2e-3) for a in self.web.spec.axes]
        if None in idx:
            return None
        i = self.web._lookup.get(tuple(idx))
        return None if i is None else self.web.states[i]


_JS = r"""
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
const keys = (m) => (m instanceof Map ? Array.from(m.keys()) : Object.keys(m));
if (window.__rotorlab_busy) { return; }
const idx = base.slice();
sliders.forEach((s, j) => { idx[slid[j]] = Math.round(s.value); });
let key = idx.join(",");
if (get(lookup, key) === undefined) {
  const moved = slid[sliders.indexOf(cb_obj)];
  for (const block of blocks) {
    if (block.includes(moved)) {
      for (let a = 0; a < idx.length; a++) { if (!block.includes(a)) { idx[a] = base[a]; } }
      break;
    }
  }
  key = idx.join(",");
  window.__rotorlab_busy = true;
  try { sliders.forEach((s, j) => { if (Math.round(s.value) !== idx[slid[j]]) { s.value = idx[slid[j]]; } }); }
  finally { window.__rotorlab_busy = false; }
}
const i = get(lookup, key);
if (i === undefined) { return; }
for (const name of keys(sources)) {
  const pack = get(store, name);
  const r = get(pack, "rows")[i];
  const off = get(pack, "offsets");
  const cols = get(pack, "columns");
  const data = {};
  for (const c of keys(cols)) { data[c] = get(cols, c).slice(off[r], off[r + 1]); }
  if (name === "section" && get(extra, "colors") !== undefined) {
    data["color"] = new Array(off[r + 1] - off[r]).fill(get(extra, "colors")[i]);
    data["marker"] = new Array(off[r + 1] - off[r]).fill(get(extra, "markers")[i]);
  }
  get(sources, name).data = data;
}
for (const k of keys(titles)) { get(titles, k).text = get(texts, k)[i]; }
heading.text = get(texts, "heading")[i].replace(/&/g, "&amp;").replace(/</g, "&lt;");
"""


def _grid_inputs(spec, values):
    return {"explorer": spec.name, "state_code": _state_source_hash(spec), "grid": values}


def _stale(store, key, what):
    """Report a cache entry that does not hold what the explorer reads; it is recomputed."""
    import warnings

    from ..cache import CacheWarning

    warnings.warn(f"cache entry {key[:12]} in {store.directory} {what}; recomputing", CacheWarning)
    return None


def _load_grid(store, key, n_states):
    """The ``n_states`` states of a whole grid from one cache entry (None if missing, or if the entry
    does not hold that many states' texts and series: a checksum proves the bytes, not the layout)."""
    hit = store.load(key)
    if hit is None:
        return None
    arrays, meta = hit
    texts, columns = meta.get("texts"), meta.get("columns")
    if not isinstance(texts, list) or len(texts) != n_states or not all(isinstance(t, dict) for t in texts) \
            or not isinstance(columns, dict) or not columns:
        return _stale(store, key, f"does not hold the texts and columns of {n_states} states")
    states = [{"series": {}, "texts": t} for t in texts]
    for name, cols in columns.items():
        lengths = arrays.get(f"{name}/#lengths")
        if lengths is None or lengths.shape != (n_states,) or np.any(lengths < 0):
            return _stale(store, key, f"has no per-state lengths of series {name!r}")
        bounds = np.concatenate([[0], np.cumsum(lengths)])
        for c in cols:
            whole = arrays.get(f"{name}/{c}")
            if whole is None or whole.ndim != 1 or whole.size != bounds[-1]:
                return _stale(store, key, f"has no column {name}/{c} of {bounds[-1]} values")
            for i, st in enumerate(states):
                st["series"].setdefault(name, {})[c] = whole[bounds[i]:bounds[i + 1]]
    return states


def _save_grid(store, key, inputs, states):
    arrays, columns = {}, {}
    for name, cols in states[0]["series"].items():
        columns[name] = list(cols)
        arrays[f"{name}/#lengths"] = np.array([len(next(iter(st["series"][name].values()))) for st in states])
        for c in cols:
            arrays[f"{name}/{c}"] = np.concatenate([np.asarray(st["series"][name][c], dtype=float) for st in states])
    try:
        store.save(key, arrays, {"columns": columns, "texts": [st["texts"] for st in states]}, inputs=inputs)
    except OSError:
        pass


def web_explorer(name: str, grid: dict = None, cache=True, n_jobs: int = 1, **base) -> WebExplorer:
    """Evaluate explorer ``name`` on its grid (through the cache) and return its client-side figure.

    The whole grid is one cache entry (quick to read); when it is missing, each state
    is read from its own entry or computed (so grids that share states share the work).

    Parameters
    ----------
    name : {"modal", "bearing", "maneuver", "newmark", "study", "jeffcott", "maneuvers"}
        The explorer (:data:`rotorlab.figures.explorers_states.SPECS`): "maneuvers" is the Other-maneuvers
        chapter's (maneuver kind, load factor, rate, speed), "maneuver" the level turn's.
    grid : dict, optional
        Grid values per slider name, replacing the default grid of that slider.
    cache : bool, str or Path
        ``True``: rotorlab's cache directory; a path: that directory; ``False``: no cache.
    n_jobs : int
        Processes for the states missing from the cache (joblib; -1 = all cores).
    **base
        The base point: the explorer's initial slider values (on the grid).

    Returns
    -------
    WebExplorer
    """
    _checks.choice("name", name, set(SPECS))
    spec = SPECS[name](grid=grid, **base)
    names = {a.name for a in spec.axes}
    for key, grid_values in (grid or {}).items():        # a misspelt slider would be ignored silently
        _checks.choice("grid key", key, names)
        if len(_checks.sequence(f"grid[{key!r}]", grid_values)) == 0:
            raise ValueError(f"grid[{key!r}] must hold at least one value, got none")
    points = _grid_points(spec)
    values = [_values_at(spec, p) for p in points]
    n_jobs = _checks.integer("n_jobs", n_jobs)
    cache_dir = None if cache is True else (False if cache is False else cache)
    if cache_dir is False:
        return WebExplorer(spec, points, [spec.state(**v) for v in values])
    store = Cache(cache_dir, namespace="web_explorer")
    inputs = _grid_inputs(spec, values)
    key = store.key(inputs)
    states = _load_grid(store, key, len(values))
    if states is None:
        if n_jobs != 1:
            import joblib

            kwargs = {a.name: a.base for a in spec.axes}
            kwargs["grid"] = {a.name: a.values for a in spec.axes}
            code = _state_source_hash(spec)
            missing = [v for v in values
                       if store.key({"explorer": spec.name, "state_code": code, "values": v}) not in store]
            joblib.Parallel(n_jobs=n_jobs)(joblib.delayed(_compute_job)(name, kwargs, v, cache_dir)
                                           for v in missing)
        states = [_compute(spec, v, store) for v in values]
        _save_grid(store, key, inputs, states)
    return WebExplorer(spec, points, states)
