"""What chapters 0-6 print and tabulate from the study's results: the parameter table, the
regime intervals, the chaotic bands and shares, the divergence table, the growth rate of
the printed signs, the claims of one friction law, the figures' captions and the
sentences that open chapters 0-4. Each returns text or table rows; the chapter shows or
glues it. Chapters 5, 7 and 9 have theirs beside their computations
(:mod:`gearmodel.paper.perturbation`, :mod:`gearmodel.paper.verification`,
:mod:`gearmodel.paper.maps`).
"""

import numpy as np

from .. import api
from ..model.params import GearParams
from . import analysis, model_readings, phase_reading, study


def parameter_rows():
    """Returns the rows of the model page's parameter table: one per :class:`GearParams`
    field, its name as code, the default, the range, the meaning and the source.

    Returns
    -------
    list of tuple
        ``("`name`", default, range, meaning, source)``, in field order; a source's
        "note N" is a reference to the reading (:func:`gearmodel.paper.model_readings.
        link_notes`).
    """
    return [(f"`{r.name}`", r.value, r.range, r.meaning, model_readings.link_notes(r.source))
            for r in GearParams.describe()]


def rows_text(rows):
    """Returns the rows of a table as printed lines: each row's cells written with
    ``str`` and separated by one space (as ``print(*row)`` writes them).

    Parameters
    ----------
    rows : sequence of sequence
        At least one row.

    Returns
    -------
    str
        Newline-separated lines, one per row.
    """
    return "\n".join(" ".join(str(c) for c in row) for row in rows)


def axis_text(omega_ref, w4, default):
    """Returns chapter 1's lines on the frequency axis: the scale (the located fold where
    the baseline's period-4 orbit is born, mapped onto the paper's 163.3), where the
    chapter's diagram first meets a period-4 grid cell on it, and the scale
    :class:`GearParams` holds by default.

    Parameters
    ----------
    omega_ref : float
        The book's scale (:func:`gearmodel.paper.study.omega_ref`).
    w4 : float
        The w_h* of the first period-4 grid cell of the chapter's diagram (NaN if none).
    default : float
        ``GearParams.omega_ref``.

    Returns
    -------
    str
        Three lines.
    """
    return (f"omega_ref = {omega_ref:.4f}: the located fold where the period-4 orbit is "
            f"born, w_h* = {163.3 / omega_ref:.6f}, mapped onto the paper's 163.3\n"
            f"first period-4 grid cell of this diagram at w_h* = "
            f"{analysis.w_text(w4, '.3f')} (paper axis {analysis.w_text(w4 * omega_ref)})\n"
            f"default GearParams.omega_ref = {default:.4f}")


def segment_rows(d):
    """Returns the rows of a diagram's regime intervals on the paper's axis: (from w,
    to w, regime), the frequencies with one decimal (:func:`gearmodel.paper.analysis.segments`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        ``paper_omega`` and ``regimes``.

    Returns
    -------
    list of (str, str, str)
    """
    return [(f"{lo:.1f}", f"{hi:.1f}", lab)
            for lo, hi, lab in analysis.segments(d.paper_omega, d.regimes)]


def baseline_text(d):
    """Returns chapter 1's lines on a diagram: its first and last chaotic frequency, the
    onset of sustained chaos and how many frequencies diverged.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram

    Returns
    -------
    str
        Three lines, the frequencies on the paper's axis
        (:data:`gearmodel.paper.analysis.NONE_FOUND` where none).
    """
    lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
    onset = analysis.chaos_onset(d.paper_omega, d.regimes)
    return (f"first and last chaotic frequency: w = {analysis.w_text(lo)}, "
            f"{analysis.w_text(hi)}\n"
            f"onset of sustained chaos: w = {analysis.w_text(onset)}\n"
            f"diverged frequencies: {int(d.bif.diverged.sum())} of {d.bif.omega.size}")


