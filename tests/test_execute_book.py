"""``make book``'s execution: every notebook run afresh, several at a time, into the jupyter-cache the
build reads (``scripts/execute_book.py``), and the build config that makes jupyter-book read it
(``scripts/book_config.py``).

The end-to-end test builds a tiny two-page book in a temporary directory: its pages must show the
outputs the script computed, and jupyter-book must execute nothing itself.
"""
from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = [pytest.mark.filterwarnings("ignore:nodes.Node.traverse:PendingDeprecationWarning"),
              pytest.mark.filterwarnings("ignore:'BaseCommand' is deprecated:DeprecationWarning")]


def _script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module                   # the worker processes unpickle its functions by name
    spec.loader.exec_module(module)
    return module


execute_book = _script("execute_book")
book_config = _script("book_config")


def _notebook(path: Path, *sources: str) -> Path:
    cells = [{"cell_type": "code", "execution_count": None, "id": f"c{i}", "metadata": {}, "outputs": [],
              "source": s} for i, s in enumerate(sources)]
    nb = {"cells": [{"cell_type": "markdown", "id": "t", "metadata": {}, "source": f"# {path.stem}"}] + cells,
          "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
                       "language_info": {"name": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    path.write_text(json.dumps(nb))
    return path


def test_the_toc_lists_every_notebook_of_the_book():
    """A notebook outside the list would be executed by jupyter-book itself, one at a time, or not at all."""
    listed = execute_book.toc_notebooks()
    assert listed and len(set(listed)) == len(listed)
    assert set(listed) == set((ROOT / "book").glob("*.ipynb"))
    assert listed[0] == ROOT / "book" / "intro.ipynb"            # the toc's root comes first


def test_the_build_config_is_the_book_config_reading_the_cache(tmp_path):
    out = tmp_path / "_config_book.yml"
    cache = str(tmp_path / ".jupyter_cache")
    book_config.book_config(out, execute="cache", cache=cache)
    written = yaml.safe_load(out.read_text())
    book = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert written["execute"].pop("execute_notebooks") == "cache"
    assert written["execute"].pop("cache") == cache
    book["execute"].pop("execute_notebooks")
    for name, path in written["sphinx"].pop("local_extensions").items():
        assert (out.parent / path).resolve() == (ROOT / book["sphinx"]["local_extensions"][name]).resolve()
    book["sphinx"].pop("local_extensions")
    assert written == book
    with pytest.raises(ValueError, match="execute must be one of"):
        book_config.book_config(out, execute="sometimes")


def test_jobs_must_be_positive(tmp_path):
    with pytest.raises(ValueError, match="jobs must be an integer >= 1"):
        execute_book.execute_book([], tmp_path / "cache", jobs=0)


def test_a_failing_notebook_is_reported_and_not_cached(tmp_path):
    good = _notebook(tmp_path / "good.ipynb", "print(6 * 7)")
    bad = _notebook(tmp_path / "bad.ipynb", "x = 1", "raise ValueError('the third cell fails: boom')")
    lines = []
    report = execute_book.execute_book([good, bad], tmp_path / "cache", jobs=2, log=lines.append)
    assert set(report["seconds"]) == {execute_book.os.path.relpath(p, ROOT) for p in (good, bad)}
    (failed_name, trace), = report["failed"].items()
    assert failed_name.endswith("bad.ipynb") and "boom" in trace
    assert any("FAILED" in line for line in lines)
    from jupyter_cache import get_cache
    import nbformat

    cache = get_cache(str(tmp_path / "cache"))
    assert len(cache.list_cache_records()) == 1
    record = cache.match_cache_notebook(nbformat.read(good, as_version=4))
    code = [c for c in cache.get_cache_bundle(record.pk).nb.cells if c.cell_type == "code"]
    assert code[0].outputs[0]["text"] == "42\n"
    with pytest.raises(KeyError):
        cache.match_cache_notebook(nbformat.read(bad, as_version=4))
    assert execute_book.main([str(bad), "--jobs", "1", "--cache", str(tmp_path / "cache2")]) == 1


def test_the_build_shows_the_executed_outputs_and_executes_nothing(tmp_path):
    """Two pages executed by the script; the cached build shows their outputs and runs no kernel."""
    book = tmp_path / "book"
    book.mkdir()
    _notebook(book / "one.ipynb", "print(sum(range(10)))")
    _notebook(book / "two.ipynb", "import math\nprint(math.factorial(7))")
    cache = tmp_path / "jupyter_cache"
    report = execute_book.execute_book(sorted(book.glob("*.ipynb")), cache, jobs=2, log=lambda _: None)
    assert report["failed"] == {} and len(report["seconds"]) == 2
    config = {"title": "tiny", "only_build_toc_files": True,
              "execute": {"execute_notebooks": "cache", "cache": str(cache), "stderr_output": "error"}}
    (book / "_config.yml").write_text(yaml.safe_dump(config))
    (book / "_toc.yml").write_text("format: jb-book\nroot: one\nchapters:\n  - file: two\n")
    from click.testing import CliRunner
    from jupyter_book.cli.main import build

    result = CliRunner().invoke(build, [str(book), "-W", "-n", "--keep-going"])
    assert result.exit_code == 0, result.output[-3000:]
    assert result.output.count("Using cached notebook") == 2
    assert "Executing notebook" not in result.output
    assert "45" in (book / "_build" / "html" / "one.html").read_text()
    assert "5040" in (book / "_build" / "html" / "two.html").read_text()


def test_the_shared_work_calls_the_study_sweeps_the_chapters_read():
    import re

    from rotorlab.figures import booktables as bt

    called = re.findall(r"bt\.(\w+)\(", execute_book.SHARED_WORK)
    assert called == ["audit_sweeps", "study5_extra_sweeps"]
    assert all(callable(getattr(bt, name)) for name in called)
    compile(execute_book.SHARED_WORK, "SHARED_WORK", "exec")


def test_failing_shared_work_stops_with_its_output():
    lines = []
    assert execute_book.prepare_shared_work("print(2 + 3)", log=lines.append) > 0.0
    assert lines and lines[0].startswith("shared work")
    with pytest.raises(RuntimeError, match=r"status 1(.|\n)*ZeroDivisionError"):
        execute_book.prepare_shared_work("print('before'); 1 / 0", log=lines.append)
