"""The course plans of the teacher's page: weeks of chapters, their exercises and hours, as tables.

The teacher's page (``book/how_to_use.ipynb``) lays out two ten-week plans. Each week names its
chapters and, where it does not set them all, the exercises it picks; the exercises are read from
the chapters' own sources, so a plan never lists an exercise the book does not have, and the
tables follow the chapters when they change. Nothing here computes physics: it reads the book's
sources (a notebook's Markdown cells, or a MyST Markdown file) and writes Markdown.

Examples
--------
>>> import tempfile, pathlib
>>> book = pathlib.Path(tempfile.mkdtemp())
>>> _ = (book / "ch.md").write_text("```{exercise}\\n:label: ex-a\\n\\nx\\n```\\n\\n```{exercise}\\n:label: ex-b\\n```\\n")
>>> exercise_labels(book, "ch")
['ex-a', 'ex-b']
>>> week = Week("Topic", chapters=("ch",), lecture=2, lab=1.5, homework=3, pick=("ex-b",))
>>> week.set_exercises(book), week.hours
(['ex-b'], 6.5)
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from .. import _checks
from .booktables import markdown_table

#: An exercise's label: the first ``:label:`` option of an ``{exercise}`` (or ``{exercise-start}``) directive.
EXERCISE_LABEL = re.compile(r"\{exercise(?:-start)?\}[^\n]*\n(?:[ \t]*:[\w-]+:[^\n]*\n)*?[ \t]*:label:[ \t]*(\S+)")


def _book(book) -> Path:
    path = Path(book)
    if not path.is_dir():
        raise ValueError(f"book must be the folder of the book's chapters, got {str(book)!r} (not a folder)")
    return path


def chapter_text(book, name: str) -> str:
    """The Markdown of chapter ``name`` in the folder ``book``: a notebook's Markdown cells, or a MyST file.

    Parameters
    ----------
    book : str or Path
        The folder of the chapters (``book/`` of the repository).
    name : str
        The chapter's file name without its suffix; ``name.ipynb`` is read first, then ``name.md``.

    Returns
    -------
    str

    Examples
    --------
    >>> import tempfile, pathlib
    >>> book = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (book / "page.md").write_text("# A page")
    >>> chapter_text(book, "page")
    '# A page'
    """
    book = _book(book)
    notebook = book / f"{name}.ipynb"
    if notebook.exists():
        cells = json.loads(notebook.read_text())["cells"]
        return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    page = book / f"{name}.md"
    if not page.exists():
        raise ValueError(f"name must be a chapter of {book}, got {name!r} (no {name}.ipynb or {name}.md)")
    return page.read_text()


def exercise_labels(book, name: str) -> list:
    """The exercise labels of chapter ``name``, in the order the chapter sets them.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> book = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (book / "page.md").write_text("```{exercise}\\n:class: dropdown\\n:label: ex-one\\n```")
    >>> exercise_labels(book, "page")
    ['ex-one']
    """
    return EXERCISE_LABEL.findall(chapter_text(book, name))


@dataclass(frozen=True)
class Week:
    """One week of a course plan: its topic, chapters, estimated hours and exercises.

    Parameters
    ----------
    topic : str
    chapters : tuple of str
        The chapters' file names (without suffix), in teaching order.
    lecture, lab, homework : float
        Hours in the lecture room, running the chapters' notebooks in class, and on the exercises (>= 0).
    pick : tuple of str
        The exercises set from a chapter; from a chapter none is picked from, all of its exercises.

    Examples
    --------
    >>> Week("Balancing", chapters=("balancing",), lecture=2, lab=1.5, homework=3).hours
    6.5
    """

    topic: str
    chapters: tuple
    lecture: float
    lab: float
    homework: float
    pick: tuple = ()

    def __post_init__(self):
        for name in ("lecture", "lab", "homework"):
            _checks.non_negative(name, getattr(self, name), "h")
        if not self.chapters or not all(isinstance(c, str) for c in self.chapters):
            raise ValueError(f"chapters must be a non-empty tuple of chapter names, got {self.chapters!r}")

    @property
    def hours(self) -> float:
        """Lecture, lab and homework together, h."""
        return self.lecture + self.lab + self.homework

    def set_exercises(self, book) -> list:
        """The labels of the exercises this week sets, chapter by chapter (see ``pick``)."""
        found = {c: exercise_labels(book, c) for c in self.chapters}
        unknown = set(self.pick) - {x for labels in found.values() for x in labels}
        if unknown:
            raise ValueError(f"pick must name exercises of the week's chapters {self.chapters}, got "
                             f"{sorted(unknown)} (not found in them)")
        return [x for labels in found.values() for x in ([x for x in labels if x in self.pick] or labels)]


def plan_hours(plan) -> float:
    """The hours of a whole plan (a sequence of :class:`Week`), h.

    Examples
    --------
    >>> plan_hours([Week("a", ("x",), 2, 1.5, 3), Week("b", ("y",), 2, 2, 3.5)])
    14.0
    """
    return float(sum(w.hours for w in plan))


def syllabus_table(plan, book) -> str:
    """A plan as a Markdown table: week, topic, chapters, the exercises set and the hours.

    Chapters are written as ``{doc}`` and exercises as ``{numref}`` roles, so the built book links them.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> book = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (book / "ch.md").write_text("```{exercise}\\n:label: ex-a\\n```")
    >>> print(syllabus_table([Week("Topic", ("ch",), 2, 1.5, 3)], book).splitlines()[-1])
    | 1 | Topic | {doc}`ch` | {numref}`ex-a` | 6.5 (2 + 1.5 + 3) |
    """
    rows = []
    for number, week in enumerate(plan, start=1):
        chapters = ", ".join(f"{{doc}}`{c}`" for c in week.chapters)
        labels = week.set_exercises(book)
        listed = ", ".join(f"{{numref}}`{label}`" for label in labels) or "the chapter's problem set"
        rows.append((number, week.topic, chapters, listed,
                     f"{week.hours:g} ({week.lecture:g} + {week.lab:g} + {week.homework:g})"))
    return markdown_table(("week", "topic", "chapters", "exercises", "hours (lecture + lab + homework)"), rows)