def band_text(d):
    """Returns "chaos from w = ... to ...; diverged n": a diagram's chaotic band on the
    paper's axis and its number of diverged frequencies.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram

    Returns
    -------
    str
    """
    lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
    return (f"chaos from w = {analysis.w_text(lo)} to {analysis.w_text(hi)}; "
            f"diverged {int(d.bif.diverged.sum())}")


def regimes_text(d, paper_omegas):
    """Returns the lines of :func:`gearmodel.paper.analysis.regime_lines`: a diagram's
    regime and exponent at each of the paper's frequencies.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    paper_omegas : sequence of float
        Frequencies on the paper's axis.

    Returns
    -------
    str
        Newline-separated lines.
    """
    return "\n".join(analysis.regime_lines(d, paper_omegas))


def amplitude_text(named):
    """Returns chapter 2's line per diagram: the largest |x10| at the section, the
    chaotic band, the chaotic fraction (:func:`gearmodel.paper.study.chaotic_fraction`)
    and the diverged frequencies.

    Parameters
    ----------
    named : sequence of (str, gearmodel.paper.study.Diagram)
        Each diagram with its name (written in 10 characters).

    Returns
    -------
    str
        Newline-separated lines.
    """
    lines = []
    for name, d in named:
        lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
        amp = np.nanmax(np.abs(d.bif.points[:, :, 9]))
        frac = study.chaotic_fraction(d)
        lines.append(f"{name:10s} max|x10| = {amp:.3f}  chaos from w = "
                     f"{analysis.w_text(lo)} to {analysis.w_text(hi)}  "
                     f"lambda > threshold at {100 * frac:.0f}% of the grid; "
                     f"diverged {int(d.bif.diverged.sum())}")
    return "\n".join(lines)


def chaos_text(named):
    """Returns chapter 4's line per diagram: its chaotic band and chaotic fraction.

    Parameters
    ----------
    named : sequence of (str, gearmodel.paper.study.Diagram)
        Each diagram with its name.

    Returns
    -------
    str
        Newline-separated lines "name: chaos from w = ... to ..., lambda > threshold at
        n% of the grid".
    """
    lines = []
    for name, d in named:
        lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
        frac = study.chaotic_fraction(d)
        lines.append(f"{name}: chaos from w = {analysis.w_text(lo)} to "
                     f"{analysis.w_text(hi)}, lambda > threshold at {100 * frac:.0f}% of "
                     "the grid")
    return "\n".join(lines)


def period1_share(regimes):
    """Returns the fraction of ``regimes`` labelled period-1.

    Parameters
    ----------
    regimes : sequence of gearmodel.dynamics.Regime
        At least one.

    Returns
    -------
    float
        In [0, 1].
    """
    return np.mean([r.label == "period-1" for r in regimes])


def period1_text(named):
    """Returns chapter 6's line per diagram: the share of its grid on a period-1 orbit.

    Parameters
    ----------
    named : sequence of (str, gearmodel.paper.study.Diagram)
        Each diagram with its name (written in 8 characters).

    Returns
    -------
    str
        Newline-separated lines "name     period-1 at n% of the grid".
    """
    return "\n".join(f"{name:8s} period-1 at {100 * period1_share(d.regimes):.0f}% of the grid"
                     for name, d in named)


def divergence_rows(diagrams):
    """Returns chapter 6's divergence table: per diagram its case, its number of
    frequencies, how many diverged, and the largest |x_i| at the section.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram

    Returns
    -------
    list of (str, int, int, str)
        The largest |x_i| with two decimals, "-" when no section point is finite.
    """
    rows = []
    for d in diagrams:
        finite = np.isfinite(d.bif.points)
        rows.append((d.case, d.bif.omega.size, int(d.bif.diverged.sum()),
                     f"{np.abs(d.bif.points[finite]).max():.2f}" if finite.any() else "-"))
    return rows


