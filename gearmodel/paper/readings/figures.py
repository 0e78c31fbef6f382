"""The figures of a search, as chapter 11 draws them: what to count and to show, read from
the result and handed to the drawing functions of :mod:`gearmodel.viz.readings`, and
their captions, written from the same result."""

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


def histogram_caption(res):
    """Returns the caption of :func:`histogram`, its counts read from ``res``.

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult

    Returns
    -------
    str
    """
    ids31, full = SECTIONS["3.1"], res.held()
    return (f"The number of claims that hold per reading. Left: section 3.1's "
            f"{len(ids31)} claims ({', '.join(ids31)}), judged on every one of the "
            f"{len(res.readings)} readings. Right: all {len(SEARCHED)} searched claims, on "
            f"the {int((full >= 0).sum())} readings judged on every section. Red line: the "
            f"book's default reading at the search's resolution ({res.held(ids31)[0]} and "
            f"{full[0]} claims hold).")


def parameters_caption(res, ids=None):
    """Returns the caption of :func:`parameters`.

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult
    ids : sequence of str, optional
        The claims counted, as for :func:`parameters`.

    Returns
    -------
    str
    """
    ids = SECTIONS["3.1"] if ids is None else ids
    n = int((res.held(ids) >= 0).sum())
    return (f"The number of the {len(ids)} claims of section 3.1 that hold, over {n} "
            f"readings, against each of the {len(SPACE)} unknowns searched: a scatter for a "
            f"range (the book's default as a red line), the mean and the spread per level "
            f"for a choice (n: the readings at that level).")


def claim_shares_caption(res):
    """Returns the caption of :func:`claim_shares`.

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult

    Returns
    -------
    str
    """
    judged = sorted({s.judged for s in settle(res)})
    return (f"For each of the {len(SEARCHED)} searched claims, the share of the readings "
            f"that judged it ({' or '.join(map(str, judged))} readings) under which it is "
            f"reproduced (green) and reproduced qualitatively (orange); at the right, the "
            f"readings under which it holds of those that judged it.")


def best_readings_caption(recomputed):
    """Returns the caption of :func:`best_readings`.

    Parameters
    ----------
    recomputed : sequence of gearmodel.paper.readings.best.Recomputed
        As for :func:`best_readings`.

    Returns
    -------
    str
    """
    def source(r):
        # a profiled axis is the reading's most favourable scale, not a fit: said so
        return (", profiled" if getattr(r.inputs, "axis_source", "") == "profiled" else "")

    names = [("the default reading" if r.index == 0 else f"reading {r.index}")
             + f" ($\\omega_{{ref}}$ = {r.inputs.ref:.1f}{source(r)})" for r in recomputed]
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
    axis = ("its own frequency axis (fitted, or where profiled its most favourable scale "
            "of the band)" if any(source(r) for r in recomputed) else
            "its own fitted frequency axis")
    return (f"The paper's figure 6 recomputed under {listed}, side by side, each on "
            f"{axis}: the bifurcation diagram of $x_{{10}}$ (top) and the "
            f"maximal Lyapunov exponent (bottom) with the chaos threshold "
            f"{study.CHAOS_THRESHOLD:g}.")
