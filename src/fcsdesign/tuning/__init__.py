"""Tuning: how a design's gains are found, in one place.

* :mod:`.model` — the record (:class:`Tuning`, :class:`Step`, :class:`Candidate`) and
  :func:`apply_overrides`, the one place ``--gain`` overrides are checked and applied;
* :mod:`.rootlocus` — the gain that places a root-locus branch at a damping ratio;
* :mod:`.search` — the search with a requirement set as its constraint and an objective;
* :mod:`.pitch`, :mod:`.yaw_damper` — the procedures several design scripts share.
"""

from fcsdesign.tuning.model import Candidate, Step, Tuning, apply_overrides
from fcsdesign.tuning.rootlocus import branch_near, gain_for_damping, locus_at
from fcsdesign.tuning.search import Search, grid, search, settling_time

__all__ = [
    "Candidate",
    "Search",
    "Step",
    "Tuning",
    "apply_overrides",
    "branch_near",
    "gain_for_damping",
    "grid",
    "locus_at",
    "search",
    "settling_time",
]
