"""Set up JupyterLab for the book's live notebooks, in the environment of the running Python.

* ``overrides.json`` -> ``<prefix>/share/jupyter/lab/settings/``: JupyterLab saves the widgets'
  state in the notebook (so a reopened notebook shows its explorers' sliders);
* ``rotorlab-bokehjs/`` -> ``<prefix>/share/jupyter/labextensions/``: a small extension that loads
  BokehJS while JupyterLab starts, with BokehJS copied from the installed ``bokeh`` package (so
  its version is the Python side's), so that a reopened notebook draws the explorer's figure.

Run by ``make lab`` and ``make browser-test``: ``python lab/install.py``.
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
BOKEHJS = ("bokeh.min.js", "bokeh-gl.min.js", "bokeh-widgets.min.js", "bokeh-tables.min.js")


def install(prefix: Path = Path(sys.prefix)) -> Path:
    """Install the settings and the extension under ``prefix``; return the extension's directory."""
    import bokeh

    settings = prefix / "share" / "jupyter" / "lab" / "settings"
    settings.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(HERE / "overrides.json", settings / "overrides.json")
    target = prefix / "share" / "jupyter" / "labextensions" / "rotorlab-bokehjs"
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(HERE / "rotorlab-bokehjs", target)
    js = Path(bokeh.__file__).parent / "server" / "static" / "js"
    for name in BOKEHJS:
        shutil.copyfile(js / name, target / "static" / name)
    return target


if __name__ == "__main__":
    print(f"installed {install()}")