def growth_text(omega=1.5):
    """Returns chapter 6's lines on the mesh sign: the growth rate in contact
    (:func:`gearmodel.api.contact_growth_rate`) of the baseline with the corrected and
    with the printed (literal) sign.

    Parameters
    ----------
    omega : float
        Dimensionless mesh frequency w_h*.

    Returns
    -------
    str
        Two lines "mesh_sign = '...': growth rate in contact +0.0000 per unit time".
    """
    lines = []
    for ms in ("corrected", "literal"):
        rate = api.contact_growth_rate(study.case_params("baseline").replace(mesh_sign=ms),
                                       omega)
        lines.append(f"mesh_sign = {ms!r}: growth rate in contact {rate:+.4f} per unit time")
    return "\n".join(lines)


def claims_of(verdicts, prefix):
    """Returns the verdicts whose claim id starts with ``prefix`` (the claims of one
    friction law in section 3.3: "C" Coulomb, "S" smoothed).

    Parameters
    ----------
    verdicts : sequence of gearmodel.paper.claims.Verdict
    prefix : str

    Returns
    -------
    list of gearmodel.paper.claims.Verdict
        In their order.
    """
    return [v for v in verdicts if v.id.startswith(prefix)]


def segments_summary(d, shown):
    """Returns the sentence shown beside a diagram's table of regime intervals: how many
    intervals the grid forms, how many the table lists, and the regimes' shares.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    shown : int
        The intervals the table lists (the first ones).

    Returns
    -------
    str
    """
    segs = analysis.segments(d.paper_omega, d.regimes)
    n = len(d.regimes)
    counter, _ = analysis.composition(d.paper_omega, d.regimes, -np.inf, np.inf)
    listed = ("all listed" if shown >= len(segs) else f"the first {shown} listed")
    return (f"The {n} frequencies of the grid form {len(segs)} interval"
            f"{'s' if len(segs) > 1 else ''} of equal regime ({listed}); over the grid: "
            f"{analysis.describe_composition(counter, n)}.")


def _listing(parts):
    parts = list(parts)
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]


def _percent(d):
    return f"{100 * study.chaotic_fraction(d):.0f}%"


def _chaos_clause(d):
    lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
    if np.isnan(lo):
        return "finds no chaos on the grid"
    return f"is chaotic between w = {analysis.w_text(lo)} and {analysis.w_text(hi)}"


def _diverged(d):
    return f"diverges at {int(d.bif.diverged.sum())} of {d.bif.omega.size} frequencies"


def model_opening(rows, readings=model_readings.READINGS):
    """Returns the sentences that open the model page: the number of parameters and of
    readings, from the model notes and of this implementation, and how many have a switch.

    Parameters
    ----------
    rows : sequence
        The parameter table's rows (:func:`parameter_rows`).
    readings : sequence of gearmodel.paper.model_readings.Reading
        The registry of readings.

    Returns
    -------
    str
        MyST Markdown (two sentences with references to the two tables).
    """
    notes, choices = model_readings.counts(readings)
    switched = sum(r.switch != "—" for r in readings)
    return (f"The model has {len(rows)} parameters ({{numref}}`tab-model-parameters`). The "
            f"paper's gaps and typos are read in {notes} readings of the model notes, and "
            f"this implementation makes {choices} choices on top "
            f"({{numref}}`tab-model-readings`); {switched} of these {len(readings)} have a "
            "switch that runs the alternative.")


