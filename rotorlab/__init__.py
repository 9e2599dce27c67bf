"""rotorlab: the nonlinear vibration of an aero-engine rotor on ball bearings in maneuvering flight.

The package follows the book's table of contents:

- :mod:`rotorlab.beam_derivation`, :mod:`rotorlab.elements` - the Rayleigh-beam element, discs, supports
- :mod:`rotorlab.bearing` - the Hertzian ball bearing
- :mod:`rotorlab.fluid_film` - short journal bearings (Ocvirk): speed-dependent, cross-coupled supports
- :mod:`rotorlab.assembly` - the global matrices and the DOF map
- :mod:`rotorlab.presets` - the paper's rotors
- :mod:`rotorlab.maneuver_derivation`, :mod:`rotorlab.maneuvers`, :mod:`rotorlab.loads` - maneuvers, unbalance, gravity and maneuver loads
- :mod:`rotorlab.operating_point` - the operating point (a plain frozen value) and the settings' defaults
- :mod:`rotorlab.model` - the contract a solver needs from a model (the Rotor and the Jeffcott rotor fill it)
- :mod:`rotorlab.equilibrium` - static equilibrium on the ball bearings
- :mod:`rotorlab.newmark`, :mod:`rotorlab.newmark_fast` - Newmark-beta time integration
- :mod:`rotorlab.runner`, :mod:`rotorlab.transient`, :mod:`rotorlab.simulate` - the shared runner (and its
  solver registry), runs through a time-varying maneuver, and ``simulate``, which dispatches between them
- :mod:`rotorlab.response` - the time response and the state to continue from
- :mod:`rotorlab.modal` - modal analysis, Campbell diagram, critical speeds, unbalance response
- :mod:`rotorlab.design_margins`, :mod:`rotorlab.balancing` - API 684 amplification factors and separation
  margins; influence-coefficient balancing
- :mod:`rotorlab.classify`, :mod:`rotorlab.classify_rotor`, :mod:`rotorlab.chaos`, :mod:`rotorlab.spectrum` - reading nonlinear motion
- :mod:`rotorlab.oracles` - the forced oscillators (Ueda, Duffing, two-tone) the classifiers are checked on
- :mod:`rotorlab.jeffcott` - the Jeffcott rotor, linear and on the ball bearing (the on-ramp)
- :mod:`rotorlab.rigid_rotor` - the gyroscopic rigid rotor on two supports, its Campbell diagram in closed form
- :mod:`rotorlab.runup` - run-up through a critical speed at a constant angular acceleration
- :mod:`rotorlab.floquet` - periodic orbits by shooting, Floquet multipliers, Lyapunov spectrum
- :mod:`rotorlab.sweeps`, :mod:`rotorlab.regions`, :mod:`rotorlab.cache` - bifurcation sweeps, region tables, the cache
- :mod:`rotorlab.paper` - the paper's reported results as data, and the rule that compares a sweep with them
- the layers run model -> solvers -> instruments -> figures, without a cycle (``tests/test_layers.py``)
- :mod:`rotorlab.figures` - the top layer: matplotlib figures (``plotting``, ``plotting_nonlinear``), the
  book's explorers (``widgets``, ``explorers_*``, ``explorers_web``) and tables (``booktables``); nothing
  below imports it at module level (result objects import their ``.plot()`` lazily), and ``import rotorlab``
  loads only its matplotlib figures
"""
import atexit as _atexit
import gc as _gc

from ._version import __version__

# A process that has used rotorlab holds a few hundred thousand objects (numba's compiled kernels,
# sympy, matplotlib), and Python's exit runs several full garbage collections over them: 0.3-0.7 s
# at the end of every kernel, 26 kernels in each of the book's two executions. At exit, freezing
# them (moving them out of the collector's reach) skips that work; only cyclic garbage left at exit
# goes unfinalised, which Python does not promise to finalise anyway (the data model's note on
# ``__del__``). tests/test_exit.py checks the behaviour.
_atexit.register(_gc.freeze)

