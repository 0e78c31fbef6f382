"""What reading k_w as a phase does (chapter 2): in the model only the mesh stiffness
gets cos(theta + k_w) (:mod:`gearmodel.model.gear`); the transmission error e_v sin(theta)
and the eccentric forcing sin|cos(theta / z) keep their phase. So the phase reading is not
a shift of the time origin: it moves the parametric excitation against the external one
by k_w radians. :class:`PhaseFacts` holds that shift and the regimes of a phase-read
diagram against the baseline's on the same grid; :func:`phase_text` states them, one
template of :data:`TEMPLATES` per fact.
"""

from dataclasses import dataclass

import numpy as np

from . import study

#: the sentences, one per fact and outcome
TEMPLATES = {
    "shift": "Read as a phase, $k_w$ enters the stiffness's cosine only: the transmission "
             "error and the eccentric forcing keep their phase, so the parametric "
             "excitation moves against them by {shifts} (a relative phase, not a shift of "
             "the time origin).",
    "same": " The phase-read diagram with $k_w$ = {k_w:g} has the baseline's regime at "
            "every one of the {n} grid frequencies (chaotic fraction {chaos:.0%}, the "
            "baseline's {chaos0:.0%}): on this grid the relative phase does not change "
            "the regime.",
    "differs": " The phase-read diagram with $k_w$ = {k_w:g} has the baseline's regime at "
               "{same} of the {n} grid frequencies ({share:.0%}) and another at {other} "
               "(chaotic fraction {chaos:.0%}, the baseline's {chaos0:.0%}): the relative "
               "phase changes the regime, or the attractor the fixed initial state "
               "reaches, there.",
    "grid": " The phase-read diagram with $k_w$ = {k_w:g} is not on the baseline's grid, "
            "so its regimes are not compared.",
}


@dataclass(frozen=True)
class PhaseFacts:
    """A phase-read diagram against the baseline: ``k_w`` (rad), ``turns`` (k_w / 2 pi,
    mesh periods), ``n`` grid frequencies (0: not the baseline's grid), ``same`` of them
    with the baseline's regime label, the chaotic fractions ``chaos`` and ``chaos0``
    (baseline)."""
    k_w: float
    turns: float
    n: int
    same: int
    chaos: float
    chaos0: float


def phase_facts(d, base):
    """Returns the :class:`PhaseFacts` of the phase-read diagram ``d`` against ``base``.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With ``bif.params["kw_mode"] == "phase"``.
    base : gearmodel.paper.study.Diagram
        The baseline (k_w = 0) under the same settings.

    Returns
    -------
    PhaseFacts
    """
    if d.bif.params.get("kw_mode") != "phase":
        raise ValueError(f"d must read k_w as a phase; got kw_mode="
                         f"{d.bif.params.get('kw_mode')!r}")
    k_w = float(d.bif.params["k_w"])
    w, w0 = np.asarray(d.bif.omega), np.asarray(base.bif.omega)
    grid = w.shape == w0.shape and np.allclose(w, w0)
    n = int(w.size) if grid else 0
    same = sum(a.label == b.label for a, b in zip(d.regimes, base.regimes)) if grid else 0
    return PhaseFacts(k_w, k_w / (2 * np.pi), n, int(same), study.chaotic_fraction(d),
                      study.chaotic_fraction(base))


def phase_text(facts):
    """Returns the sentences on the phase reading: the relative phase it gives and, per
    diagram, whether its regimes are the baseline's.

    Parameters
    ----------
    facts : sequence of PhaseFacts

    Returns
    -------
    str
        "" without facts.
    """
    facts = list(facts)
    if not facts:
        return ""
    parts = [f"{x.k_w:g} rad ({x.turns:.4f} of a mesh period)" for x in facts]
    shifts = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    out = TEMPLATES["shift"].format(shifts=shifts)
    for x in facts:
        key = "grid" if x.n == 0 else ("same" if x.same == x.n else "differs")
        out += TEMPLATES[key].format(k_w=x.k_w, n=x.n, same=x.same, other=x.n - x.same,
                                     share=x.same / x.n if x.n else np.nan, chaos=x.chaos,
                                     chaos0=x.chaos0)
    return out


def compare(phase_diagrams, settings):
    """Returns the :class:`PhaseFacts` of each phase-read diagram against the baseline's
    diagram under ``settings`` on their axis (cached: seconds).

    Parameters
    ----------
    phase_diagrams : sequence of gearmodel.paper.study.Diagram
        Read as a phase, under ``settings``, on one axis.
    settings : gearmodel.paper.study.Settings

    Returns
    -------
    list of PhaseFacts
    """
    ds = list(phase_diagrams)
    if not ds:
        return []
    base = study.diagram("baseline", settings, omega_ref=ds[0].omega_ref)
    return [phase_facts(d, base) for d in ds]
