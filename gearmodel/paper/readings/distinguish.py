"""Whether an unknown sets a group of readings apart (e.g. those under which a claim
holds): a permutation test per unknown of :data:`SPACE`, seeded, with Holm's correction
for testing every unknown at once (:func:`tests`), and the words on it (:func:`text`).

An unknown is said to "distinguish" the group only when its Holm-adjusted p-value is
below the level: naming the unknown with the largest gap alone would always name one,
whether the group differs from the rest or is noise of a few readings.
"""

from dataclasses import dataclass

import numpy as np

from ...dynamics import checks
from .space import SPACE, Range

#: the root seed of the permutations (numpy SeedSequence)
SEED = 20261223
#: permutations per test; the smallest p-value they resolve is 1 / (N_PERM + 1)
N_PERM = 4999
#: the family-wise level of the Holm correction
ALPHA = 0.05


@dataclass(frozen=True)
class Tested:
    """One unknown tested: its name, the group's value against the others' in words, the
    gap (the statistic), the permutation p-value, the Holm-adjusted one and whether it
    distinguishes the group (adjusted p below the level)."""
    name: str
    effect: str
    gap: float
    p: float
    p_holm: float
    distinguishes: bool


def holm(p):
    """Returns Holm's step-down adjusted p-values of ``p`` (in ``p``'s order).

    Parameters
    ----------
    p : array_like
        p-values in [0, 1].

    Returns
    -------
    numpy.ndarray
        ``max_{j <= i} min(1, (m - j) p_(j))`` over the sorted p-values, put back in order.
    """
    p = np.asarray(p, float)
    m = p.size
    order = np.argsort(p, kind="stable")
    adj = np.minimum(1.0, np.maximum.accumulate((m - np.arange(m)) * p[order]))
    out = np.empty(m)
    out[order] = adj
    return out


def _unit(d, v):
    v = np.asarray(v, float)
    if d.log:
        return np.log(v / d.lo) / np.log(d.hi / d.lo)
    return (v - d.lo) / (d.hi - d.lo)


def _columns(res, pool):
    """Per unknown: the columns whose group-vs-rest mean gaps make its statistic (the unit
    coordinate of a range; one indicator per level of a choice) and the level names."""
    out = []
    for d in SPACE:
        v = res.values(d.name)[pool]
        if isinstance(d, Range):
            out.append((d, _unit(d, v)[:, None], None))
        else:
            out.append((d, np.stack([v == lev for lev in d.levels], 1).astype(float),
                        d.levels))
    return out


def _gaps(masks, cols):
    """The statistic of every mask row: |mean in - mean out| of a range's coordinate, half
    the summed level-share gaps (total variation) of a choice."""
    k = masks.sum(1, keepdims=True)
    inside = masks @ cols / k
    outside = (~masks) @ cols / (masks.shape[1] - k)
    gap = np.abs(inside - outside)
    return gap[:, 0] if cols.shape[1] == 1 else 0.5 * gap.sum(1)


def tests(res, idx, pool=None, n_perm=N_PERM, seed=SEED, alpha=ALPHA):
    """Returns a :class:`Tested` per unknown: whether it sets the readings ``idx`` apart
    from the other readings of ``pool``, by a permutation test (the group's labels
    shuffled over the pool ``n_perm`` times) with Holm's correction over the unknowns.

    Parameters
    ----------
    res : SearchResult
    idx : sequence of int
        The group (e.g. the readings under which a claim holds); those outside ``pool``
        are dropped.
    pool : sequence of int, optional
        The readings compared (default every drawn reading, 1 ... n: the default reading
        is not drawn).
    n_perm : int, optional
        Permutations, >= 1 (default :data:`N_PERM`).
    seed : int, optional
        Root of the permutations, >= 0 (default :data:`SEED`).
    alpha : float, optional
        The family-wise level, in (0, 1) (default :data:`ALPHA`).

    Returns
    -------
    list of Tested
        In ascending adjusted p, then name; empty when the group or its complement in the
        pool is empty (nothing to compare).
    """
    n_perm = checks.integer("n_perm", n_perm, 1)
    seed = checks.integer("seed", seed, 0)
    if not 0 < alpha < 1:
        raise ValueError(f"alpha must be in (0, 1), got {alpha!r}")
    pool = np.arange(1, len(res.readings)) if pool is None else np.asarray(pool, int)
    inside = np.isin(pool, np.asarray(idx, int))
    if inside.all() or not inside.any():
        return []
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    perms = rng.permuted(np.tile(inside, (n_perm, 1)), axis=1)
    masks = np.vstack([inside[None, :], perms])
    found = []
    for d, cols, levels in _columns(res, pool):
        g = _gaps(masks, cols)
        p = (1 + np.sum(g[1:] >= g[0] - 1e-12)) / (n_perm + 1)
        v = res.values(d.name)[pool]
        if levels is None:
            eff = (f"median {np.median(v[inside].astype(float)):.3g} (others "
                   f"{np.median(v[~inside].astype(float)):.3g})")
        else:
            lev = max(levels, key=lambda x: np.mean(v[inside] == x) - np.mean(v[~inside] == x))
            eff = (f"{lev} in {100 * np.mean(v[inside] == lev):.0f} % (others "
                   f"{100 * np.mean(v[~inside] == lev):.0f} %)")
        found.append((d.name, eff, float(g[0]), float(p)))
    adj = holm([f[3] for f in found])
    out = [Tested(n, e, g, p, float(a), bool(a < alpha))
           for (n, e, g, p), a in zip(found, adj)]
    return sorted(out, key=lambda t: (t.p_holm, t.name))


def text(tested, n_perm=N_PERM, alpha=ALPHA):
    """Returns the words on :func:`tests`: the unknowns that distinguish the group (with
    their values), or that none does, and every adjusted p-value.

    Parameters
    ----------
    tested : list of Tested
    n_perm : int, optional
        The permutations they were run with (default :data:`N_PERM`).
    alpha : float, optional
        The level (default :data:`ALPHA`).

    Returns
    -------
    str
        "" for an empty list.
    """
    if not tested:
        return ""
    yes = [t for t in tested if t.distinguishes]
    head = (f"of the {len(tested)} unknowns tested (a permutation test, {n_perm} "
            f"permutations, seeded; Holm's correction at {alpha:g}), ")
    head += ("; ".join(f"{t.name} distinguishes them ({t.effect})" for t in yes) if yes
             else "none distinguishes them from the other readings")
    return head + " (adjusted p: " + ", ".join(f"{t.name} {t.p_holm:.3g}" for t in tested) + ")"
