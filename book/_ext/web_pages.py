"""Sphinx extension: the book's pages work offline and without console errors.

* BokehJS (the library that draws the static explorers of :mod:`rotorlab.figures.explorers_web`)
  is copied once into ``_static/bokeh/`` and loaded from there, only by the pages
  that hold an explorer: no CDN, nothing inlined per figure.
* The ipywidgets state that myst-nb embeds for a notebook that displayed a widget
  (a ``application/vnd.jupyter.widget-state+json`` block, plus require.js and the
  widget html-manager from a CDN) is dropped: the static book shows no live widget.
* The theme's colour mode is set before the theme reads it (an empty one is a console error),
  and the book has a favicon (``_config.yml``), so a first visit logs no 404.
* A script that two extensions add with the same body (sphinx-thebe declares
  ``const THEBE_JS_URL`` twice, a SyntaxError in the browser) is kept once.
* Accessible, printable pages (``static/``): ``rotorlab.css`` on every page (contrast and
  landmarks that axe-core asks for, see ``browser_tests/test_a11y_browser.py``),
  ``rotorlab-print.css`` for print (no navigation, sidebars or buttons; wide tables wrap), and,
  on the pages with an explorer, ``rotorlab-explorers.js`` (names the sliders for screen readers;
  in print, an explorer shows its current figure without its sliders).
"""
from __future__ import annotations

import re
import shutil
from pathlib import Path

WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
MARKER = "rotorlab-web-explorer"
STATIC = Path(__file__).resolve().parent / "static"


def _bokeh_files():
    import bokeh
    from bokeh.util.paths import bokehjs_path

    js = Path(bokehjs_path()) / "js"
    return bokeh.__version__, [js / "bokeh.min.js", js / "bokeh-widgets.min.js"]


_INLINE_SCRIPT = re.compile(r"<script>(?P<body>[^<]*)</script>")
_WIDGET_SCRIPTS = re.compile(r'\s*<script[^>]*(application/vnd\.jupyter\.widget-state\+json|require\.js|'
                             r'@jupyter-widgets/html-manager)[^>]*>.*?</script>', re.S)


def _clean_html(path: Path) -> None:
    """Drop repeated inline scripts (the second ``const THEBE_JS_URL`` is a SyntaxError) and the
    widget state with its CDN loaders, in a written page (whatever extension put them there)."""
    text = path.read_text(encoding="utf-8")
    seen = set()

    def once(match):
        body = match.group("body")
        if body in seen:
            return ""
        seen.add(body)
        return match.group(0)

    cleaned = _WIDGET_SCRIPTS.sub("", _INLINE_SCRIPT.sub(once, text))
    # docutils marks a citation list's entries with the deprecated DPUB role doc-biblioentry, which
    # is no item of the list it sits in (axe-core: aria-required-children, critical): plain list items
    cleaned = cleaned.replace('role="doc-biblioentry"', 'role="listitem"')
    # the theme's primary sidebar (the book's title, search and contents) is no landmark, so its
    # title and search box sit outside every landmark (axe-core: region): name it one
    cleaned = cleaned.replace('<div id="pst-primary-sidebar" class="bd-sidebar-primary bd-sidebar">',
                              '<div id="pst-primary-sidebar" class="bd-sidebar-primary bd-sidebar" '
                              'role="complementary" aria-label="Book navigation">')
    if cleaned != text:
        path.write_text(cleaned, encoding="utf-8")


def _copy_bokeh(app, exc):
    if exc is not None or app.builder.format != "html":
        return
    for page in Path(app.outdir).rglob("*.html"):
        _clean_html(page)
    version, files = _bokeh_files()
    target = Path(app.outdir) / "_static" / "bokeh"
    target.mkdir(parents=True, exist_ok=True)
    for f in files:
        shutil.copyfile(f, target / f.name.replace(".min.js", f"-{version}.min.js"))


def _page(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts is None:
        return
    kept, seen = [], set()
    ipywidgets_urls = set(getattr(app.config, "nb_ipywidgets_js", {}) or {})
    for s in scripts:
        attributes = getattr(s, "attributes", {}) or {}
        filename = getattr(s, "filename", str(s))
        if attributes.get("type") == WIDGET_STATE or (filename and filename in ipywidgets_urls):
            continue
        signature = (filename, attributes.get("body"))
        if signature in seen:
            continue
        seen.add(signature)
        kept.append(s)
    scripts[:] = kept
    if MARKER in context.get("body", ""):
        version, files = _bokeh_files()
        for f in files:
            app.add_js_file("bokeh/" + f.name.replace(".min.js", f"-{version}.min.js"), priority=400)
        app.add_js_file("rotorlab-explorers.js", priority=410)


#: pydata-sphinx-theme sets the colour mode from ``<html data-mode="">`` and logs an error for the
#: empty default; this runs first and sets the mode the theme itself would fall back to.
_MODE = 'document.documentElement.dataset.mode = localStorage.getItem("mode") || "auto";'


def _static_path(app):
    if str(STATIC) not in map(str, app.config.html_static_path):
        app.config.html_static_path.append(str(STATIC))


def setup(app):
    app.add_js_file(None, body=_MODE, priority=1)
    app.connect("builder-inited", _static_path)
    app.add_css_file("rotorlab.css", priority=900)
    app.add_css_file("rotorlab-print.css", media="print", priority=910)
    app.connect("html-page-context", _page, priority=900)
    app.connect("build-finished", _copy_bokeh)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
