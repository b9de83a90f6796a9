"""JSBSim plant source: trim and linearize a JSBSim aircraft into fcsdesign plants.

Needs the optional extra (``pip install 'fcsdesign[jsbsim]'``, jsbsim==1.3.3); importing
this package does not, the ``jsbsim`` module is imported on first use.

* :func:`linearize` - load, trim and linearize a model at a condition -> JSBSimLinearization
  (``.longitudinal`` [u, w, q, theta], ``.lateral`` [v|beta, p, r, phi], ``.trim``);
* :func:`trim`, :class:`TrimRequest`, :class:`TrimResult` - the trim alone;
* :func:`write_aircraft_file` - the result as an ``aircraft_data`` YAML (``form: matrices``);
* :func:`envelope` - open-loop modes over an altitude x speed grid -> Envelope;
* :func:`grid_aircraft` - the trimmed points of an altitude x speed grid as the conditions
  of one in-memory Aircraft (named ``h20000ft_v350kt``), the untrimmable ones as failures;
* :class:`~fcsdesign.jsbsim.driver.JSBSimPlant` - a trimmed model driven in workbench
  perturbation variables (what :mod:`fcsdesign.validation` flies a design's controller
  around).

See ``docs/jsbsim.md`` for the state transformation and the reduction from 12 states.
"""

from fcsdesign.jsbsim.envelope import Envelope, EnvelopePoint, envelope
from fcsdesign.jsbsim.errors import (
    JSBSimModelError,
    JSBSimUnavailableError,
    OutputExistsError,
    TrimError,
)
from fcsdesign.jsbsim.grid import GridFailure, grid_aircraft, grid_coordinates
from fcsdesign.jsbsim.linearize import (
    Airframe,
    FeedbackPath,
    JSBSimLinearization,
    linearize,
    linearize_trimmed,
    matched_relative_error,
)
from fcsdesign.jsbsim.model import jsbsim_version, load_fdm, start_engines
from fcsdesign.jsbsim.trim import TrimRequest, TrimResult, trim
from fcsdesign.jsbsim.writer import aircraft_document, write_aircraft_file

#: The jsbsim version the tests and the shipped files were produced with.
TESTED_JSBSIM = "1.3.3"

__all__ = [
    "TESTED_JSBSIM",
    "Airframe",
    "Envelope",
    "EnvelopePoint",
    "FeedbackPath",
    "GridFailure",
    "JSBSimLinearization",
    "JSBSimModelError",
    "JSBSimUnavailableError",
    "OutputExistsError",
    "TrimError",
    "TrimRequest",
    "TrimResult",
    "aircraft_document",
    "envelope",
    "grid_aircraft",
    "grid_coordinates",
    "jsbsim_version",
    "linearize",
    "linearize_trimmed",
    "load_fdm",
    "matched_relative_error",
    "start_engines",
    "trim",
    "write_aircraft_file",
]
