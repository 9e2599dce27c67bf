"""The errors the solvers raise, defined below them so that every layer can name them.

:class:`ConvergenceError` is re-exported as ``rotorlab.ConvergenceError`` (and, for older
code, from :mod:`rotorlab.equilibrium`).

Examples
--------
>>> import rotorlab as rl
>>> issubclass(rl.ConvergenceError, RuntimeError), rl.ConvergenceError is ConvergenceError
(True, True)
"""
import functools


class ConvergenceError(RuntimeError):
    """A Newton iteration (static or in a time step) did not converge; the message says where."""


def keyword_options(*positional: str, example: str):
    """Decorate a public call whose options (everything after ``positional``) are keyword-only.

    Python would refuse an extra positional argument with "takes 2 positional arguments but 3
    were given"; this says which arguments are positional and how to call it now (``example``),
    so that a call written for an older order, e.g. ``static_equilibrium(rotor, H, speed)``,
    is told what to write instead of being misread.

    Examples
    --------
    >>> @keyword_options("model", "speed", example="run(rotor, 1000.0, H=0.5)")
    ... def run(model, speed=None, *, H=0.0):
    ...     return speed, H
    >>> run("rotor", 1000.0, H=0.5)
    (1000.0, 0.5)
    >>> run("rotor", 1000.0, 0.5)
    Traceback (most recent call last):
    ...
    TypeError: run() takes model, speed by position and every option by keyword (got 3 positional arguments); call it as run(rotor, 1000.0, H=0.5)
    """
    def wrap(function):
        @functools.wraps(function)
        def checked(*args, **kwargs):
            if len(args) > len(positional):
                raise TypeError(f"{function.__name__}() takes {', '.join(positional)} by position and every "
                                f"option by keyword (got {len(args)} positional arguments); call it as {example}")
            return function(*args, **kwargs)
        return checked
    return wrap
