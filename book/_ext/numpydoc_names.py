"""Sphinx extension: two numpydoc habits that napoleon mis-reads, fixed before it runs.

1. An entry that lists several names, ``H, speed, yaw_rate : float`` (or just
   ``x_line, y_line``), in a Parameters or Attributes section: napoleon takes the
   extra names for types. Each name gets its own entry with the shared type and
   description.
2. A property or attribute docstring whose first line is prose with a colon,
   ``Largest distance from the mean position: m``: napoleon takes the prose for a
   type. The colon becomes a comma.
"""
from __future__ import annotations

import re

_SECTIONS = {"parameters", "other parameters", "attributes", "keyword arguments"}
_MULTI = re.compile(r"^([A-Za-z_*]\w*(?:\s*,\s*[A-Za-z_*]\w*)+)\s*(?::\s*(.*))?$")
_PROSE_COLON = re.compile(r"^(\S+\s+[^:`]*?):\s+(\S.*)$")


def _split_entries(lines):
    out, section, i = [], None, 0
    while i < len(lines):
        line = lines[i]
        nxt = lines[i + 1] if i + 1 < len(lines) else ""
        if line.strip() and re.fullmatch(r"-{3,}", nxt.strip() or "x"):
            section = line.strip().lower()
            out += [line, nxt]
            i += 2
            continue
        match = _MULTI.match(line) if section in _SECTIONS else None
        if match:
            names = [n.strip() for n in match.group(1).split(",")]
            kind = match.group(2)
            body = []
            i += 1
            while i < len(lines) and (not lines[i].strip() or lines[i][:1].isspace()):
                if not lines[i].strip() and i + 1 < len(lines) and lines[i + 1].strip() \
                        and not lines[i + 1][:1].isspace():
                    break
                body.append(lines[i])
                i += 1
            for name in names:
                out.append(f"{name} : {kind}" if kind else name)
                out.extend(body)
            continue
        out.append(line)
        i += 1
    return out


def _process(app, what, name, obj, options, lines):
    if what in ("attribute", "property", "data") and lines:
        match = _PROSE_COLON.match(lines[0])
        if match:
            lines[0] = f"{match.group(1)}, {match.group(2)}"
    lines[:] = _split_entries(lines)


def setup(app):
    app.connect("autodoc-process-docstring", _process, priority=400)   # before napoleon (500)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
