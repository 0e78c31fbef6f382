"""The readings of the paper's gaps and typos, one record each: the paper's text, the
book's reading, the switch that selects the alternative and the reason.

The model page tabulates them (:func:`table`, numbered by position, label
``tab-model-readings``); any page refers to one by its key (:func:`ref`), so that a
reading's number is never typed. The first readings are those of the model notes, the
others choices this implementation had to make on top (:attr:`Reading.source`).
"""

import re
from dataclasses import dataclass

#: the label of the model page's table of readings
LABEL = "tab-model-readings"
#: :attr:`Reading.source` of a reading of the model notes
NOTES = "model notes"
#: :attr:`Reading.source` of a choice of this implementation
CHOICE = "implementation"
#: the table's columns
HEADER = ("#", "the paper's text", "our reading (default)", "switch", "reason")


@dataclass(frozen=True)
class Reading:
    """One reading: its key, the paper's text, the book's reading (the default), the
    switch (a ``GearParams`` field or function argument, "—" for none), the reason, and
    whether it comes from the model notes (:data:`NOTES`) or is an implementation choice
    (:data:`CHOICE`). Texts are MyST Markdown."""
    key: str
    source: str
    paper: str
    ours: str
    switch: str
    reason: str


READINGS = (
    Reading('ellipsis', NOTES,
            '"…" in (11), (15), (19)',
            'line continuations; nothing is missing',
            '—',
            'substituting (1) into (10)–(19) leaves no term out'),
    Reading('mesh_sign', NOTES,
            '(11): "$-2(\\gamma_{h1}+\\delta_{ch1})x_{10} - \\dots + \\eta_{11} f_h(x_9)$"',
            '$-\\eta f(x_9)$ in (11), $+$ in (15)',
            '`mesh_sign="literal"`',
            "Newton's law on (1): the mesh force acts on the two gears with opposite "
            'signs, and damping and stiffness of one force share a sign'),
    Reading('eta_h', NOTES,
            '"$\\eta_{11} = 1-(\\varepsilon+\\delta_\\varepsilon)\\cos[\\dots]$" and '
            '"$\\eta_{11} = 1.1$"',
            '$\\eta(t) = 1.1\\,[1-\\varepsilon\\cos\\theta]$',
            '`eta_h=1.0`',
            '1.1 read as the mean of the time-varying ratio'),
    Reading('bearing', NOTES,
            '$\\eta_{px}, \\eta_{py}, \\eta_{gx}, \\eta_{gy}$ never given',
            '1.1 (assumption)',
            '`bearing=`, `eta_px=` …',
            'the most consequential gap; {ref}`the baseline chapter <ch-baseline>` shows '
            '0.8 and 1.5'),
    Reading('stiffness_ratio', NOTES,
            '"$\\eta_{py} = k_{py}/m_p\\omega_n$"',
            '$k/(m\\,\\omega_n^2)$',
            '—',
            'a stiffness ratio needs $\\omega_n^2$'),
    Reading('eps', NOTES,
            '$\\varepsilon$ (eq. 5e) has no value',
            '$k_v/k_0 = 1.12\\times10^7/2.23\\times10^8 = 0.0502$',
            '`eps=`',
            'from the listed stiffnesses'),
    Reading('kw_phase', NOTES,
            '$k_w$ "amplitude of the stiffness fluctuation", but inside the cosine',
            'amplitude: $\\varepsilon + k_w$',
            '`kw_mode="phase"`',
            'as a phase it shifts the stiffness alone, so it moves the relative phase of '
            'the parametric and the external excitation; {ref}`the k_w chapter '
            '<ch-temperature>` computes both readings'),
    Reading('eccentric', NOTES,
            'eccentric term divided by $z_1$ in (11), by $z^2$ in (13), (15), (17)',
            '$\\rho^*(\\omega_h^*/z)^2$ everywhere, argument $\\omega_h^* t/z$',
            '`eccentric="literal"`',
            'an acceleration $\\rho\\,\\Omega^2$ at the shaft speed $\\Omega = \\omega_h/z$'),
    Reading('static_forces', NOTES,
            '"$F^*_{gy} = 0.2$, $F^*_{gy} = -0.2$", $F^*_{gx}$ missing',
            '$F^*_{gy} = 0.2$ with the sign of (15); $F^*_{gx} = 0.02$',
            '`F_gy=`, `F_gx=`',
            'a typo; symmetric with $F^*_{px}$'),
    Reading('e_v', NOTES,
            '$e_v^* = 0.05$ while $e_v/b_c = 0.034/0.068 = 0.5$',
            '0.05 as listed',
            '`e_v=0.5`',
            'the listed value; 0.5 shown in {ref}`the baseline chapter <ch-baseline>`'),
    Reading('dimensionless', NOTES,
            'physical $m$, $J$, $R$, $k_0$',
            'dimensionless form only',
            '—',
            '$R^2/J$ and $m_e$ disagree, so $\\omega_n$ is unreliable'),
    Reading('delta_F', NOTES,
            '$\\delta_F$ in both torque equations, kept in (19)',
            'follow (19)',
            '—',
            'the dimensionless equation is the model'),
    Reading('mu0', NOTES,
            '"$S_{avg} = 0.991\\ \\mu m$"',
            '$\\mu_0 = 0.05$',
            '`mu0=0.991`',
            'a roughness, not a coefficient; the literal value is shown in {ref}`the '
            'Coulomb chapter <ch-coulomb>`'),
    Reading('friction_closure', NOTES,
            '$F_1^*, F_2^*, F_3^*$, $\\Lambda_i$, $n$, $R_i(t)$, $\\kappa$, $\\sigma$ '
            'unspecified',
            'one effective tooth pair, $F_1^*=F_2^*=F_3^*=\\mu(t)W$; $\\kappa = 50$, '
            '$\\sigma = 1.6$',
            '`kappa=`, `sigma_c=`',
            'the simplest closure consistent with (13), (17), (19)'),
    Reading('t_sync', NOTES,
            '"$t = (\\alpha_D-\\alpha_A)/\\Omega_p$"',
            'reversal synchronous with the mesh, $\\Omega_p = '
            '(\\alpha_D-\\alpha_A)\\omega_h^*/2\\pi$',
            '`t_pass=`',
            'one base pitch per mesh period'),
    Reading('t_interval', NOTES,
            '"$0.05 < t < 0.0581$"',
            'a labelled passage-time sensitivity, step $\\le t/10$',
            '`t_pass=`',
            'the step size of the paper is 0.05 itself'),
    Reading('noise', NOTES,
            'perturbation sigmas partly missing; per step or per run not said',
            'one draw per window $\\tau = T/\\lceil T/0.05\\rceil$ (the book\'s step), '
            'held over it and read by every RK4 step that starts in it; sd 0.001 for the '
            'unlisted ones',
            '`noise_mode="per_step"` or `"per_run"`, `noise_hold=`, `sigma_*=`',
            'the paper draws "per step" of its 0.05; a window fixed in time is a process '
            'with correlation time $\\tau$ whose statistics do not change with the step, '
            'so that a halved step (the stability study\'s) samples the same noise'),
    Reading('step', NOTES,
            '"step size $t = 0.05$"',
            '$h = T/\\lceil T/0.05\\rceil$, samples exactly at $kT$',
            '`sampling="nearest"`',
            '0.05 does not divide $T$; see {ref}`the numerics chapter <ch-numerics>`'),
    Reading('transient', NOTES,
            'transient length not stated',
            '2000 mesh periods',
            '`n_transient=`',
            'the slowest mode decays slowly, as {ref}`sec-numerics-transient` measures'),
    Reading('section', NOTES,
            'Poincaré section',
            'sampled at the mesh period $T$',
            '—',
            'the eccentric period $zT$ leaves a small imprint, measured in the note on the '
            'forcing period below'),
    Reading('x10', NOTES,
            '"x10" on the diagrams',
            '$x_{10}$ at the section',
            'any state',
            'as stated'),
    Reading('x0', NOTES,
            'initial conditions $x_{odd} = 0$, $x_{even} = -0.1$',
            "the paper's, for every $\\omega$ (no continuation)",
            '`x0=`',
            'coexisting attractors exist'),
    Reading('omega_axis', NOTES,
            'the $\\omega$ axis (≈100–280); "one periodic point when $\\omega < 163.3$", '
            '"four periodic points when $163.3 < \\omega < 186.5$"',
            '$\\omega = \\omega_{ref}\\,\\omega_h^*$, $\\omega_{ref}$ maps the located '
            'fold where the period-4 orbit is born (continued from the basins of the '
            'scenario chapter) onto 163.3; `GearParams().omega_ref` is that value (a test '
            'ties them); no period-4 fold: no scale, said, never a default',
            '`omega_ref=`',
            "the text's conversions disagree with each other; a continued fold is located "
            'to the continuation\'s tolerance, a grid cell only to the grid spacing and to '
            'the basin the sweep lands in'),
    Reading('divergence', NOTES,
            '"divergent and uncontrollable"',
            'divergence = non-finite state or $|x_i| > 10^6$, its own regime',
            '`bound=`',
            'whether the model diverges is computed, not assumed: the time-varying '
            'stiffness admits parametric instability, and {ref}`the numerics chapter '
            '<ch-numerics>` counts the runs that leave the bound'),
    Reading('mesh_damping', CHOICE,
            '"$\\gamma_{pg} = 0.01$", $\\gamma_{h1-3}$ not listed',
            '$\\gamma_{h1}=\\gamma_{h2}=\\gamma_{h3}=0.01$',
            '`gamma_h1=` …',
            'the only mesh damping listed; equal masses make the three equal'),
    Reading('coulomb_restart', CHOICE,
            '— (numerical)',
            'the Coulomb cycle restarts exactly on a stage time $t = kT$: the right limit '
            'is used there',
            '—',
            'rounding otherwise picks either side of the jump at random, and a period-1 '
            'orbit looks aperiodic (a test guards it)'),
    Reading('phase_noise', CHOICE,
            '"$(\\omega_h^*+\\delta_{\\omega_h^*})t$"',
            'the frequency perturbation integrates into the phase',
            '—',
            'a per-step frequency jump multiplied by $t$ would be a phase jump growing '
            'with $t$'),
    Reading('friction_signs', CHOICE,
            'signs of $F_1^*$, $F_2^*$, $F_3^*$',
            'as printed: $+$ in (13), $-$ in (17), $+$ in (19); $W$ signed',
            '—',
            'as printed'),
    Reading('lyapunov', CHOICE,
            '"maximum Lyapunov exponent"',
            "Benettin's two trajectories, $d_0 = 10^{-8}$, renormalised every mesh "
            'period, 1000 periods after 1000 transient; chaos when $\\lambda > 2\\times '
            '10^{-3}$',
            '`lyap_*` settings',
            'works for the non-smooth model; the threshold is above the scatter of a zero '
            'exponent'),
    Reading('periodic', CHOICE,
            '"periodic points"',
            'period-$n$ when $(x_9, x_{10})$ at the section repeat after $n \\le 32$ '
            'samples within $10^{-4} + 10^{-3}\\times$size',
            '`gearmodel.api.CLASSIFY`',
            'in backlash units'),
    Reading('fitted_axis', CHOICE,
            '—',
            'every regime boundary is read on the fitted axis; only $\\omega_{ref}$ is fitted',
            '—',
            'one number fitted, the rest predicted'),
    Reading('forcing_period', CHOICE,
            '— (the forcing period)',
            'the model is periodic over $Z = 30$ mesh periods (the eccentric terms run at '
            '$\\omega_h^*/z$, $z_1 = z_2 = 30$); an orbit "period-1" on the mesh-period '
            'section is strictly a fixed point of the 30-fold map: `gm.periodic_orbit` '
            'shoots that map (`forcing="exact"`) and reports '
            '`multipliers_per_mesh_period` (the 30th roots); `gm.continuation` follows '
            'the first mesh period\'s map (`forcing="mesh"`)',
            '`forcing=`',
            'single shooting over 30 periods fails past the fold at $\\omega_h^* \\approx '
            "1.806$ (multipliers ~$10^3$); on the stable parts the two maps' events agree "
            'to $10^{-4}$ (`gearmodel/orbits.py`)'),
    Reading('limit_cycle_torus', CHOICE,
            'B6: "limit cycle (quasi-periodic)" for $240 < \\omega < 264.7$',
            'reading (ii), the headline verdict: a torus, quasi-periodic on the section '
            '(an invariant closed curve of the mesh-period map)',
            '`Rules(limit_cycle="both readings")`',
            "the paper's own gloss in parentheses says quasi-periodic"),
    Reading('limit_cycle_orbit', CHOICE,
            'B6: "limit cycle (quasi-periodic)" for $240 < \\omega < 264.7$',
            'reading (i), judged and shown beside the headline: a period-1 orbit, a '
            'limit cycle of the flow (one point on the section)',
            '`Rules(limit_cycle="both readings")`; `"torus"` judges (ii) alone (rules V1)',
            '"limit cycle" alone names a periodic orbit of the flow; both readings are '
            'judged so that neither is chosen after its verdict is seen'),
    Reading('quasi_periodic', CHOICE,
            '"quasi-periodic"',
            'an aperiodic section with $\\lambda \\le 2\\times 10^{-3}$ whose torus a '
            'second check confirms (the rotation number converging as the run doubles); '
            'otherwise "aperiodic (unresolved)", counted as such',
            '`Rules(tori="confirmed")`; `"labelled"`: every aperiodic section with '
            '$\\lambda \\le 2\\times 10^{-3}$ (rules V1)',
            'a small exponent alone also fits a slowly converging stable orbit, whose '
            'exponent is negative'),
    Reading('r3_rule', CHOICE,
            'R3: "the bifurcation structure disappears" (figure 48)',
            'the width of the 95 % noise band (4 sd of $x_{10}$ at the section) over the '
            "5–95 % range of the clean diagram: $\\ge 1$ reproduced, $\\ge 0.5$ "
            'qualitatively; the rule first stated (1 sd, $\\ge 0.5$ and $\\ge 0.2$) is '
            'judged and shown beside it',
            '—',
            'restated after figure 48 was seen, to measure what the eye sees; as the '
            'change came after the result, both verdicts are shown'),
    Reading('axis_band', CHOICE,
            'the boundaries 163.3, 186.5, 190, 213, 240, 264.7 of section 3.1',
            'every claim also judged across the band of scales mapping a boundary onto a '
            'located event of the same nature: 163.3 onto the birth (fold) of the period-4 '
            'orbit, 186.5 onto its period doubling, 213 and 240 onto the first and second '
            'Neimark–Sacker points of the period-1 orbit; 190 and 264.7 have no such event; '
            'R1 and R2 (simulated at paper frequencies) at the pair scales only',
            '`claims.axis_band.PAIRS`',
            'the scale is a reading of a gap: a verdict that changes inside the band depends '
            'on it, one "not reproduced" at every scale of the band does not'),
)

#: the numbers by which the model notes and the parameter table's sources quote a reading
#: ("note 7"), to its key
NOTE_KEYS = {2: "mesh_sign", 3: "eta_h", 4: "bearing", 6: "eps", 7: "kw_phase",
             8: "eccentric", 9: "static_forces", 10: "e_v", 13: "mu0",
             14: "friction_closure", 15: "t_sync", 16: "t_interval", 17: "noise",
             18: "step", 19: "transient", 22: "x0", 23: "omega_axis", 24: "divergence",
             25: "mesh_damping"}


def number(key, readings=READINGS):
    """Returns the number of the reading ``key``: its position in ``readings``, from 1.

    Parameters
    ----------
    key : str
        A :attr:`Reading.key`; ValueError naming the known keys otherwise.
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    int
    """
    for n, r in enumerate(readings, 1):
        if r.key == key:
            return n
    raise ValueError(f"unknown reading {key!r}; known: {', '.join(r.key for r in readings)}")


def ref(key, readings=READINGS):
    """Returns the MyST reference to the reading ``key``, e.g. "{ref}`reading 7
    <tab-model-readings>`", for the prose of any page (glued with ``glue.text`` and shown
    with ``{glue:md}`name:myst```).

    Parameters
    ----------
    key : str
        A :attr:`Reading.key`; ValueError naming the known keys otherwise.
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    str
    """
    return f"{{ref}}`reading {number(key, readings)} <{LABEL}>`"


