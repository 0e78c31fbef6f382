"""What a search says, as facts read from a
:class:`gearmodel.paper.readings.result.SearchResult` (nothing here computes a diagram): the
readings ranked, each claim's settled verdict ("holds under N of the M readings
searched", or "under none of them"), the readings described by what differs from the
default, the readings under which claims hold together and what sets a group of readings
apart from the design."""

import math
from dataclasses import dataclass

import numpy as np

from .result import NOT_JUDGED, SEARCHED, SECTIONS, VERDICTS
from .space import SPACE, Range, defaults


def rank(res, ids=None):
    """Returns the readings' indices, best first: most claims of ``ids`` holding, then most
    reproduced (not only qualitatively), then the lower index (the default reading first).

    Parameters
    ----------
    res : SearchResult
    ids : sequence of str, optional
        Claim ids (default every searched claim); readings on which some were not judged
        are left out.

    Returns
    -------
    numpy.ndarray of int
    """
    ids = SEARCHED if ids is None else ids
    held = res.held(ids)
    cols = np.stack([res.column(c) for c in ids], axis=1)
    rep = np.sum(cols == 2, axis=1)
    ok = np.flatnonzero(held >= 0)
    order = sorted(ok, key=lambda i: (-held[i], -rep[i], i))
    return np.array(order, dtype=int)


@dataclass(frozen=True)
class Settled:
    """The settled verdict on one claim over a search: how many readings judged it, under
    how many it is reproduced and reproduced qualitatively, the best such reading (index,
    or -1) and the verdict's sentence."""
    id: str
    judged: int
    reproduced: int
    qualitative: int
    best: int
    default: str
    text: str


def settle(res):
    """Returns the :class:`Settled` verdict of every searched claim.

    "holds under N of the M readings searched (best: reading i)" when some reading
    reproduces it, at least qualitatively; "holds under none of the M readings searched"
    otherwise (the ReScience [¬Re] form: a negative result with its search space).

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    list of Settled
        In the order of :data:`SEARCHED`.
    """
    out = []
    h_all, h_31 = res.held(), res.held(SECTIONS["3.1"])
    for cid in SEARCHED:
        col = res.column(cid)
        judged = int(np.sum(col != NOT_JUDGED))
        n_r, n_q = int(np.sum(col == 2)), int(np.sum(col == 1))
        # the best reading for the claim: reproduced before qualitatively, then the
        # most claims holding (all searched, then section 3.1's), then the lower index
        cand = np.flatnonzero((col == 1) | (col == 2))
        best = int(min(cand, key=lambda i: (-col[i], -h_all[i], -h_31[i], i))) \
            if cand.size else -1
        default = VERDICTS.get(int(col[0]), "not judged")
        if n_r + n_q == 0:
            text = f"holds under none of the {judged} readings searched"
        else:
            kind = "reproduced" if n_r else "reproduced qualitatively"
            text = (f"holds under {n_r + n_q} of the {judged} readings searched ({n_r} "
                    f"reproduced, {n_q} qualitatively); best: reading {best} ({kind})")
        out.append(Settled(cid, judged, n_r, n_q, best, default, text))
    return out


def describe(reading):
    """Returns a reading in one line, naming only what differs from the default.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES`.

    Returns
    -------
    str
        "name = value" pairs separated by ", " (ranges to 3 significant digits), or
        "the book's default reading".
    """
    r = dict(defaults(), **reading)
    bits = []
    for d in SPACE:
        v, dv = r[d.name], d.default
        if isinstance(d, Range):
            if d.integer and int(v) != int(dv):
                bits.append(f"{d.name} = {int(v)}")
            elif not d.integer and not math.isclose(v, dv, rel_tol=1e-9):
                bits.append(f"{d.name} = {v:.3g}")
        elif v != dv:
            bits.append(f"{d.name} = {v}")
    return ", ".join(bits) if bits else "the book's default reading"


def summary(res):
    """Returns the search in a few lines: its size, the default reading's and the best
    reading's scores, and the claims that hold under no reading.

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    str
    """
    full = res.held()
    n_full = int(np.sum(full >= 0))
    best = rank(res)[0]
    b31 = rank(res, SECTIONS["3.1"])[0]
    none = [s.id for s in settle(res) if s.reproduced + s.qualitative == 0]
    n31 = len(SECTIONS["3.1"])
    return "\n".join([
        f"{len(res.readings)} readings (the default and {res.meta['n']} drawn, seed "
        f"{res.meta['seed']}); {n_full} judged on all {len(SEARCHED)} searched claims",
        f"default reading: {full[0]} of {len(SEARCHED)} claims hold",
        f"best reading ({best}): {full[best]} of {len(SEARCHED)} hold; "
        f"{describe(res.readings[best])}",
        f"best on section 3.1 ({b31}): {res.held(SECTIONS['3.1'])[b31]} of {n31} hold; "
        f"{describe(res.readings[b31])}",
        "hold under no reading: " + (", ".join(none) if none else "none")])


def reproducing(res, ids):
    """Returns the readings under which every claim of ``ids`` holds, best first.

    Parameters
    ----------
    res : SearchResult
    ids : sequence of str
        Claim ids.

    Returns
    -------
    list of int
        Reading indices where each of ``ids`` is reproduced or reproduced qualitatively,
        ranked as :func:`rank` ranks section 3.1.
    """
    ok = np.ones(len(res.readings), dtype=bool)
    for cid in ids:
        ok &= np.isin(res.column(cid), (1, 2))
    order = rank(res, SECTIONS["3.1"])
    return [int(i) for i in order if ok[i]]


def _unit(d, v):
    """The unit coordinate of a range's values (log for a log range)."""
    v = np.asarray(v, float)
    if d.log:
        return np.log(v / d.lo) / np.log(d.hi / d.lo)
    return (v - d.lo) / (d.hi - d.lo)


def apart(res, idx, top=3):
    """Returns, in words, the unknowns that most set the readings ``idx`` apart from the
    whole design: for a range the holders' median against the design's, for a choice the
    level over-represented among them.

    Parameters
    ----------
    res : SearchResult
    idx : sequence of int
        Reading indices (e.g. those under which a claim holds).
    top : int, optional
        How many unknowns to name (default 3).

    Returns
    -------
    str
        E.g. "e_v: median 0.31 (design 0.1); mesh_sign: literal in 92 % (design 50 %)",
        or "" for no readings.
    """
    idx = np.asarray(idx, dtype=int)
    if idx.size == 0:
        return ""
    drawn = np.arange(1, len(res.readings))
    found = []
    for d in SPACE:
        v = res.values(d.name)
        if isinstance(d, Range):
            u_all, u_sel = _unit(d, v[drawn]), _unit(d, v[idx])
            gap = abs(np.median(u_sel) - np.median(u_all))
            found.append((gap, f"{d.name}: median {np.median(v[idx].astype(float)):.3g} "
                               f"(design {np.median(v[drawn].astype(float)):.3g})"))
        else:
            best = max(d.levels, key=lambda lev: np.mean(v[idx] == lev) - np.mean(v[drawn] == lev))
            gap = np.mean(v[idx] == best) - np.mean(v[drawn] == best)
            found.append((gap, f"{d.name}: {best} in {100 * np.mean(v[idx] == best):.0f} % "
                               f"(design {100 * np.mean(v[drawn] == best):.0f} %)"))
    found.sort(key=lambda t: -t[0])
    return "; ".join(text for _, text in found[:top])
