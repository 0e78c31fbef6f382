"""The figures of a search, as chapter 11 draws them: what to count and to show, read from
the result and handed to the drawing functions of :mod:`gearmodel.viz.readings`."""

from ...viz import readings as draw
from .. import study
from .report import settle
from .result import SEARCHED, SECTIONS
from .space import SPACE


def histogram(res):
    """Returns a figure: the number of claims that hold per reading, for section 3.1's
    claims over every reading and for all searched claims over the fully judged ones,
    with the default reading marked.

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    return draw.histogram([(res.held(ids), len(ids), what) for ids, what in (
        (SECTIONS["3.1"], "section 3.1's claims"), (SEARCHED, "all searched claims"))])


def parameters(res, ids=None):
    """Returns a figure: the claims that hold per reading against each unknown of the
    search (a scatter for a range, the mean and the spread per level for a choice).

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult
    ids : sequence of str, optional
        The claims counted (default section 3.1's, judged on every reading).

    Returns
    -------
    matplotlib.figure.Figure
    """
    ids = SECTIONS["3.1"] if ids is None else ids
    return draw.parameters(res.held(ids), len(ids), SPACE, res.values)


def claim_shares(res):
    """Returns a figure: for each searched claim, the share of the readings that judged it
    under which it is reproduced and reproduced qualitatively.

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    return draw.claim_shares(settle(res))


def best_readings(recomputed):
    """Returns a figure: figure 6 (the bifurcation diagram over the exponent) of each
    recomputed reading, side by side, each on its own fitted axis.

    Parameters
    ----------
    recomputed : sequence of gearmodel.paper.readings.best.Recomputed
        As :func:`gearmodel.paper.readings.best.recompute` returns them, the default first.

    Returns
    -------
    matplotlib.figure.Figure
    """
    panels = []
    for r in recomputed:
        d = r.inputs.diagram("baseline")
        what = "default reading" if r.index == 0 else f"reading {r.index}"
        panels.append((f"{what}: omega_ref = {r.inputs.ref:.1f}", d.bif, d.curve,
                       r.inputs.ref))
    return draw.diagrams(panels, study.CHAOS_THRESHOLD)
