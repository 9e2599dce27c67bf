"""Sphinx extension: let ``{glue:text}`` format NumPy scalars.

Under NumPy 2 the text form of a NumPy scalar is ``np.float64(0.51)``, which
myst-nb's glue cannot read as a number, so ``{glue:text}`key:.2f``` fails with
a warning unless every notebook converts with ``float()`` first. This unwraps
``np.float64(...)``, ``np.int64(...)`` and friends before myst-nb formats them.
"""
from __future__ import annotations

import re

_NUMPY_SCALAR = re.compile(r"^\s*np\.(?:float|int|uint|complex|bool_?)\w*\((.*)\)\s*$", re.DOTALL)


def _unwrapping(format_plain_text):
    def wrapper(text, fmt_spec):
        match = _NUMPY_SCALAR.match(text)
        return format_plain_text(match.group(1) if match else text, fmt_spec)

    wrapper.__wrapped__ = format_plain_text
    return wrapper


def setup(app):
    from myst_nb.ext.glue import crossref, roles

    for module in (roles, crossref):
        if not hasattr(module.format_plain_text, "__wrapped__"):
            module.format_plain_text = _unwrapping(module.format_plain_text)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
