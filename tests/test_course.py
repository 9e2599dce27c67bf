"""The course scaffolding: the student edition, the deploy workflow, the launch configuration and
the teacher's page (book/how_to_use.ipynb).

The build tests use a tiny book in a temporary directory (one notebook page with an exercise and a
solution, executed never, the book's own sphinx-exercise and launch settings), so they take seconds
and run no rotorlab notebook.
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
# jupyter-book 1.x's own dependencies, on every build: sphinx-jupyterbook-latex calls docutils'
# traverse(), and its command line subclasses click's BaseCommand
pytestmark = [pytest.mark.filterwarnings("ignore:nodes.Node.traverse:PendingDeprecationWarning"),
              pytest.mark.filterwarnings("ignore:'BaseCommand' is deprecated:DeprecationWarning")]
SOLUTION_TEXT = "The worked answer is forty-two"
EXERCISE_TEXT = "Compute the answer to everything"


# --- a tiny book ----------------------------------------------------------------------------------

def _book_config() -> dict:
    return yaml.safe_load((ROOT / "_config.yml").read_text())


def _tiny_book(tmp_path: Path, *, hide_solutions: bool = False, repository_url: str | None = None,
               binderhub_url: str | None = None) -> Path:
    """A one-page book with the book's exercise extension and its repository / launch settings."""
    book = _book_config()
    config = {
        "title": "tiny",
        "only_build_toc_files": True,
        "execute": {"execute_notebooks": "off"},
        "parse": book["parse"],
        "repository": dict(book.get("repository", {})),
        "launch_buttons": dict(book.get("launch_buttons", {})),
        "sphinx": {"extra_extensions": ["sphinx_exercise"], "config": {}},
    }
    if hide_solutions:
        config["sphinx"]["config"]["hide_solutions"] = True
    if repository_url is not None:
        config["repository"]["url"] = repository_url
    if binderhub_url is not None:
        config["launch_buttons"]["binderhub_url"] = binderhub_url
    (tmp_path / "_config.yml").write_text(yaml.safe_dump(config))
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: page\n")
    page = "\n".join([
        "# A page",
        "",
        "```{exercise}",
        ":label: ex-tiny",
        "",
        EXERCISE_TEXT + ".",
        "```",
        "",
        "```{solution} ex-tiny",
        ":class: dropdown",
        "",
        SOLUTION_TEXT + ".",
        "```",
    ])
    notebook = {
        "cells": [{"cell_type": "markdown", "id": "text", "metadata": {}, "source": page},
                  {"cell_type": "code", "id": "code", "metadata": {}, "execution_count": None, "outputs": [],
                   "source": "answer = 6 * 7"}],
        "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
        "nbformat": 4, "nbformat_minor": 5,
    }
    (tmp_path / "page.ipynb").write_text(json.dumps(notebook))
    return tmp_path


def _run_build(path: Path) -> tuple[int, str]:
    """Build the tiny book in this process (after the first build, a build takes a second or two),
    warnings as errors (-W -n, as `make book`); return the exit code and the log."""
    from click.testing import CliRunner
    from jupyter_book.cli.main import build

    result = CliRunner().invoke(build, [str(path), "-W", "-n", "--keep-going", "-q"])
    return result.exit_code, result.output + (repr(result.exception) if result.exception else "")


def _build(path: Path) -> str:
    """Build the tiny book warning-free and return its page's HTML."""
    code, log = _run_build(path)
    assert code == 0, log[-3000:]
    return (path / "_build" / "html" / "page.html").read_text()


def _launch_links(html: str) -> list[str]:
    return re.findall(r'href="([^"]*/v2/gh/[^"]*)"', html)


@pytest.fixture(scope="module")
def default_page(tmp_path_factory):
    """The tiny book built with the book's own settings: solutions shown, today's launch settings."""
    return _build(_tiny_book(tmp_path_factory.mktemp("default")))