from .assembly import DofMap, Rotor, rayleigh_coefficients
from .bearing import BallBearing
from .elements import BearingRing, Disc, LinearBearing, ShaftElement
from .presets import paper_rotor, preset_parameters
from .loads import (EquationsOfMotion, equations_of_motion, flight_speed, maneuver_load, maneuver_matrices,
                    unbalance_vectors)
from .maneuvers import (DEFAULT_YAW_RATE, Maneuver, ManeuverTerms, entering_turn, level_turn, load_case,
                        maneuver_terms, pull_up, roll)
from .response import State, TimeResponse
from ._errors import ConvergenceError
from .equilibrium import Equilibrium, static_equilibrium
from .simulate import min_steps_per_rev, simulate
from .operating_point import OperatingPoint
from .model import Model
from .jeffcott import JeffcottRotor, jeffcott_bearing, paper_jeffcott
from .rigid_rotor import RigidRotor

from .modal import (CampbellResult, ModalResult, UnbalanceResponse, campbell, critical_speeds, modal,
                    unbalance_response)
from .figures import plotting
from .chaos import largest_lyapunov, neighbour_divergence, rotor_lyapunov, zero_one_test
from .classify import KINDS, MIN_SAMPLES, Motion, MotionClass, classify_motion
from .classify_rotor import classify_response, classify_strobe
from .spectrum import (DirectionalSpectrum, Spectrum, amplitude_spectrum, directional_spectrum, orbit,
                       response_directional_spectrum, spectrum, waterfall)
from .regions import Region, RegionTable
from .sweeps import Bifurcation, bifurcation
from .cache import Cache
from .fluid_film import FluidFilmBearing, ShortJournalBearing, on_fluid_film_bearings
from .design_margins import amplification_factor, half_power_band, required_separation_margin, separation_margin
from .balancing import correction_masses, influence_coefficients
from .runup import RunUp, runup
from .rational import continued_fraction, convergents, phase_miss, semiconvergents
from .spectrum import WhirlRadii, synchronous_amplitude, whirl_radii

#: The public names: everything above, and nothing else, is rotorlab's top-level API
#: (``tests/test_boundaries.py`` checks that the list and the imports agree).
__all__ = [
    "__version__", "DofMap", "Rotor", "rayleigh_coefficients", "BallBearing", "BearingRing", "Disc",
    "LinearBearing", "ShaftElement", "paper_rotor", "preset_parameters", "EquationsOfMotion",
    "equations_of_motion", "flight_speed", "maneuver_load", "maneuver_matrices", "unbalance_vectors",
    "DEFAULT_YAW_RATE", "Maneuver", "ManeuverTerms", "entering_turn", "level_turn", "load_case",
    "maneuver_terms", "pull_up", "roll", "State", "TimeResponse", "ConvergenceError", "Equilibrium",
    "static_equilibrium", "min_steps_per_rev", "simulate", "OperatingPoint", "Model", "JeffcottRotor",
    "jeffcott_bearing", "paper_jeffcott", "RigidRotor", "CampbellResult", "ModalResult", "UnbalanceResponse",
    "campbell", "critical_speeds", "modal", "unbalance_response", "plotting", "largest_lyapunov",
    "neighbour_divergence", "rotor_lyapunov", "zero_one_test", "KINDS", "MIN_SAMPLES", "Motion",
    "MotionClass", "classify_motion", "classify_response", "classify_strobe", "DirectionalSpectrum",
    "Spectrum", "amplitude_spectrum", "directional_spectrum", "orbit", "response_directional_spectrum",
    "spectrum", "waterfall", "Region", "RegionTable", "Bifurcation", "bifurcation", "Cache",
    "FluidFilmBearing", "ShortJournalBearing", "on_fluid_film_bearings", "amplification_factor",
    "half_power_band", "required_separation_margin", "separation_margin", "correction_masses",
    "influence_coefficients", "RunUp", "runup",
    "continued_fraction", "convergents", "phase_miss", "semiconvergents", "WhirlRadii", "synchronous_amplitude",
    "whirl_radii",
]
