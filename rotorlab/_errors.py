"""The errors the solvers raise, defined below them so that every layer can name them.

:class:`ConvergenceError` is re-exported as ``rotorlab.ConvergenceError`` (and, for older
code, from :mod:`rotorlab.equilibrium`).

Examples
--------
>>> import rotorlab as rl
>>> issubclass(rl.ConvergenceError, RuntimeError), rl.ConvergenceError is ConvergenceError
(True, True)
"""


class ConvergenceError(RuntimeError):
    """A Newton iteration (static or in a time step) did not converge; the message says where."""
