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


def renamed_options(**new_names: str):
    """Decorate a public call one of whose options was renamed (old name -> new name, as keywords).

    Python would refuse the old keyword with "got an unexpected keyword argument"; this says what
    the option is called now, so that code written for the older name is told what to write.
    The old name is not accepted: one concept has one name.

    Examples
    --------
    >>> @renamed_options(cage_angle0="cage_angle")
    ... def angles(t, *, cage_angle=0.0):
    ...     return cage_angle
    >>> angles(0.0, cage_angle=0.5)
    0.5
    >>> angles(0.0, cage_angle0=0.5)
    Traceback (most recent call last):
    ...
    TypeError: angles(): the option cage_angle0 is now called cage_angle (angles(..., cage_angle=0.5))
    """
    def wrap(function):
        @functools.wraps(function)
        def checked(*args, **kwargs):
            for old, new in new_names.items():
                if old in kwargs:
                    raise TypeError(f"{function.__name__}(): the option {old} is now called {new} "
                                    f"({function.__name__}(..., {new}={kwargs[old]!r}))")
            return function(*args, **kwargs)
        return checked
    return wrap
