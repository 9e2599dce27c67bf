"""The package's layers: data flow one way, model -> solvers -> instruments -> figures and widgets.

The figures sub-package (matplotlib, ipywidgets, Bokeh) is the top layer. These tests read the
source (ast) and import rotorlab in a fresh interpreter, so they fail when a lower module starts to
import the top layer at module level or when ``import rotorlab`` starts to need ipywidgets or Bokeh.
"""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "rotorlab"
LOWER = sorted(p for p in PACKAGE.glob("*.py") if p.name != "__init__.py")
FIGURES = sorted((PACKAGE / "figures").glob("*.py"))


def _module_level_imports(path):
    """(module, level) of every import statement outside function bodies."""
    tree = ast.parse(path.read_text())
    found = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inside = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if not inside and isinstance(child, ast.ImportFrom):
                names = [a.name for a in child.names]
                found.append((child.module or "", child.level, names))
            elif not inside and isinstance(child, ast.Import):
                found.extend((a.name, 0, []) for a in child.names)
            visit(child, inside)

    visit(tree, False)
    return found


def _targets_figures(module, level, names, *, inside_figures):
    if module.startswith("rotorlab.figures") or (module == "rotorlab" and "figures" in names):
        return True
    if inside_figures:
        return False
    return level == 1 and (module.startswith("figures") or (module == "" and "figures" in names))


@pytest.mark.parametrize("path", LOWER, ids=lambda p: p.name)
def test_lower_modules_do_not_import_the_figures_layer(path):
    bad = [m for m in _module_level_imports(path) if _targets_figures(*m, inside_figures=False)]
    assert not bad, f"{path.name} imports the figures layer at module level: {bad}"


@pytest.mark.parametrize("path", LOWER, ids=lambda p: p.name)
def test_lower_modules_do_not_import_widget_libraries(path):
    gui = ("ipywidgets", "bokeh", "jupyter_bokeh", "IPython", "matplotlib")
    bad = [m for m, _, _ in _module_level_imports(path) if m.split(".")[0] in gui]
    assert not bad, f"{path.name} imports {bad} at module level"


def test_the_layer_check_sees_a_module_level_import(tmp_path):
    """The check itself: it flags a top-level import of the figures layer and ignores a lazy one."""
    src = tmp_path / "m.py"
    src.write_text("from .figures.plotting import x\n\ndef f():\n    from .figures import widgets\n")
    imports = _module_level_imports(src)
    assert [m for m in imports if _targets_figures(*m, inside_figures=False)] == [("figures.plotting", 1, ["x"])]


def test_figures_modules_live_in_the_sub_package():
    names = {p.stem for p in LOWER}
    stray = sorted(n for n in names if n.startswith(("plotting", "widgets", "explorers", "booktables")))
    assert not stray, f"figure/widget modules outside rotorlab/figures/: {stray}"
    assert {"plotting", "widgets", "explorers_web", "booktables"} <= {p.stem for p in FIGURES}


def test_import_rotorlab_needs_no_widget_library():
    code = ("import sys, rotorlab; "
            "print(sorted(m for m in ('ipywidgets', 'bokeh', 'jupyter_bokeh') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=PACKAGE.parent)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr
