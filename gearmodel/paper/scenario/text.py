"""The prose of chapter 10 (notebooks/10_scenario.py), in one place: its opening
sentences, the figures' captions, the rows of its tables, the printed summaries and the
Markdown sections on the paper's claims and on locking. Every number in them is
computed (passed in or read from the :class:`~.compute.Scenario`); every sentence is
worded only as the numbers support it. The chapter's prose stays in this one module,
past the house's ~500 lines, because that is where an author looks for it; the
conclusions drawn from the chapter's facts (the opening and the claims section) are in
:mod:`.claims_text`."""

import numpy as np

from .locking import LOCK_TOL, PAPER_COUNTS, locked_windows, locking_facts, repeat_gap
from .rotations import OFFSET, winds


#: what each kind of transition means, for the table
EVENT_MEANING = {
    "fold": "fold (saddle-node): a multiplier +1; the branch turns, a jump with hysteresis",
    "period-doubling": "period doubling: a multiplier -1",
    "neimark-sacker": "Neimark-Sacker: a complex pair crosses |mu| = 1 (a torus)",
    "grazing": "grazing: the orbit touches a clearance boundary (contact lost or regained)",
    "branch-point": "branch point",
}



#: the book's labels of the chapter's figures, tables and locking section, which its
#: captions and Markdown refer to
FIG_BRANCH, FIG_ROTATION = "fig-scenario-branch", "fig-scenario-rotation"
TAB_TRANSITIONS, TAB_WINDOWS = "tab-scenario-transitions", "tab-scenario-windows"
TAB_CASES = "tab-scenario-cases"
SEC_LOCKING = "sec-scenario-locking"


def _numref(label):
    return f"{{numref}}`{label}`"


# --- the figures' captions and the tables' cells, in the chapter's order ---

def scenario_caption(sc, bif, s, omega_basins):
    """Returns the caption of the figure of the branches
    (:func:`~.figures.scenario_figure`).

    Parameters
    ----------
    sc : Scenario
        Its ``extra`` branches give the periods named.
    bif : gearmodel.Bifurcation
        The brute-force diagram drawn in panel (a).
    s : Settings
        The resolution of the scenario.
    omega_basins : float
        The w_h* of the basin picture, where the extra branches start.

    Returns
    -------
    str
    """
    extra_k = sorted({br.k for br in sc.extra})
    return (f"(a) The brute-force diagram of $x_{{10}}$ (grey; "
            f"{bif.omega.size} frequencies, each from the paper's initial state) "
            f"with the period-1 branch (black) and the period-"
            f"{', '.join(map(str, extra_k)) or '(none)'} branches "
            f"(green; continued {s.span:g} in $\\omega_h^*$ either side of "
            f"$\\omega_h^*$ = {omega_basins:g}, where the basins find them); solid: "
            f"stable, dashed: unstable; red markers: the transitions of "
            f"{_numref(TAB_TRANSITIONS)} "
            f"(F fold, PD period doubling, NS Neimark–Sacker, G grazing). "
            f"(b) Carried sweeps over {s.n_omega} frequencies, {s.n_transient} "
            f"transient mesh periods and {s.n_points} samples each, up (red) and "
            f"down (blue).")


def transitions_table(rows):
    """Returns the cells and the header of the table of transitions: one row per
    transition.

    Parameters
    ----------
    rows : list of dict
        From :func:`~.transitions.transitions`.

    Returns
    -------
    cells : list of tuple
        Label, kind, branch, w_h*, paper axis, detail.
    header : tuple of str
    """
    return ([(r["label"], r["kind"], r["branch"], f"{r['omega']:.6f}", f"{r['paper']:.2f}",
              r["detail"]) for r in rows],
            ("", "transition", "branch", "w_h*", "paper axis", "detail"))


def meanings_table(rows):
    """Returns the cells and the header of the table under the table of transitions:
    what each kind of transition found means (:data:`EVENT_MEANING`).

    Parameters
    ----------
    rows : list of dict
        From :func:`~.transitions.transitions`.

    Returns
    -------
    cells : list of tuple
        Kind, meaning.
    header : tuple of str
    """
    return ([(k, EVENT_MEANING[k]) for k in EVENT_MEANING if any(r["kind"] == k for r in rows)],
            ("transition", "meaning"))


def rotation_caption(sc, s):
    """Returns the caption of the figure of the rotation numbers
    (:func:`~.figures.rotation_figure`).

    Parameters
    ----------
    sc : Scenario
        Its ``rotations`` are counted.
    s : Settings
        The resolution of the scenario.

    Returns
    -------
    str
    """
    return (f"(a) Rotation number per mesh period of the attractor reached "
            f"from a state {OFFSET:g} off the unstable period-1 orbit in "
            f"$\\delta$, around that orbit, "
            f"at {len(sc.rotations)} frequencies past the Neimark–Sacker point "
            f"({s.rotation_transient} transient mesh periods, "
            f"{s.rotation_points} points); open circles: the points do not lie on a "
            f"circle around the orbit (scenario.winds). Dashed: the angle of the "
            f"critical multiplier "
            f"at the Neimark–Sacker point. (b) The section points at the first "
            f"frequency in the $(\\delta, \\dot\\delta)$ plane, at every mesh period "
            f"(the eccentric terms' phase differs from one to the next, so the "
            f"circle is drawn once per phase: a band).")


def basin_caption(s, omega_basins, omega_ref):
    """Returns the caption of the figure of the basins
    (:func:`gearmodel.viz.scenario.basin_figure`).

    Parameters
    ----------
    s : Settings
        The resolution of the scenario.
    omega_basins : float
        The w_h* of the basin picture.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    str
    """
    return (f"Basins of attraction at $\\omega_h^*$ = {omega_basins:g} "
            f"(paper axis {omega_basins * omega_ref:.1f}): the attractor reached from each "
            f"initial $(\\delta, \\dot\\delta)$ of a {s.grid} × {s.grid} grid, the "
            f"other components those of the period-1 orbit continued from "
            f"$\\omega_h^*$ = 1, after {s.basin_transient} mesh periods; stars: "
            f"the attractors' section points; black: diverged.")


#: the caption of the figure of the redrawn cases (:func:`~.figures.cases_figure`)
CASES_CAPTION = ("The paper's figures 13a, 22a and 32a redrawn: the brute-force diagram "
                 "(grey, each frequency from the paper's initial state) with the continued "
                 "period-1 branch (solid: stable, dashed: unstable) and its transitions "
                 f"(labels as in {_numref(TAB_CASES)}).")


#: the caption of the figure of the multipliers (:func:`~.figures.multiplier_figure`)
MULTIPLIERS_CAPTION = ("The largest Floquet multiplier modulus $|\\mu|$ along (a) the "
                       "period-1 branch and (b) the period-4 branches (of the map over "
                       "four mesh periods), dots at the computed points; dashed: the unit "
                       "circle $|\\mu| = 1$, below which the orbit is stable; red "
                       "markers: the transitions at their critical multiplier's modulus "
                       f"(labels as in {_numref(TAB_TRANSITIONS)}).")


def cases_table(cases, case_rows):
    """Returns the cells and the header of the table of the redrawn cases: the
    transitions of each redrawn figure's period-1 branch.

    Parameters
    ----------
    cases : sequence of (case, figure number)
        The cases, as passed to :func:`~.compute.case_branches`.
    case_rows : dict of str to list of dict
        Per case, its transitions (the second result of
        :func:`~.compute.case_branches`).

    Returns
    -------
    cells : list of tuple
        Figure, label, kind, w_h*, paper axis, detail.
    header : tuple of str
    """
    return ([(f"the paper's figure {fig_no}", r["label"], r["kind"], f"{r['omega']:.6f}",
              f"{r['paper']:.2f}", r["detail"])
             for case, fig_no in cases for r in case_rows[case]],
            ("redrawn", "", "transition", "w_h*", "paper axis", "detail"))


# --- the Markdown sections (the claims section is in :mod:`.claims_text`) ---

#: the columns of the table of locked windows
WINDOWS_HEADER = ("p/q", "from (w_h*)", "to (w_h*)", "paper axis", "width (w_h*)",
                  "width (paper)")


def windows_table(sc, omega_ref):
    """Returns the cells and the header of the table of the locked windows of the
    locking scan (:func:`~.locking.locked_windows`).

    Parameters
    ----------
    sc : Scenario
    omega_ref : float

    Returns
    -------
    cells : list of tuple
        p/q, from and to (w_h*), the paper-axis range, the width in w_h* and on the
        paper's axis.
    header : tuple of str
        :data:`WINDOWS_HEADER`.
    """
    ref = omega_ref
    return ([(f"{x['p']}/{x['q']}", f"{x['lo']:.4f}", f"{x['hi']:.4f}",
              f"{x['lo'] * ref:.1f}–{x['hi'] * ref:.1f}", f"{x['width']:.4f}",
              f"{x['width'] * ref:.2f}") for x in locked_windows(sc.lock_scan)],
            WINDOWS_HEADER)


def locking_markdown(sc, rows, omega_ref):
    """Returns the Markdown of chapter 10's locking section around its table of locked
    windows (:func:`windows_table`): before it, the scan; after it, every locked window
    p/q with its width and whether a "4-point", "9-point" or "13-point" band can come
    from locking on this torus, every number computed (:func:`locking_facts`).

    Parameters
    ----------
    sc : Scenario
    rows : list of dict
        From :func:`transitions`.
    omega_ref : float

    Returns
    -------
    (str, str)
        The Markdown before the table and after it.
    """
    f = locking_facts(sc, rows)
    ref = omega_ref
    if not f["n"]:
        return "No Neimark–Sacker point on the period-1 branch: no torus to scan.", ""
    rng = " and ".join(f"{a * ref:.1f}–{b * ref:.1f}" for a, b in f["ranges"])
    scan = (f"The rotation number was computed at {f['n']} frequencies, every "
            f"{f['step']:.4g} in $\\omega_h^*$ ({f['step'] * ref:.2f} on the paper's axis) "
            f"over {rng}, on the torus side of each Neimark–Sacker point. A window is "
            f"locked at p/q when the attractor winds around the unstable orbit and its "
            f"section points repeat after lcm(q, 30) mesh periods to "
            f"{100 * LOCK_TOL:g}% of the circle's size (scenario.locked_ratio); its width "
            f"is that of the run of consecutive locked frequencies (0: seen at one "
            f"frequency only, narrower than the step). On the winding points |rho| runs "
            f"from {f['rho_lo']:.4f} to {f['rho_hi']:.4f}; the Neimark–Sacker angles are "
            + ", ".join(f"{a:.4f}" for a in f["angles"]) + " turns per mesh period. "
            + (f"{_numref(TAB_WINDOWS)} lists the locked windows of the scan."
               if f["windows"] else "No locked window was found."))
    out = []
    for q in PAPER_COUNTS:
        cand = f["counts"][q]
        if not cand:
            out.append(f"* **{q} points.** No fraction p/{q} lies between the "
                       f"Neimark–Sacker angles: a {q}-point band cannot be a locking on "
                       f"this torus.")
            continue
        parts = []
        for c in cand:
            if c["windows"]:
                wd = max(c["windows"], key=lambda x: x["width"])
                size = (f"width {wd['width'] * ref:.2f} on the paper's axis"
                        if wd["width"] > 0 else
                        f"at one scan frequency only: narrower than the step, "
                        f"{f['step'] * ref:.2f} on the paper's axis")
                parts.append(f"{c['p']}/{q} = {c['value']:.4f} is locked at "
                             f"$\\omega$ = {wd['lo'] * ref:.1f}"
                             + (f"–{wd['hi'] * ref:.1f}" if wd["width"] > 0 else "")
                             + f" ({size})")
            else:
                parts.append(f"{c['p']}/{q} = {c['value']:.4f} is locked at none of the "
                             f"scan's frequencies (closest |rho - {c['p']}/{q}| = "
                             f"{c['closest']:.1e})")
        out.append(f"* **{q} points.** " + "; ".join(parts) + ".")
    sus = [r for r in sc.rotations if winds(r) and abs(abs(r.rho) - 0.25) < 2e-3]
    out += [near_quarter_text(r, [abs(x.rho) for x in sc.lock_scan
                                  if abs(x.omega - r.omega) <= 2.5 * f["step"]])
            for r in sus]
    return scan, "\n".join(out)


def near_quarter_text(r, around):
    """Returns the bullet on a winding rotation number within 2e-3 of 1/4: a 1:4 locking
    only when its points repeat after lcm(4, 30) mesh periods to :data:`LOCK_TOL` of
    the circle's size (:func:`~.locking.repeat_gap`), and whether the points settled on
    a circle (their distance from the orbit above the start's offset).

    Parameters
    ----------
    r : gearmodel.orbits.Rotation
        With ``rho``, ``omega``, ``radius`` and ``orbit``.
    around : sequence of float
        The scan's |rho| at the frequencies around ``r.omega``.

    Returns
    -------
    str
    """
    gap = repeat_gap(r, 4)
    locked = bool(np.isfinite(gap) and gap <= LOCK_TOL)
    settled = bool(np.max(r.radius) > OFFSET)
    lead = (f"* **The rotation number {abs(r.rho):.4f} at $\\omega_h^*$ = {r.omega:g}** "
            f"({_numref(FIG_ROTATION)}) ")
    head = ("is a 1:4 locking: its points repeat after lcm(4, 30) mesh periods" if locked
            else "is not a 1:4 locking: its points do not repeat after lcm(4, 30) mesh "
            "periods")
    mult = np.max(np.abs(r.orbit.multipliers_per_mesh_period))
    circle = (f"their distance from the orbit reaches {np.max(r.radius):.1e}, above the "
              f"offset {OFFSET:g} the run started from" if settled else
              f"their distance from the orbit stays below {np.max(r.radius):.1e}, under "
              f"the offset {OFFSET:g} the run started from (not a settled circle; the "
              f"orbit is only weakly unstable, largest multiplier per mesh period "
              f"{mult:.4f})")
    return (lead + head + f" (gap {100 * gap:.0f}% of the circle's size), " + circle
            + ", and the scan around it reads " + ", ".join(f"{x:.4f}" for x in around)
            + ".")


# --- the printed summaries (one line per item, as the book shows them) ---

def transitions_text(rows):
    """Returns one line per transition of :func:`transitions`: label, kind, branch, w_h*
    and the paper's axis.

    Parameters
    ----------
    rows : list of dict
        As :func:`transitions` returns them.

    Returns
    -------
    str
    """
    return "\n".join(f"{r['label']:5s} {r['kind']:16s} {r['branch']:9s} w_h* = "
                     f"{r['omega']:.4f}  paper {r['paper']:.4f}" for r in rows)


def rotations_text(sc, omega_ref):
    """Returns one line per rotation of ``sc.rotations``: the frequency, |rho|, the
    radius range and whether the points wind around the orbit (:func:`winds`).

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    str
    """
    return "\n".join(
        f"w_h* = {r.omega:.4f} (paper {r.omega * omega_ref:.2f}): rho = {abs(r.rho):.4f}, "
        f"radius {np.nanmin(r.radius):.1e}-{np.nanmax(r.radius):.1e}, "
        + ("on a circle around the orbit" if winds(r) else
           f"not on a circle around the orbit (status: {r.status})")
        for r in sc.rotations)


def windows_text(sc, omega_ref):
    """Returns one line per locked window of the locking scan (:func:`locked_windows`):
    p/q, its w_h* and paper-axis range and its width.

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    str
    """
    return "\n".join(f"{x['p']}/{x['q']}: w_h* {x['lo']:.3f}-{x['hi']:.3f}, paper "
                     f"{x['lo'] * omega_ref:.1f}-{x['hi'] * omega_ref:.1f}, width "
                     f"{x['width'] * omega_ref:.1f}" for x in locked_windows(sc.lock_scan))


def attractors_text(sc):
    """Returns one line per attractor of the basins, by period then delta: its period and
    the delta of its centroid.

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.

    Returns
    -------
    str
    """
    return "\n".join(f"period-{a['period']} attractor, delta = {a['centroid'][8]:.3f}"
                     for a in sorted(sc.basins.attractors,
                                     key=lambda a: (a["period"], a["point"][8])))


def cases_text(cases, case_rows):
    """Returns one line per redrawn figure of :func:`case_branches`: its transitions on
    the paper's axis.

    Parameters
    ----------
    cases : sequence of (case, figure number)
        The cases, as passed to :func:`case_branches`.
    case_rows : dict of str to list of dict
        Per case, its transitions (the second result of :func:`case_branches`).

    Returns
    -------
    str
    """
    return "\n".join(f"figure {fig_no}: " + ", ".join(f"{r['label']} {r['paper']:.4f}"
                                                    for r in case_rows[case])
                     for case, fig_no in cases)
