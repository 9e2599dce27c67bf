"""What a solver needs from a model: the written contract that :class:`rotorlab.Rotor` and
:class:`rotorlab.jeffcott.JeffcottRotor` both implement.

The solvers (:func:`rotorlab.simulate`, :func:`rotorlab.static_equilibrium`, the
Newmark kernels) never look inside a model. They take an
:class:`rotorlab.OperatingPoint`, whose ``rotor`` is a :class:`Model`, and use only:

- its **DOF map** (``dofs``, ``n_dof``): part names to global indices, to record parts
  and to read a response (``resp.displacement("disc1", "x")``);
- its **ball bearings** (``ball_bearings``), whose ``vc_ratio()`` sets the fewest steps
  per revolution (:func:`rotorlab.operating_point.min_steps_per_rev`);
- its **equations of motion at an operating point** (:meth:`Model.equations_at`): an
  :class:`rotorlab.loads.EquationsOfMotion`, ``M a + C v + K q = f(t) + f_c(q, t)``, in
  SI units (kg, N s/m, N/m, N), with the point's speed, maneuver and cage setting;
- its **race-gap check** (:meth:`Model.check_displacement`): raise a ``ValueError``
  when a displacement leaves the range in which the model holds;
- where a run starts by default (:meth:`Model.rest_state`): its own static equilibrium,
  or ``None`` for the solvers' (:func:`rotorlab.equilibrium.start_state`).

A model may also name ``default_steps_per_rev`` (the steps per revolution of a point
that does not say; default :data:`rotorlab.operating_point.DEFAULT_STEPS_PER_REV`).
This follows the pattern of ROSS's ``Element`` (``M()``, ``K()``, ``G()``) and of
scipy's written ``OdeSolver`` contract: the solver is written once against the
contract, and a new model only has to fill it in.

Examples
--------
>>> import rotorlab as rl
>>> from rotorlab.jeffcott import paper_jeffcott
>>> all(isinstance(m, Model) for m in (rl.paper_rotor("table3"), paper_jeffcott()))
True
>>> missing(object())
['dofs', 'n_dof', 'ball_bearings', 'gravity', 'equations_at', 'check_displacement', 'rest_state']
"""
from __future__ import annotations

from typing import Protocol, runtime_checkable


@runtime_checkable
class DofMapLike(Protocol):
    """Names to indices: the DOF map of a model (:class:`rotorlab.DofMap`, :class:`rotorlab.jeffcott.JeffcottDofs`)."""

    @property
    def parts(self) -> list:
        """Part names, in the order of their DOFs."""

    def index(self, part: str, direction: str) -> int:
        """Global index of ``direction`` of ``part``; a ``ValueError`` for an unknown part or direction."""

    def indices(self, part: str):
        """All global indices of ``part`` (an int array)."""

    def label(self, k: int) -> str:
        """Name of DOF ``k``, e.g. ``'disc1.x'``."""


@runtime_checkable
class Model(Protocol):
    """The contract between a model and the solvers (see the module's docs).

    Attributes
    ----------
    dofs : DofMapLike
        The DOF map.
    n_dof : int
        Number of DOFs (``len`` of ``q``).
    ball_bearings : tuple of rotorlab.BallBearing
        The Hertzian ball bearings (may be empty: a linear model).
    gravity : float
        ``g`` along ``-y``, m/s^2 (sets the flight speed of a turn of load factor ``H``).
    """

    dofs: DofMapLike
    n_dof: int
    ball_bearings: tuple
    gravity: float

    def equations_at(self, point):
        """The equations of motion at ``point`` (an :class:`rotorlab.OperatingPoint` whose ``rotor``
        is this model): an :class:`rotorlab.loads.EquationsOfMotion` with ``operating_point=point``.

        Raises ``ValueError`` for a setting of the point the model cannot represent
        (a maneuver the Jeffcott rotor has no terms for, say).
        """

    def check_displacement(self, eom, q, when: str = "") -> None:
        """The race-gap check: raise ``ValueError`` if ``q`` (m, rad) leaves the range in which
        the model holds (beyond a bearing's race gap), naming the part, the limit and ``when``."""

    def rest_state(self, point, cage_angle: float = 0.0):
        """The state a run at ``point`` starts from when none is given: the model's own static
        equilibrium at rest (a :class:`rotorlab.State`), or ``None`` to leave it to the solvers'
        homotopy (:func:`rotorlab.equilibrium.equilibrium_at`)."""


#: The members of the contract, in the order :func:`missing` reports them.
MEMBERS = ("dofs", "n_dof", "ball_bearings", "gravity", "equations_at", "check_displacement", "rest_state")


def missing(model) -> list:
    """The members of :class:`Model` that ``model`` lacks (empty for a model that fills the contract).

    Examples
    --------
    >>> import rotorlab as rl
    >>> missing(rl.paper_rotor("table1"))
    []
    """
    return [name for name in MEMBERS if not hasattr(model, name)]
