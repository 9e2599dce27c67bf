"""Gluing a computed value into the book: the output that MyST-NB's ``{glue}`` roles read, at no import cost.

A chapter computes a number in a hidden cell and *glues* it; the prose then shows it with
``{glue:text}`` (or a figure with ``{glue:figure}``), so that no sentence types a number by hand.
MyST-NB reads a glued value from the cell's outputs: a display whose MIME types carry the prefix
``application/papermill.record/`` (none when the value is also shown) and whose metadata hold
``{"scrapbook": {"name": ..., "mime_prefix": ...}}``.

:func:`glue` writes exactly that output, as ``myst_nb.glue`` does (``tests/test_glue.py`` checks
the two give the same display, call for call). It exists for its cost: ``myst_nb.glue`` imports
``nbformat`` on its first call, and with it ``jsonschema``'s format checkers, which build a grammar
parser (``rfc3987_syntax``) at import; that first call took about 4 s on the loaded 2-core build
machine (3.5 s of it in ``rfc3987_syntax``), once in every chapter, while this one imports nothing
but IPython's display.

Examples
--------
>>> glue("answer", 42.0, display=False)      # outside a notebook the display goes nowhere
"""
from __future__ import annotations

#: The MIME-type prefix of a value glued without being shown (MyST-NB's ``GLUE_PREFIX``).
GLUE_PREFIX = "application/papermill.record/"


def glue(name: str, variable, display: bool = True) -> None:
    """Glue ``variable`` under ``name`` into the cell's outputs, for ``{glue:...}`` roles and directives.

    Parameters
    ----------
    name : str
        The name the book's text uses (``{glue:text}`name:.2f```); non-empty, unique in the chapter.
    variable : object
        The value; what is stored is its display (IPython's formatters: text, PNG for a figure, ...).
    display : bool
        Also show the value in the cell's output (default ``True``, as MyST-NB's ``glue``).

    Examples
    --------
    >>> glue("first_critical_speed", 203.4, display=False)
    >>> glue("", 1.0)
    Traceback (most recent call last):
    ...
    ValueError: name must be a non-empty string (the name the text refers to), got ''
    """
    if not isinstance(name, str) or not name:
        raise ValueError(f"name must be a non-empty string (the name the text refers to), got {name!r}")
    if not isinstance(display, bool):
        raise ValueError(f"display must be True or False, got {display!r}")
    from IPython.core.formatters import format_display_data
    from IPython.display import display as ipy_display

    mimebundle, metadata = format_display_data(variable)
    mime_prefix = "" if display else GLUE_PREFIX
    metadata["scrapbook"] = dict(name=name, mime_prefix=mime_prefix)
    ipy_display({mime_prefix + k: v for k, v in mimebundle.items()}, raw=True, metadata=metadata)
