"""Static stability, trim and steady manoeuvres (the analysis level; no dynamics).

* :func:`longitudinal_statics` — neutral points, static and manoeuvre margins (stick fixed
  and stick free), elevator per g, stick-force gradients, forward CG limit, mounting angles;
* :func:`trim_table` / :func:`trim` — trim α and δe from the 2×2 trim matrix over speed and CG;
* :func:`steady_sideslip`, :func:`steady_turn`, :func:`turn_sweep`, :func:`engine_out_trim`,
  :func:`crosswind_landing` — lateral-directional steady flight;
* :func:`estimates` — tail-volume derivative estimates against the file's values.
"""

from fcsdesign.statics.coefficients import (
    LongitudinalCoefficients,
    from_components,
    from_condition,
)
from fcsdesign.statics.estimates import Estimate, EstimateTable, estimates
from fcsdesign.statics.lateral import (
    CrosswindLanding,
    EngineOutTrim,
    SteadySideslip,
    TurnPoint,
    TurnSweep,
    crosswind_landing,
    engine_out_trim,
    steady_sideslip,
    steady_turn,
    turn_sweep,
)
from fcsdesign.statics.longitudinal import (
    LongitudinalStatics,
    TrimPoint,
    TrimTable,
    coefficients,
    longitudinal_statics,
    neutral_point_offset,
    pull_up,
    trim,
    trim_table,
    weight_coefficient,
)
from fcsdesign.statics.wind_tunnel import WingBodyTest, wing_body_from_test

__all__ = [
    "CrosswindLanding", "EngineOutTrim", "Estimate", "EstimateTable", "LongitudinalCoefficients",
    "LongitudinalStatics", "SteadySideslip", "TrimPoint", "TrimTable", "TurnPoint", "TurnSweep",
    "coefficients", "crosswind_landing", "engine_out_trim", "estimates", "from_components",
    "from_condition", "longitudinal_statics", "neutral_point_offset", "pull_up",
    "steady_sideslip", "steady_turn", "trim", "trim_table", "turn_sweep", "weight_coefficient",
    "WingBodyTest", "wing_body_from_test",
]
