"""The package's layers: data flow one way, model -> solvers -> instruments -> figures and widgets.

Every module of rotorlab is assigned a layer (:data:`LAYERS`). The tests read the source (ast)
and build the import graph of the whole package, counting imports inside functions and
``importlib.import_module("rotorlab.x")`` calls as imports too; they fail when a module imports
a module of a higher layer (save the few named in :data:`ALLOWED_UPWARD`), when the graph has a
cycle, when a module has no layer, or when ``import rotorlab`` starts to need ipywidgets or Bokeh.
Self-tests on a synthetic package show that each check can fail.

Today's graph can be printed with ``python tests/test_layers.py``.
"""
import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "rotorlab"
LOWER = sorted(p for p in PACKAGE.glob("*.py") if p.name != "__init__.py")
FIGURES = sorted((PACKAGE / "figures").glob("*.py"))

#: The layers, lowest first, and their modules (``figures.*``: the sub-package; ``rotorlab``: the
#: package's face, ``__init__.py``, which gathers every layer and so stands on top). ``cache`` (the
#: on-disk store and memo) imports nothing of rotorlab but ``_version``, so it sits at the bottom,
#: where the solvers can keep their runs in it (``simulate(..., cache=True)``); ``oracles`` (the
#: small forced oscillators the classifiers are checked on) uses the Lyapunov estimate of ``chaos``.
LAYERS = {
    "model": ["_checks", "_errors", "_version", "cache", "beam_derivation", "elements", "bearing", "assembly",
              "presets", "maneuver_derivation", "maneuvers", "operating_point", "loads", "response",
              "model", "jeffcott", "fluid_film", "rigid_rotor", "load_distribution", "uniform_beam"],
    "solvers": ["equilibrium", "newmark", "newmark_fast", "runner", "transient", "simulate", "modal",
                "floquet", "ode_reference", "runup", "modal_checks"],
    "instruments": ["spectrum", "chaos", "classify", "classify_rotor", "regions", "oracles", "sweeps", "paper",
                    "paper_claims", "paper_rule", "paper_trends", "paper_audit",
                    "identification", "exercises", "design_margins", "balancing", "newmark_accuracy",
                    "rational"],
    "figures": ["figures.*", "rotorlab"],
}
#: Upward imports that are allowed, each inside a ``plot`` method only: the result objects'
#: ``.plot()`` conveniences draw with the figures layer on request (``resp.plot()``), lazily, so
#: that nothing below the figures imports matplotlib at module level.
ALLOWED_UPWARD = {
    ("rotorlab.modal", "rotorlab.figures.plotting"),
    ("rotorlab.response", "rotorlab.figures.plotting"),
    ("rotorlab.spectrum", "rotorlab.figures.plotting_nonlinear"),
    ("rotorlab.sweeps", "rotorlab.figures.plotting_nonlinear"),
}


def _module_name(path, root):
    rel = path.relative_to(root.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def import_graph(root):
    """Every import between the modules of the package at ``root``: ``{module: [(target, function, line)]}``.

    ``function`` is the name of the innermost function the import sits in (``None`` at module
    level). ``from . import x`` names the module ``x`` when it is one; ``importlib.import_module``
    and ``__import__`` with a constant name count as imports; with any other argument the target is
    ``"?"`` (an import no reader can follow).
    """
    root = Path(root)
    package = root.name
    paths = {_module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    graph = {}
    for name, path in paths.items():
        here = name if path.name == "__init__.py" else name.rpartition(".")[0]
        found = []

        def add(target, function, line):
            if target == package or target.startswith(package + "."):
                while target not in paths and "." in target:
                    target = target.rpartition(".")[0]
                found.append((target, function, line))

        def visit(node, function):
            for child in ast.iter_child_nodes(node):
                inner = child.name if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)) else function
                if isinstance(child, ast.ImportFrom):
                    if child.level:
                        base = here.split(".")[:len(here.split(".")) - (child.level - 1)]
                        module = ".".join(base + ([child.module] if child.module else []))
                    else:
                        module = child.module or ""
                    for alias in child.names:
                        sub = f"{module}.{alias.name}"
                        add(sub if sub in paths else module, function, child.lineno)
                elif isinstance(child, ast.Import):
                    for alias in child.names:
                        add(alias.name, function, child.lineno)
                elif isinstance(child, ast.Call) and _callee(child) in ("import_module", "__import__"):
                    arg = child.args[0] if child.args else None
                    if isinstance(arg, ast.Constant) and isinstance(arg.value, str) and not arg.value.startswith("."):
                        add(arg.value, function, child.lineno)
                    else:
                        found.append(("?", function, child.lineno))
                visit(child, inner)

        visit(ast.parse(path.read_text()), None)
        graph[name] = [f for f in found if f[0] != name]
    return graph


def _callee(call):
    f = call.func
    return f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)


def layer_of(module, layers=LAYERS, package="rotorlab"):
    """Index of the layer of ``module`` (0 = lowest), or ``None`` if it has none."""
    short = module[len(package) + 1:] if module.startswith(package + ".") else module
    for k, names in enumerate(layers.values()):
        for n in names:
            if short == n or (n.endswith(".*") and (short == n[:-2] or short.startswith(n[:-1]))):
                return k
    return None