def refs(*keys, readings=READINGS):
    """Returns the references to several readings, e.g. "{ref}`reading 2 <...>`, {ref}`
    reading 8 <...>`" (:func:`ref` of each, joined by ", ").

    Parameters
    ----------
    *keys : str
        :attr:`Reading.key` values.
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    str
    """
    return ", ".join(ref(k, readings) for k in keys)


def _cell(text):
    # a "|" inside a cell would end it
    return text.replace("|", "\\|")


def table(readings=READINGS):
    """Returns the model page's table of readings as Markdown: one row per reading, its
    number (its position) first.

    Parameters
    ----------
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    str
        A pipe table under :data:`HEADER`, "|" inside a cell escaped.
    """
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += [f"| {n} | " + " | ".join(_cell(c) for c in (r.paper, r.ours, r.switch, r.reason))
              + " |" for n, r in enumerate(readings, 1)]
    return "\n".join(lines)


def _ranges(numbers):
    """"1–24", "1–3, 7" ... of increasing integers."""
    out, start = [], None
    for i, n in enumerate(numbers):
        if start is None:
            start = n
        if i + 1 == len(numbers) or numbers[i + 1] != n + 1:
            out.append(f"{start}" if start == n else f"{start}–{n}")
            start = None
    return ", ".join(out)


