"""Source listings of rotorlab's own functions, for the book to show the code it runs.

A chapter that teaches an algorithm shows the function that computes it, read from the
installed package with ``inspect``, so that the text and the code cannot drift apart.
:func:`source_without_docstring` drops the docstring (the chapter's prose explains it) and any
decorator line named in ``drop_decorators``; :func:`code_listing` joins several into one fenced
Markdown block.

Examples
--------
>>> from rotorlab.bearing import hertz_load
>>> print(source_without_docstring(hertz_load).splitlines()[0])
def hertz_load(compression, contact_stiffness, exponent=HERTZ_EXPONENT):
"""
from __future__ import annotations

import ast
import inspect
import re
import textwrap


def source_without_docstring(func, *, drop_decorators=("lru_cache",)) -> str:
    """The source of ``func`` with its docstring (if any) and the named decorator lines removed.

    Parameters
    ----------
    func : callable
        A Python function, possibly wrapped by a decorator such as ``functools.lru_cache``
        (not a builtin or a compiled kernel's dispatcher).
    drop_decorators : tuple of str, optional
        Decorator lines that start with ``@`` followed by one of these names (``@lru_cache``,
        ``@functools.lru_cache(...)``) are left out.

    Examples
    --------
    >>> def f(x):
    ...     "Twice x."
    ...     return 2 * x
    >>> print(source_without_docstring(f))
    def f(x):
        return 2 * x
    """
    if not inspect.isfunction(inspect.unwrap(func)):
        raise ValueError(f"func must be a Python function, got {func!r}")
    lines = textwrap.dedent(inspect.getsource(inspect.unwrap(func))).splitlines()
    body = ast.parse("\n".join(lines)).body[0].body
    first = body[0]
    if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str):
        lines = lines[:first.lineno - 1] + lines[first.end_lineno:]
    names = "|".join(re.escape(name) for name in drop_decorators)
    dropped = re.compile(rf"@(\w+\.)*({names})\b") if names else None
    return "\n".join(line for line in lines if not (dropped and dropped.match(line.strip())))


def code_listing(*functions, docstrings: bool = False) -> str:
    """A fenced Python block (Markdown) with the source of each function, two blank lines apart.

    Parameters
    ----------
    *functions : callable
    docstrings : bool, optional
        Keep the docstrings (default: leave them out, see :func:`source_without_docstring`).

    Examples
    --------
    >>> def f(x):
    ...     "Twice x."
    ...     return 2 * x
    >>> print(code_listing(f))
    ```python
    def f(x):
        return 2 * x
    ```
    """
    if not functions:
        raise ValueError("code_listing needs at least one function")
    if not isinstance(docstrings, bool):
        raise ValueError(f"docstrings must be True or False, got {docstrings!r}")
    parts = [textwrap.dedent(inspect.getsource(f)).rstrip() if docstrings else source_without_docstring(f)
             for f in functions]
    return "```python\n" + "\n\n\n".join(parts) + "\n```"
