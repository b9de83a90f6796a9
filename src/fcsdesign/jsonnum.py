"""The one JSON-number policy of fcsdesign (documented in ``docs/cli.md``).

Every ``to_dict()`` and every ``--json`` output writes numbers through :func:`json_number`:

* a finite number is a JSON number;
* +∞ and −∞ are the strings ``"inf"`` and ``"-inf"`` (an infinite gain margin: no phase
  crossover on that side; an infinite bound: nothing finite passes);
* NaN and a missing value are ``null`` (not defined, or not computed; the accompanying
  ``note`` or ``verdict`` says which).

So the output is strict JSON (``json.dumps(..., allow_nan=False)`` never fails) and no
information is lost: an infinite margin is not confused with an undefined one.
"""

from __future__ import annotations

import math
from typing import Any


def json_number(x: Any) -> float | str | None:
    """``x`` as a strict-JSON value under the policy above (booleans and ints kept as such)."""
    if x is None or isinstance(x, bool):
        return x
    if isinstance(x, int):
        return x
    x = float(x)
    if math.isnan(x):
        return None
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x