def upward_imports(graph, layers=LAYERS, package="rotorlab", allowed=frozenset()):
    """``(module, target, function, line)`` of every import of a higher layer, save ``allowed``
    pairs made inside a function named ``plot``."""
    bad = []
    for module, imports in graph.items():
        for target, function, line in imports:
            if target == "?":
                bad.append((module, target, function, line))
                continue
            if layer_of(target, layers, package) > layer_of(module, layers, package):
                if (module, target) in allowed and function == "plot":
                    continue
                bad.append((module, target, function, line))
    return bad


def cycles(graph):
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []
    edges = {m: sorted({t for t, _, _ in imps if t in graph}) for m, imps in graph.items()}

    def strong(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            strong(v)
    return out


GRAPH = import_graph(PACKAGE)


def test_every_module_has_a_layer():
    missing = sorted(m for m in GRAPH if layer_of(m) is None)
    assert not missing, f"modules without a layer (add them to LAYERS): {missing}"
    named = [n for names in LAYERS.values() for n in names if not n.endswith(".*") and n != "rotorlab"]
    stale = sorted(n for n in named if f"rotorlab.{n}" not in GRAPH)
    assert not stale, f"LAYERS names modules that do not exist: {stale}"


def test_no_module_imports_a_higher_layer():
    bad = upward_imports(GRAPH, allowed=ALLOWED_UPWARD)
    assert not bad, "imports of a higher layer (module, target, function, line): " + repr(bad)


def test_the_allowed_upward_imports_are_still_made():
    made = {(m, t) for m, imps in GRAPH.items() for t, f, _ in imps if f == "plot"}
    assert ALLOWED_UPWARD <= made, f"stale entries of ALLOWED_UPWARD: {sorted(ALLOWED_UPWARD - made)}"


def test_the_import_graph_has_no_cycle():
    assert cycles(GRAPH) == []


#: Inline defaults that should be a name of rotorlab.operating_point (DEFAULT_BETA, DEFAULT_GAMMA,
#: DEFAULT_STEPS_PER_REV), and the files allowed to keep them for now (rewritten elsewhere).
INLINE_DEFAULTS = re.compile(r"\b(beta(: float)? ?= ?0\.25|gamma(: float)? ?= ?0\.5|steps_per_rev(: int)? ?= ?256)\b")
INLINE_DEFAULTS_ALLOWED = {"operating_point.py"}


def inline_defaults(text):
    """Line numbers of code lines (not doctests, not comments) that write a default inline."""
    return [k for k, line in enumerate(text.splitlines(), 1)
            if INLINE_DEFAULTS.search(line) and not line.lstrip().startswith((">>>", "...", "#"))]


def test_the_newmark_defaults_are_named_once():
    bad = {p.relative_to(PACKAGE).as_posix(): inline_defaults(p.read_text()) for p in sorted(PACKAGE.rglob("*.py"))
           if p.name not in INLINE_DEFAULTS_ALLOWED}
    bad = {k: v for k, v in bad.items() if v}
    assert not bad, f"inline beta=0.25 / gamma=0.5 / steps_per_rev=256 (use operating_point.DEFAULT_*): {bad}"
    assert inline_defaults("def f(beta: float = 0.25):\n    >>> f(beta=0.25)\n") == [1]      # the check itself


def test_the_checks_fail_on_a_bad_package(tmp_path):
    """Self-test: a synthetic package with an upward import inside a function, a hidden
    importlib import that closes a cycle, and an import no reader can follow."""
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("from .low import f\n")
    (pkg / "low.py").write_text("import importlib\n\ndef f():\n    from .high import g\n    return g\n\n"
                                "def plot():\n    from . import high\n")
    (pkg / "high.py").write_text("import importlib\nfrom . import low\n\ndef g():\n"
                                 "    return importlib.import_module('pkg.low'), importlib.import_module(name)\n")
    graph = import_graph(pkg)
    assert graph["pkg.low"] == [("pkg.high", "f", 4), ("pkg.high", "plot", 8)]
    assert graph["pkg.high"] == [("pkg.low", None, 2), ("pkg.low", "g", 5), ("?", "g", 5)]
    layers = {"low": ["low"], "high": ["high", "pkg"]}
    assert sorted(upward_imports(graph, layers, "pkg")) == [("pkg.high", "?", "g", 5), ("pkg.low", "pkg.high", "f", 4),
                                                            ("pkg.low", "pkg.high", "plot", 8)]
    assert sorted(upward_imports(graph, layers, "pkg", allowed={("pkg.low", "pkg.high")})) == \
        [("pkg.high", "?", "g", 5), ("pkg.low", "pkg.high", "f", 4)]       # allowed in plot() only
    assert cycles(graph) == [["pkg.high", "pkg.low"]]
    assert layer_of("pkg.other", layers, "pkg") is None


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


if __name__ == "__main__":       # print the graph: modules by layer, their imports, upward imports and cycles
    for name, imports in sorted(GRAPH.items(), key=lambda kv: (layer_of(kv[0]), kv[0])):
        print(f"{list(LAYERS)[layer_of(name)]:12s} {name}: {', '.join(sorted({t for t, _, _ in imports}))}")
    print("modules", len(GRAPH), "imports", sum(len({t for t, _, _ in v}) for v in GRAPH.values()))
    print("upward", upward_imports(GRAPH, allowed=ALLOWED_UPWARD), "cycles", cycles(GRAPH))
