"""Region tables of a sweep: intervals of the swept value with one kind of motion each,
and the frequency content of each interval, like the paper's Tables 4-7.

:meth:`rotorlab.sweeps.Bifurcation.regions` builds them; a table prints as Markdown.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Region:
    """One interval ``[start, stop]`` of swept values with the same motion, and its spectral lines (orders)."""

    label: str
    kind: str
    period: int
    start: float
    stop: float
    n_values: int
    orders: tuple


def _order_text(o):
    return "f_r" if o == 1.0 else f"{o:g} f_r"


@dataclass(frozen=True)
class RegionTable:
    """Region table of a sweep, like the paper's Tables 4-7; prints as Markdown.

    ``values``, ``extended`` and ``unsettled`` count the sweep's values, those that ran
    longer because they had not settled (up to ``max_extension`` extra revolutions),
    and those that ended ``"unsettled"`` (:meth:`rotorlab.sweeps.Bifurcation.settling_counts`);
    the Markdown form states them below the table.

    Examples
    --------
    >>> rows = [Region("period-1", "periodic", 1, 500.0, 900.0, 17, (1.0,)),
    ...         Region("unsettled", "unsettled", None, 925.0, 925.0, 1, (0.088, 1.0))]
    >>> print(RegionTable("speed", rows, "up", "disc1", "x", values=18, extended=2, unsettled=1,
    ...                   max_extension=900).to_markdown())
    | speed interval | motion | frequency content |
    |---|---|---|
    | [500, 900] | period-1 | f_r |
    | 925 | unsettled | 0.088 f_r, f_r |
    <BLANKLINE>
    2 of 18 values had not settled after the first run and ran longer (up to 900 more revolutions); 1 ended unsettled.
    """

    parameter: str
    rows: list
    sweep: str
    part: str
    direction: str
    values: int = 0
    extended: int = 0
    unsettled: int = 0
    max_extension: int = 0

    def summary(self) -> dict:
        """Label -> list of ``(start, stop)`` intervals (the layout of the paper's Tables 5-7)."""
        out = {}
        for r in self.rows:
            out.setdefault(r.label, []).append((r.start, r.stop))
        return out

    def to_markdown(self) -> str:
        lines = [f"| {self.parameter} interval | motion | frequency content |", "|---|---|---|"]
        for r in self.rows:
            span = f"[{r.start:g}, {r.stop:g}]" if r.start != r.stop else f"{r.start:g}"
            lines.append(f"| {span} | {r.label} | {', '.join(_order_text(o) for o in r.orders) or '-'} |")
        return "\n".join(lines) + ("\n\n" + self.settling_note() if self.values else "")

    def settling_note(self) -> str:
        """One sentence: how many values needed a longer run, and how many ended unsettled."""
        cap = (f" (up to {self.max_extension} more revolutions)" if self.max_extension
               else " (the sweep ran none longer: max_extension = 0)")
        return (f"{self.extended} of {self.values} values had not settled after the first run and ran "
                f"longer{cap}; {self.unsettled} ended unsettled.")

    def __str__(self):
        return self.to_markdown()

    def _repr_markdown_(self):
        return (f"Motion of {self.part} ({self.direction} spectrum), {self.sweep} sweep\n\n"
                + self.to_markdown())
