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
    """Region table of a sweep, like the paper's Tables 4-7; prints as Markdown."""

    parameter: str
    rows: list
    sweep: str
    part: str
    direction: str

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
        return "\n".join(lines)

    def __str__(self):
        return self.to_markdown()

    def _repr_markdown_(self):
        return (f"Motion of {self.part} ({self.direction} spectrum), {self.sweep} sweep\n\n"
                + self.to_markdown())