def numbering_text(readings=READINGS):
    """Returns the sentence on the table's numbering: which numbers are those of the model
    notes and which are choices of this implementation, read from the registry.

    Parameters
    ----------
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    str
        E.g. "Numbers 1–24 are those of the model notes; 25–32 are choices this
        implementation had to make on top."
    """
    notes = [n for n, r in enumerate(readings, 1) if r.source == NOTES]
    choices = [n for n, r in enumerate(readings, 1) if r.source == CHOICE]
    parts = []
    if notes:
        parts.append(("Numbers " if len(notes) > 1 else "Number ") + _ranges(notes)
                     + (" are those" if len(notes) > 1 else " is that") + " of the model notes")
    if choices:
        verb = " are choices" if len(choices) > 1 else " is a choice"
        head = "" if notes else ("Numbers " if len(choices) > 1 else "Number ")
        parts.append(head + _ranges(choices) + verb + " this implementation had to make"
                     + (" on top" if notes else ""))
    return "; ".join(parts) + "."


def counts(readings=READINGS):
    """Returns how many readings come from the model notes and how many are choices of
    this implementation.

    Parameters
    ----------
    readings : sequence of Reading
        The registry (default :data:`READINGS`).

    Returns
    -------
    (int, int)
        (from the model notes, implementation choices).
    """
    return (sum(r.source == NOTES for r in readings),
            sum(r.source == CHOICE for r in readings))