def test_a_warning_fails_the_tiny_build(tmp_path):
    """The harness is strict like `make book`: a page with a dangling reference does not build."""
    book = _tiny_book(tmp_path)
    notebook = json.loads((book / "page.ipynb").read_text())
    notebook["cells"][0]["source"] += "\n\nSee {ref}`no-such-label`."
    (book / "page.ipynb").write_text(json.dumps(notebook))
    code, log = _run_build(book)
    assert code != 0 and "no-such-label" in log


# --- the student edition ----------------------------------------------------------------------------

def test_hide_solutions_is_an_option_of_the_installed_sphinx_exercise():
    sphinx_exercise = pytest.importorskip("sphinx_exercise")
    source = Path(sphinx_exercise.__file__).read_text()
    assert 'add_config_value("hide_solutions"' in source


def test_student_build_drops_the_solution_and_keeps_the_exercise(tmp_path, default_page):
    teacher = default_page
    student = _build(_tiny_book(tmp_path, hide_solutions=True))
    assert EXERCISE_TEXT in teacher and EXERCISE_TEXT in student
    assert SOLUTION_TEXT in teacher
    assert SOLUTION_TEXT not in student


def test_make_book_student_writes_the_book_config_with_hide_solutions(tmp_path):
    """The Makefile's student config is the book's config plus hide_solutions, nothing else changed."""
    out = tmp_path / "_config_student.yml"
    done = subprocess.run(["make", "-s", "-C", str(ROOT), "student-config", f"STUDENT_CONFIG={out}",
                           f"PY={sys.executable}"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    student = yaml.safe_load(out.read_text())
    book = _book_config()
    assert student["sphinx"]["config"].pop("hide_solutions") is True
    assert student["execute"].pop("cache") == str(ROOT / "_build" / ".jupyter_cache")
    # jupyter-book resolves the local extensions' paths from the config file's folder
    for name, path in student["sphinx"].pop("local_extensions").items():
        assert (out.parent / path).resolve() == (ROOT / book["sphinx"]["local_extensions"][name]).resolve()
    book["sphinx"].pop("local_extensions")
    assert student == book


# --- deploy: the workflow runs the Makefile's commands ------------------------------------------

def _make_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text()
    return {m.group(1) for m in re.finditer(r"^([A-Za-z][\w-]*)\s*:(?!=)", text, re.M)}


def _workflow() -> dict:
    return yaml.safe_load((ROOT / ".github" / "workflows" / "book.yml").read_text())


def test_workflow_runs_only_makefile_targets_in_the_readme_order():
    workflow = _workflow()
    runs = [step["run"] for job in workflow["jobs"].values() for step in job["steps"] if "run" in step]
    make_calls = [line.split()[1] for run in runs for line in run.splitlines()
                  if line.strip().startswith("make ")]
    targets = _make_targets()
    assert make_calls, "the workflow calls no make target"
    assert set(make_calls) <= targets, set(make_calls) - targets
    # the README's commands, in its order: set-up, tests, then the book
    assert [c for c in make_calls if c in ("setup", "test", "book")] == ["setup", "test", "book"]
    # every shell line is a make call or a plain file operation, never a second build recipe
    others = [line.strip() for run in runs for line in run.splitlines()
              if line.strip() and not line.strip().startswith("make ")]
    assert all(not re.search(r"jupyter-book|pytest|pip install", line) for line in others), others
    readme = (ROOT / "README.md").read_text()
    assert all(f"make {c}" in readme for c in set(make_calls))


def test_workflow_publishes_the_html_book_with_the_pages_actions():
    workflow = _workflow()
    steps = [step for job in workflow["jobs"].values() for step in job["steps"]]
    uses = [step.get("uses", "").split("@")[0] for step in steps]
    assert "actions/upload-pages-artifact" in uses and "actions/deploy-pages" in uses
    upload = next(s for s in steps if s.get("uses", "").startswith("actions/upload-pages-artifact"))
    assert upload["with"]["path"] == "_build/html"
    assert workflow["permissions"]["pages"] == "write" and workflow["permissions"]["id-token"] == "write"


# --- launch: Binder's environment is the book's --------------------------------------------------

def _pins(path: Path) -> dict[str, str]:
    pins = {}
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, version = line.split("==")
            pins[name.lower().replace("_", "-")] = version
    return pins


def test_binder_requirements_are_environment_txt_pins():
    binder = _pins(ROOT / "binder" / "requirements.txt")
    assert binder == _pins(ROOT / "environment.txt")
    assert len(binder) > 50


def test_binder_postbuild_installs_rotorlab_and_the_lab_extension():
    post = (ROOT / "binder" / "postBuild").read_text().splitlines()
    commands = [line.strip() for line in post if line.strip() and not line.startswith("#")]
    assert "pip install --no-deps -e ." in commands
    assert "python lab/install.py" in commands
    assert (ROOT / "binder" / "postBuild").stat().st_mode & 0o111, "postBuild must be executable"
    assert (ROOT / "binder" / "runtime.txt").read_text().strip() == "python-3.11"


def test_launch_button_appears_only_with_a_repository_and_a_binderhub(tmp_path, default_page):
    """Today's settings (no repository URL, no BinderHub) build warning-free with the download
    buttons and no launch button; with both set, the page links to Binder on the configured branch."""
    assert _launch_links(default_page) == [] and "launch-buttons" not in default_page
    assert "download-source-button" in default_page
    launched = _build(_tiny_book(tmp_path, repository_url="https://github.com/example-org/rotorlab",
                                 binderhub_url="https://mybinder.org"))
    links = _launch_links(launched)
    assert links, "no Binder launch link"
    branch = _book_config()["repository"]["branch"]
    assert any(link.startswith(f"https://mybinder.org/v2/gh/example-org/rotorlab/{branch}?urlpath=lab/tree/")
               and link.endswith("page.ipynb") for link in links), links


# --- the teacher's page: the syllabus cannot drift from the book ------------------------------------

EXERCISE_LABEL = re.compile(r"\{exercise(?:-start)?\}[^\n]*\n(?:[ \t]*:[\w-]+:[^\n]*\n)*?[ \t]*:label:[ \t]*(\S+)")


def _sources(path: Path) -> str:
    if path.suffix == ".ipynb":
        return "\n".join("".join(c["source"]) for c in json.loads(path.read_text())["cells"]
                         if c["cell_type"] == "markdown")
    return path.read_text()


def _book_exercise_labels() -> set[str]:
    labels = set()
    for path in list((ROOT / "book").glob("*.ipynb")) + list((ROOT / "book").glob("*.md")):
        labels.update(EXERCISE_LABEL.findall(_sources(path)))
    return labels


def test_every_exercise_the_syllabus_names_is_in_the_book():
    page = json.loads((ROOT / "book" / "how_to_use.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in page["cells"])
    named = set(re.findall(r"[\"'`](ex-[\w-]+)[\"'`]", text))
    labels = _book_exercise_labels()
    assert len(labels) > 40 and named
    assert named <= labels, sorted(named - labels)


def test_every_chapter_the_syllabus_names_is_in_the_toc():
    page = json.loads((ROOT / "book" / "how_to_use.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in page["cells"] if c["cell_type"] == "code")
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    in_toc = {toc["root"].removeprefix("book/")}
    in_toc |= {c["file"].removeprefix("book/") for part in toc["parts"] for c in part["chapters"]}
    named = set(re.findall(r'chapters=\(([^)]*)\)', text))
    chapters = {c for group in named for c in re.findall(r'"(\w+)"', group)}
    assert chapters, "the page names no chapter"
    # the seven core chapters are written on other branches: until they are merged, their files
    # (and so their toc entries) may be missing; a chapter file that exists must be in the toc
    core = {"rigid_rotor", "internal_damping", "runup", "directional_spectra", "fluid_film",
            "critical_speeds_design", "balancing"}
    missing = {c for c in chapters - in_toc
               if c not in core or list((ROOT / "book").glob(f"{c}.*"))}
    assert not missing, missing
