"""Build time of the book's explorers (static and live Bokeh), per explorer cell, in one run.

For every explorer cell of the book (``browser_tests/test_browser.py::LIVE_EXPLORERS``: the same call
on the same base point as its chapter), as the build's kernel runs it, with rotorlab's cache as the
build left it (``ROTORLAB_CACHE_DIR``, warm after a ``make book``):

* ``web_seconds``      - ``web_explorer(...)`` (the grid read from the cache; computed if missing),
  its static figure (``html()``: packing and the Bokeh document) and its live widget (``live().widget()``),
  i.e. what ``_repr_mimebundle_`` does in the build (median of ``--repeats`` runs);
* ``states``, ``data_bytes`` (packed float32 arrays), ``html_bytes`` (the fragment in the page, base64),
  and ``page_mb``: the built chapter page (``_build/html``) with the BokehJS and MathJax files it loads,
  when the book is built.

The matplotlib (PNG) explorers that the static explorers replaced were retired (issue 19: one
explorer per concept), so there is no baseline to time against any more; the comparison made when
they still existed is in this file's history (``git log benchmarks/web_build.py``).

``--cold`` also times each grid computed from an empty cache (one core): minutes for the studies.
It is not a test and has no thresholds. Usage::

    python benchmarks/web_build.py [--repeats 3] [--cold] [--json]
"""
from __future__ import annotations

import argparse
import ast
import contextlib
import io
import json
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MPLBACKEND", "Agg")


def _live_explorers():
    """LIVE_EXPLORERS from the browser test (read, not imported: the test imports pytest and selenium)."""
    tree = ast.parse((ROOT / "browser_tests" / "test_browser.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "LIVE_EXPLORERS":
            return ast.literal_eval(node.value)
    raise RuntimeError("LIVE_EXPLORERS not found in browser_tests/test_browser.py")


def _namespace():
    from rotorlab.figures import booktables as bt
    from rotorlab.figures.explorers_web import web_explorer

    return {"np": np, "bt": bt, "web_explorer": web_explorer}


def _web(setup, call, ns, cache=True):
    code = f"{setup}\n" if setup else ""
    exec(code, ns)
    expr = call if cache is True else f"{call[:-1]}, cache={str(cache)!r})"
    ex = eval(expr, ns)
    page = ex.html()
    ex.live().widget()
    return ex, page


def _page_mb(chapter):
    """The built page with the BokehJS and MathJax files it loads, MB (None if not built)."""
    html = ROOT / "_build" / "html" / "book" / f"{chapter}.html"
    if not html.exists():
        return None
    text = html.read_text(encoding="utf-8")
    total = len(text.encode())
    for src in set(re.findall(r'<script[^>]+src="([^"?]+)', text)):
        path = (html.parent / src).resolve()
        if path.exists():
            total += path.stat().st_size
    return total / 1e6


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cold", action="store_true", help="also compute each grid from an empty cache")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    ns = _namespace()
    rows = []
    load0 = os.getloadavg()
    for family, chapter, setup, call in _live_explorers():
        web_t = []
        with contextlib.redirect_stdout(io.StringIO()):
            _web(setup, call, ns)                        # fills the cache if it was not warm
            for _ in range(args.repeats):
                tic = time.perf_counter()
                ex, page = _web(setup, call, ns)
                web_t.append(time.perf_counter() - tic)
        row = {"chapter": chapter, "family": family, "states": ex.n_states, "data_bytes": ex.data_bytes(),
               "html_bytes": len(page.encode()), "web_seconds": round(statistics.median(web_t), 3),
               "page_mb": None if _page_mb(chapter) is None else round(_page_mb(chapter), 2)}
        if args.cold:
            with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(io.StringIO()):
                tic = time.perf_counter()
                _web(setup, call, ns, cache=tmp)
                row["cold_seconds"] = round(time.perf_counter() - tic, 1)
        rows.append(row)
        if not args.json:
            print(" ".join(f"{k}={v}" for k, v in row.items()), flush=True)
    load1 = os.getloadavg()
    summary = {"web_seconds_total": round(sum(r["web_seconds"] for r in rows), 2),
               "load_before": [round(x, 2) for x in load0], "load_after": [round(x, 2) for x in load1],
               "cores": os.cpu_count()}
    if args.json:
        print(json.dumps({"explorers": rows, **summary}))
    else:
        print(" ".join(f"{k}={v}" for k, v in summary.items()))
    return rows, summary


if __name__ == "__main__":
    main()
