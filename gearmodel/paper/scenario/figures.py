"""The figures of chapter 10 from the scenario itself: each computes what its drawing in
:mod:`gearmodel.viz.scenario` needs (the table of transitions, which rotations wind)
and draws it there."""

from ...viz import scenario as drawing
from .census import census_shares
from .crossings import largest_modulus
from .rotations import winds
from .transitions import branch_rows, transitions


def scenario_figure(sc, bif, omega_ref):
    """Returns figure 6a redrawn with the scenario's branches and the transitions of
    :func:`~.transitions.transitions` (:func:`gearmodel.viz.scenario.scenario_figure`).

    Parameters
    ----------
    sc : Scenario
    bif : gearmodel.Bifurcation
        The brute-force diagram (every frequency from the paper's initial state).
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    return drawing.scenario_figure(sc, bif, transitions(sc, omega_ref), omega_ref)


def rotation_figure(sc, omega_ref, ns_turns=None):
    """Returns the rotation-number figure of ``sc.rotations``, filled where they wind
    around the orbit (:func:`~.rotations.winds`;
    :func:`gearmodel.viz.scenario.rotation_figure`).

    Parameters
    ----------
    sc : Scenario
    omega_ref : float
    ns_turns : None or float
        The critical multiplier's angle per mesh period at the Neimark-Sacker point.

    Returns
    -------
    matplotlib.figure.Figure
    """
    return drawing.rotation_figure(sc.rotations, [winds(r) for r in sc.rotations],
                                   omega_ref, ns_turns)


def cases_figure(panels, omega_ref):
    """Returns the small multiples of figures 13a, 22a, 32a (or any cases) redrawn, each
    branch's transitions labelled as in :func:`~.transitions.branch_rows`
    (:func:`gearmodel.viz.scenario.cases_figure`).

    Parameters
    ----------
    panels : sequence of (title, bif, branch, params)
        The brute-force :class:`gearmodel.Bifurcation`, the period-1
        :class:`gearmodel.orbits.OrbitBranch` and the GearParams of each panel.
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    return drawing.cases_figure(panels, [branch_rows(br, omega_ref) for _, _, br, _ in panels],
                                omega_ref)


def multiplier_figure(sc, rows, omega_ref):
    """Returns the figure of the largest |mu| along the period-1 branch (a) and the
    extra branches (b) with their transitions
    (:func:`gearmodel.viz.scenario.multiplier_figure`).

    Parameters
    ----------
    sc : Scenario
    rows : list of dict
        From :func:`~.transitions.transitions`.
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    def curves(branches):
        return [(b.k, b.values, largest_modulus(b)) for b in branches]

    one = [r for r in rows if r["k"] == 1]
    panels = [("(a) the period-1 branch", curves((sc.branch,)), one)]
    if sc.extra:
        ks = sorted({br.k for br in sc.extra})
        panels.append((f"(b) the period-{', '.join(map(str, ks))} branches",
                       curves(sc.extra), [r for r in rows if r["k"] > 1]))
    return drawing.multiplier_figure(panels, omega_ref)


def census_figure(rows):
    """Returns the census figure (:func:`gearmodel.viz.scenario.census_figure`) of the
    rows of :func:`~.census.census_rows`.

    Parameters
    ----------
    rows : list of dict

    Returns
    -------
    matplotlib.figure.Figure
    """
    return drawing.census_figure(*census_shares(rows))