_NOTE = re.compile(r"\bnotes? (\d+(?:, \d+)*)")


def link_notes(text):
    """Returns ``text`` with every "note N" (or "notes N, M") quoting a reading by the
    model notes' number (:data:`NOTE_KEYS`) replaced by :func:`ref` of that reading.

    Parameters
    ----------
    text : str
        E.g. a source cell of the parameter table, "assumption (note 4)".

    Returns
    -------
    str
        E.g. "assumption ({ref}`reading 4 <tab-model-readings>`)"; a number not in
        :data:`NOTE_KEYS` is left as it is.
    """
    def one(m):
        nums = [int(s) for s in m.group(1).split(", ")]
        if not all(n in NOTE_KEYS for n in nums):
            return m.group(0)
        return refs(*(NOTE_KEYS[n] for n in nums))
    return _NOTE.sub(one, text)


def glue_refs(**names):
    """Returns None; glues, for each ``name=key`` (or ``name=(key, ...)``), the reference
    :func:`refs` under "reading-<name>", for the page's prose to show with
    ``{glue:md}`reading-<name>:myst```.

    Parameters
    ----------
    **names : str or tuple of str
        Glue name suffixes and the keys of the readings they refer to.

    Returns
    -------
    None
    """
    from ..viz import glue
    for name, keys in names.items():
        glue.text(f"reading-{name}", refs(*((keys,) if isinstance(keys, str) else keys)))
