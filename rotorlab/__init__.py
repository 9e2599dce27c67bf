"""rotorlab: the nonlinear vibration of an aero-engine rotor on ball bearings in maneuvering flight.

The package follows the book's table of contents:

- :mod:`rotorlab.beam_derivation`, :mod:`rotorlab.elements` - the Rayleigh-beam element, discs, supports
- :mod:`rotorlab.bearing` - the Hertzian ball bearing
- :mod:`rotorlab.assembly` - the global matrices and the DOF map
- :mod:`rotorlab.presets` - the paper's rotors
- :mod:`rotorlab.modal` - modal analysis, Campbell diagram, critical speeds, unbalance response
- :mod:`rotorlab.plotting` - matplotlib figures
"""
from .assembly import DofMap, Rotor, rayleigh_coefficients
from .bearing import BallBearing
from .elements import BearingRing, Disc, LinearBearing, ShaftElement
from .presets import paper_rotor, preset_parameters

__version__ = "0.1.0"
from .modal import (CampbellResult, ModalResult, UnbalanceResponse, campbell, critical_speeds, modal,
                    unbalance_response)
from . import plotting
