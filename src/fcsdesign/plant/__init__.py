"""Linear plants: named python-control state-space models of the airframe."""

from fcsdesign.plant.lateral import lateral, lateral_data
from fcsdesign.plant.longitudinal import longitudinal, longitudinal_data

__all__ = ["lateral", "lateral_data", "longitudinal", "longitudinal_data"]
