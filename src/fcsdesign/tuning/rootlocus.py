"""The classical root-locus step: the loop gain that places a branch at a damping ratio.

The architecture is built with a unit probe gain (``probe``), the loop is broken at
``signal`` with every other loop closed (:func:`fcsdesign.analysis.loops.break_loop`), and
the root locus of ``K L`` for ``K >= 0`` (:func:`fcsdesign.analysis.rootlocus.root_locus`,
negative feedback) is searched for the smallest ``K`` at which a branch — the one starting
nearest the open-loop pole ``near``, or any branch — reaches ``zeta`` (Ogata, *Modern Control
Engineering*, 5th ed. (2010) §6.2; Etkin & Reid (1996) §8.4 for the pitch damper).
"""

from __future__ import annotations

import numpy as np

from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.rootlocus import RootLocus, root_locus
from fcsdesign.architectures.base import Architecture
from fcsdesign.errors import DesignError
from fcsdesign.tuning.model import Candidate


def locus_at(probe: Architecture, signal: str) -> RootLocus:
    """Root locus of the loop of ``probe`` broken at ``signal`` (negative feedback)."""
    return root_locus(break_loop(list(probe.blocks), signal), sign=1)


def branch_near(locus: RootLocus, pole: complex) -> int:
    """The branch of ``locus`` that starts nearest ``pole`` (its upper-half-plane copy)."""
    lam = complex(pole)
    lam = lam if lam.imag >= 0 else lam.conjugate()
    return int(np.argmin(np.abs(locus.branches[0] - lam)))


def gain_for_damping(probe: Architecture, signal: str, zeta: float, *,
                     near: complex | None = None, what: str = "",
                     gain: str = "K") -> Candidate:
    """The candidate holding the loop gain ``K`` (under ``gain``) at which the branch near
    ``near`` (or any branch) first reaches ``zeta``, with its root locus. A DesignError says
    so when no gain does."""
    rl = locus_at(probe, signal)
    branch = branch_near(rl, near) if near is not None else None
    pt = rl.gain_for_damping(zeta, branch=branch)
    if pt is None:
        raise DesignError(f"{probe.name}: no gain on the {signal} root locus gives "
                          f"{(what + ' ') if what else ''}zeta = {zeta}")
    return Candidate({gain: float(pt.K)}, True, None, locus=rl, branch=branch,
                     note=f"{signal} root locus: K = {pt.K:.6g} gives zeta {zeta}",
                     architecture=probe)