def baseline_opening(d, omega_ref, w4, named):
    """Returns the sentences that open the baseline chapter: the fitted axis, the chaotic
    band, the onset of sustained chaos and the divergence of the diagram, and which of
    the sensitivity panels diverge at every frequency.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        The chapter's diagram.
    omega_ref : float
        The scale of the paper's axis.
    w4 : float
        The w_h* of the diagram's first period-4 orbit (NaN if none).
    named : sequence of (str, gearmodel.paper.study.Diagram)
        The sensitivity panels with what each changes.

    Returns
    -------
    str
        Three sentences.
    """
    onset = analysis.chaos_onset(d.paper_omega, d.regimes)
    first = (f"On the paper's axis w = {omega_ref:.2f} w_h* the first period-4 orbit of "
             f"this run is at w = {analysis.w_text(w4 * omega_ref)}." if np.isfinite(w4)
             else f"On the paper's axis w = {omega_ref:.2f} w_h* this run has no period-4 "
             "orbit on the grid.")
    sustained = (f", with sustained chaos from w = {analysis.w_text(onset)}," if
                 np.isfinite(onset) else ", without sustained chaos,")
    second = (f"Without perturbation the model {_chaos_clause(d)}"
              + (sustained if np.isfinite(analysis.chaotic_band(d.paper_omega, d.regimes)[0])
                 else "") + f" and {_diverged(d)}.")
    every = [name for name, x in named if x.bif.diverged.all()]
    third = ("Of the readings changed one at a time, " + _listing(every)
             + (" diverges" if len(every) == 1 else " diverge") + " at every frequency."
             if every else "No reading changed one at a time diverges at every frequency.")
    return " ".join((first, second, third))


def temperature_opening(mode, named, phase_named, settings=None):
    """Returns the sentences that open the temperature chapter: the chaotic fraction of
    each diagram with k_w read as ``mode``, and of each read as a phase; with
    ``settings``, what the phase reading does against the baseline
    (:func:`gearmodel.paper.phase_reading.phase_text`).

    Parameters
    ----------
    mode : str
        The run's ``kw_mode`` ("amplitude" or "phase").
    named, phase_named : sequence of (str, gearmodel.paper.study.Diagram)
        The diagrams with their names, under ``mode`` and as a phase.
    settings : None or gearmodel.paper.study.Settings
        The phase-read diagrams' sweep settings (the baseline is read under the same).

    Returns
    -------
    str
        Two sentences (:func:`gearmodel.paper.study.chaotic_fraction`), then those of the
        phase reading.
    """
    phase_named = list(phase_named)
    article = "an" if mode[0] in "aeiou" else "a"
    phase = ("" if settings is None else " " + phase_reading.phase_text(
        phase_reading.compare([x for _, x in phase_named], settings)))
    return (f"With $k_w$ read as {article} {mode}, the maximal exponent is above the chaos "
            "threshold over " + _listing(f"{_percent(x)} of the grid at {n}" for n, x in named)
            + ". Read as a phase (the literal formula), "
            + _listing(f"{n} gives {_percent(x)}" for n, x in phase_named) + "." + phase)


def friction_opening(p, d, named):
    """Returns the sentences that open a friction chapter: where the diagram is chaotic,
    its chaotic fraction and divergence, and the chaotic fraction under each other
    reading.

    Parameters
    ----------
    p : GearParams
        The parameters run: their friction law ("coulomb" or "smoothed"), ``mu0``,
        ``kappa`` (smoothed) and ``t_pass`` (0: synchronous with the mesh).
    d : gearmodel.paper.study.Diagram
        The chapter's diagram.
    named : iterable of (str, gearmodel.paper.study.Diagram)
        The other readings' diagrams with what each changes.

    Returns
    -------
    str
        Two sentences.
    """
    law = "Coulomb friction" if p.friction == "coulomb" else "smoothed Coulomb friction"
    given = [f"mu0 = {p.mu0:g}"] + ([f"kappa = {p.kappa:g}"] if p.friction == "smoothed"
                                   else [])
    given.append(f"passage time t = {p.t_pass:g}" if p.t_pass > 0
                 else "synchronous with the mesh")
    return (f"With {law} ({', '.join(given)}) the model {_chaos_clause(d)} (the exponent "
            f"above the chaos threshold over {_percent(d)} of the grid) and {_diverged(d)}. "
            "Under other readings that share is "
            + _listing(f"{_percent(x)} with {n}" for n, x in named) + ".")
