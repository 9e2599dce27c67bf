"""The course plans of the teacher's page (rotorlab.figures.syllabus), on the book's own chapters."""
import json
import re
from pathlib import Path

import pytest

from rotorlab.figures.syllabus import Week, chapter_text, exercise_labels, plan_hours, syllabus_table

BOOK = Path(__file__).resolve().parents[1] / "book"


def _directives(name):
    # an independent count: every {exercise} / {exercise-start} directive opening in the chapter's Markdown
    nb = json.loads((BOOK / f"{name}.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    return len(re.findall(r"^`{3,}\{exercise(?:-start)?\}", text, flags=re.M))


@pytest.mark.parametrize("name", ["jeffcott", "balancing", "floquet", "directional_spectra"])
def test_every_exercise_directive_gives_one_distinct_label(name):
    labels = exercise_labels(BOOK, name)
    assert len(labels) == _directives(name) > 0
    assert len(set(labels)) == len(labels) and all(x.startswith("ex-") for x in labels)
    assert all(f":label: {x}" in chapter_text(BOOK, name) for x in labels)


def test_a_week_sets_its_picks_or_all_and_counts_its_hours(tmp_path):
    (tmp_path / "a.md").write_text("```{exercise}\n:label: ex-a1\n```\n\n````{exercise}\n:class: x\n:label: ex-a2\n````\n")
    (tmp_path / "b.md").write_text("```{exercise-start}\n:label: ex-b1\n```\n")
    week = Week("t", chapters=("a", "b"), lecture=2, lab=1.5, homework=3.5, pick=("ex-a2",))
    assert week.set_exercises(tmp_path) == ["ex-a2", "ex-b1"]        # picked from a, all of b
    assert Week("t", ("a",), 1, 1, 1).set_exercises(tmp_path) == ["ex-a1", "ex-a2"]
    assert week.hours == 7.0 and plan_hours([week, week]) == 14.0
    table = syllabus_table([week], tmp_path).splitlines()
    assert len(table) == 3 and "{numref}`ex-a2`, {numref}`ex-b1`" in table[-1] and "7 (2 + 1.5 + 3.5)" in table[-1]


@pytest.mark.parametrize("call, word", [
    (lambda p: Week("t", ("a",), -1, 1, 1), "lecture"),
    (lambda p: Week("t", (), 1, 1, 1), "chapters"),
    (lambda p: Week("t", ("a",), 1, 1, 1, pick=("ex-zz",)).set_exercises(p), "pick"),
    (lambda p: chapter_text(p, "nope"), "name"),
    (lambda p: chapter_text(p / "missing", "a"), "book"),
])
def test_bad_input_names_the_parameter(tmp_path, call, word):
    (tmp_path / "a.md").write_text("```{exercise}\n:label: ex-a1\n```\n")
    with pytest.raises(ValueError, match=word):
        call(tmp_path)
