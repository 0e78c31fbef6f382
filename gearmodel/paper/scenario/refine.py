"""A continued branch refined over one of its steps (:func:`refined`): the step of the
period-1 branch that holds its last Neimark–Sacker point also holds a grazing, and the
coarse branch's points cannot tell which of the two changes the stability; the branch
continued again over that step with small steps can (:func:`refine_window`)."""

import math

import numpy as np

from ...orbits import BRANCH_SETTINGS
from ...services import cache
from .transitions import last_pass

#: the step of the refined continuation, w_h*
REFINE_DS = 0.002


def refine_window(br, omega):
    """Returns ``(lo, hi)``: the branch's step (its two computed points) around the
    parameter value ``omega`` (None when the branch does not pass it).

    Parameters
    ----------
    br : OrbitBranch
    omega : float

    Returns
    -------
    None or (float, float)
    """
    w = np.asarray(br.values, float)
    hit = np.nonzero((w[:-1] - omega) * (w[1:] - omega) <= 0)[0]
    if hit.size == 0:
        return None
    i = hit[-1]
    return float(min(w[i], w[i + 1])), float(max(w[i], w[i + 1]))


def refined(p, br, lo, hi, ds=REFINE_DS):
    """Returns the period-1 branch continued again from its last pass through ``lo`` to
    ``hi`` with steps of at most ``ds`` (the same steps per mesh period as ``br``), from
    the results cache.

    Parameters
    ----------
    p : GearParams
        The model of ``br``.
    br : OrbitBranch
        The coarse branch (continued in omega; ``n_steps`` steps per mesh period).
    lo, hi : float
        The interval (w_h*, 0 < lo < hi, ``lo`` on the branch).
    ds : float > 0
        The largest step (default :data:`REFINE_DS`).

    Returns
    -------
    OrbitBranch
    """
    if not 0 < lo < hi:
        raise ValueError(f"lo and hi must satisfy 0 < lo < hi, got {lo!r}, {hi!r}")
    if not ds > 0:
        raise ValueError(f"ds must be > 0, got {ds!r}")
    x = last_pass(br, lo)
    if x is None:
        raise ValueError(f"lo must lie on the branch, got {lo!r}")
    # h_max giving the coarse branch's steps per mesh period at lo
    h = 2 * math.pi / (lo * br.n_steps) * (1 - 1e-9)
    return cache.continuation(p, lo, hi, x_guess=x, h_max=h,
                              settings=BRANCH_SETTINGS.replace(ds=ds, ds_max=ds))
