"""The search over the paper's readings (issue 15): which readings of an ambiguous paper,
if any, make its claims hold.

A *reading* is one value of every unknown of :data:`SPACE`: the parameters the paper does
not give (the bearing stiffness ratio, damping), those it gives ambiguously (the mean mesh
stiffness, e_v*, F_gx*, mu0), the discrete readings of its equations (the sign in (11), the
eccentric factor, how k_w enters) and the numerics it may have used (nearest-step sampling
with h = 0.05, the transient length, the initial state). :func:`design` draws readings
with a scrambled Sobol sequence (:class:`scipy.stats.qmc.Sobol`, seeded from a
``numpy.random.SeedSequence``); the discrete readings are dimensions of the same sequence,
mapped to their levels, so every level gets its share of every continuous range.

:func:`score` judges one reading with the scorecard's own rules: it builds the diagrams the
claims read (the baseline, k_w, Coulomb and smoothed-Coulomb cases of
:mod:`gearmodel.paper.cases`, each with the reading's parameters), fits the reading's own
frequency axis by the scorecard's rule (its first period-4 orbit onto 163.3, claim B1/B2)
and calls every claim's judge of :data:`gearmodel.paper.claims.CLAIMS`, the same functions
the scorecard calls. :func:`run` scores a whole design on the dask path of
:mod:`gearmodel.services.distributed` (a LocalCluster by default, or a scheduler address),
each reading cached on disk as it finishes (an interrupted search resumes), and returns a
:class:`SearchResult`, which :meth:`SearchResult.save` writes as a small ``.npz`` (scores and
readings only, with its code version and seed).

The sections searched: the claims of section 3.1 (B1-B8, X1) need one diagram, so every
reading is judged on them; those of 3.2 and 3.3 (K1-K3, C1-C4, S1-S3) need seven more,
three of them with a passage-time friction that needs a ten times smaller step, so they
are judged on the first ``n_full`` readings of the design (a prefix of a Sobol sequence,
itself balanced when ``n_full`` is a power of two). The claims of section 3.4 (R1-R3: the
effect of noise on a period-1 orbit) are not searched: they hold under the default reading
already (the scorecard), and no reading here is about noise.

What a result says (rankings, settled verdicts, the chapter's tables and prose) is in
:mod:`gearmodel.paper.search_report`, its figures in :mod:`gearmodel.paper.search_figures`.
"""

import dataclasses
import hashlib
import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import api
from ..dynamics import checks
from ..model.params import PAPER_X0, GearParams
from ..services import distributed, store
from . import cases, claims, study

# -----------------------------------------------------------------------------------------
# the search space


@dataclass(frozen=True)
class Range:
    """A continuous unknown: drawn in [lo, hi] (log-uniformly when ``log``), its book
    default and why the range."""
    name: str
    lo: float
    hi: float
    log: bool
    default: float
    why: str
    integer: bool = False

    def value(self, u):
        """Returns the value at the unit coordinate ``u``.

        Parameters
        ----------
        u : float or numpy.ndarray
            In [0, 1).

        Returns
        -------
        float or numpy.ndarray
            ``lo + u (hi - lo)``, or ``lo (hi/lo)^u`` when :attr:`log`; rounded to an
            integer when :attr:`integer`.
        """
        v = self.lo * (self.hi / self.lo) ** u if self.log else self.lo + u * (self.hi - self.lo)
        return np.round(v) if self.integer else v


@dataclass(frozen=True)
class Choice:
    """A discrete reading: its levels, the share of the design each gets, its default
    and why."""
    name: str
    levels: tuple
    shares: tuple
    default: str
    why: str

    def value(self, u):
        """Returns the index of the level at the unit coordinate ``u``.

        Parameters
        ----------
        u : float or numpy.ndarray
            In [0, 1).

        Returns
        -------
        int or numpy.ndarray
            The level whose share of [0, 1) holds ``u``.
        """
        edges = np.cumsum(self.shares)[:-1]
        return np.searchsorted(edges, u, side="right")


#: the unknowns searched, in the order of the design's columns
SPACE = (
    Range("bearing", 0.5, 2.0, True, 1.1,
          "the four bearing stiffness ratios (one value): never given (note 4); the range "
          "of chapter 9's map, the mesh's 1.1 in its middle"),
    Range("gamma_bearing", 0.005, 0.05, True, 0.01,
          "the four bearing damping ratios: 0.01 listed; gear damping ratios of 0.005-0.05 "
          "are usual, and the listed values may be 2 gamma or gamma"),
    Range("gamma_mesh", 0.005, 0.05, True, 0.01,
          "the three mesh damping ratios: gamma_pg = 0.01 is the only one listed (note 25)"),
    Range("eta_h", 0.9, 1.3, False, 1.1,
          "the mean mesh stiffness ratio: 1.1 read as the mean, 1.0 the alternative (note 3)"),
    Range("e_v", 0.02, 0.5, True, 0.05,
          "the transmission error e_v*: 0.05 listed, e_v/b_c = 0.5 from the listed e_v and "
          "b_c (note 10)"),
    Range("F_gx", -0.2, 0.2, False, 0.02,
          "the missing load F_gx*: any sign, up to the largest listed load 0.2 (note 9)"),
    Range("mu0", 0.05, 0.991, True, 0.05,
          "the friction coefficient: 0.05 a lubricated value, 0.991 the literal S_avg "
          "(note 13); used by the friction claims only"),
    Range("n_transient", 50, 2000, True, 2000,
          "transient mesh periods before the section: not stated (note 19); 50 is what a "
          "quick computation might use, 2000 the book's", integer=True),
    Choice("mesh_sign", ("corrected", "literal"), (0.5, 0.5), "corrected",
           "the sign of the mesh force in (11), the one printed sign that breaks Newton's "
           "law (note 2); the other signs (F_1-3, 28) agree with it and are as printed"),
    Choice("eccentric", ("z2", "literal"), (0.5, 0.5), "z2",
           "the eccentric factor of (11): (w/z)^2 as in (13)-(17), or w^2/z1 as printed "
           "(note 8)"),
    Choice("kw_mode", ("amplitude", "phase"), (0.5, 0.5), "amplitude",
           "k_w as an amplitude of the stiffness fluctuation (the text) or inside the "
           "cosine (the formula, note 7); used by the k_w claims only"),
    Choice("x0", ("paper", "rest"), (0.5, 0.5), "paper",
           "the initial state: the paper's (x_odd = 0, x_even = -0.1) or rest at the "
           "centre of every clearance (note 22)"),
    Choice("sampling", ("exact", "nearest"), (0.9375, 0.0625), "exact",
           "the section: exactly at kT, or the nearest step of a fixed h = 0.05 (the "
           "paper's literal scheme, note 18); 1 reading in 16, a share set when it ran on "
           "the direct path, five times slower (it now runs on lanes too)"),
)

NAMES = tuple(d.name for d in SPACE)

#: the root seed of the committed search (``data/search.npz``)
SEED = 20261216

#: the committed search (``make search`` writes it)
COMMITTED = Path(__file__).resolve().parents[2] / "data" / "search.npz"

#: the claims searched, by section
SECTIONS = claims.SEARCH_SECTIONS
SEARCHED = tuple(c for ids in SECTIONS.values() for c in ids)

#: verdict codes in the result file (-1: not judged for that reading)
CODES = {claims.N: 0, claims.Q: 1, claims.R: 2, claims.U: 3}
VERDICTS = {v: k for k, v in CODES.items()}
NOT_JUDGED = -1

#: the sweeps of a search reading: 300 frequencies over the book's range, 32 section
#: points (periods up to 13 seen twice), exponents over 300 mesh periods after 200; the
#: transient is the reading's own. Passage-time cases: a fifth of the frequencies.
GRID = cases.Settings(n_omega=300, n_transient=2000, n_points=32, lyap_transient=200,
                      lyap_periods=300)
TPASS = cases.Settings(n_omega=61, n_transient=600, n_points=32, lyap_transient=100,
                       lyap_periods=200)


def defaults():
    """Returns the book's default reading as a dict over :data:`NAMES`.

    Returns
    -------
    dict
        Floats for the ranges, level names for the choices.
    """
    return {d.name: d.default for d in SPACE}


def design(n, seed):
    """Returns ``n`` readings drawn with a scrambled Sobol sequence, the book's default
    reading first.

    Parameters
    ----------
    n : int
        Readings drawn, >= 1 (a power of two keeps the Sobol design balanced; the default
        reading is added in front, so the design has ``n + 1`` rows).
    seed : int
        Root of the scrambling, >= 0 (``numpy.random.SeedSequence(seed)``).

    Returns
    -------
    list of dict
        Row 0 the defaults (:func:`defaults`), then the drawn readings; floats for the
        ranges, level names for the choices.

    Raises
    ------
    ValueError
        If ``n < 1`` or ``seed < 0``.
    """
    from scipy.stats import qmc
    n = checks.integer("n", n, 1)
    seed = checks.integer("seed", seed, 0)
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    sob = qmc.Sobol(d=len(SPACE), scramble=True, seed=rng)
    m = int(math.ceil(math.log2(n)))
    u = sob.random_base2(m)[:n]
    rows = [defaults()]
    for row in u:
        r = {}
        for d, x in zip(SPACE, row):
            v = d.value(float(x))
            r[d.name] = d.levels[int(v)] if isinstance(d, Choice) else float(v)
        rows.append(r)
    return rows


def params(reading):
    """Returns the baseline GearParams of a reading.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES` (as :func:`design` returns; missing names take their
        default).

    Returns
    -------
    GearParams
        The paper's values with the reading's unknowns (the numerics ``n_transient`` and
        ``x0`` are not parameters: :func:`score` applies them).

    Raises
    ------
    ValueError
        If a name is unknown or a value outside its range.
    """
    r = _complete(reading)
    g_b, g_m = r["gamma_bearing"], r["gamma_mesh"]
    return GearParams.paper(
        bearing=r["bearing"], gamma_px=g_b, gamma_py=g_b, gamma_gx=g_b, gamma_gy=g_b,
        gamma_h1=g_m, gamma_h2=g_m, gamma_h3=g_m, eta_h=r["eta_h"], e_v=r["e_v"],
        F_gx=r["F_gx"], mu0=r["mu0"], mesh_sign=r["mesh_sign"], eccentric=r["eccentric"],
        kw_mode=r["kw_mode"], sampling=r["sampling"])


def _complete(reading):
    unknown = set(reading) - set(NAMES)
    if unknown:
        raise ValueError(f"unknown reading names {sorted(unknown)}; known: {', '.join(NAMES)}")
    r = dict(defaults(), **reading)
    for d in SPACE:
        if isinstance(d, Choice) and r[d.name] not in d.levels:
            raise ValueError(f"{d.name} must be one of {', '.join(d.levels)}; got "
                             f"{r[d.name]!r}")
        if isinstance(d, Range):
            r[d.name] = float(r[d.name])
            if not d.lo <= r[d.name] <= d.hi and r[d.name] != d.default:
                raise ValueError(f"{d.name} must be in [{d.lo:g}, {d.hi:g}], got "
                                 f"{r[d.name]!r}")
    return r


# -----------------------------------------------------------------------------------------
# one reading


def _case_changes(case):
    """Returns the fields in which ``case`` differs from the paper's parameters (k_w,
    friction, t_pass), to apply on top of a reading."""
    base, cp = GearParams.paper(), cases.lookup(case).params
    return {f.name: getattr(cp, f.name) for f in dataclasses.fields(GearParams)
            if getattr(cp, f.name) != getattr(base, f.name)}


class ReadingInputs:
    """What the claims are judged on for one reading: the diagrams of the scorecard's
    cases with the reading's parameters, on the reading's own fitted axis (the interface
    of :class:`gearmodel.paper.claims.Inputs`, so the scorecard's judges run unchanged).

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES`.
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps of the mesh-synchronous and the passage-time cases (default
        :data:`GRID`, :data:`TPASS`); the transient is the reading's ``n_transient``
        (at most ``tpass.n_transient`` for the passage-time cases).
    """

    def __init__(self, reading, grid=None, tpass=None):
        self.reading = _complete(reading)
        self.quick = False
        self.p = params(self.reading)
        ntr = int(self.reading["n_transient"])
        g = grid or GRID
        t = tpass or TPASS
        self._settings = {"main": dataclasses.replace(g, n_transient=ntr),
                          "tpass": dataclasses.replace(t, n_transient=min(ntr, t.n_transient))}
        self.x0 = None if self.reading["x0"] == "paper" else np.zeros_like(PAPER_X0)
        self._diagrams = {}
        self.ref = 1.0
        base = self._compute("baseline", "main")
        self.ref, self.w4 = study.fit_omega_ref(base)
        self._diagrams[("baseline", "main")] = dataclasses.replace(base, omega_ref=self.ref)

    def case_params(self, case):
        """Returns the GearParams of ``case`` under this reading.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.cases.CASES`.

        Returns
        -------
        GearParams
            The reading's parameters with the case's own changes (k_w, friction, t_pass).
        """
        return self.p.replace(**_case_changes(case))

    def _compute(self, case, kind):
        p = self.case_params(case)
        s = self._settings[kind]
        h = study.step(case, s, p)
        # one run of the lanes for both (the exponent's fiducial is the diagram's)
        bif, curve = api.bifurcation_and_lyapunov(p, s.omegas, s.n_transient, s.n_points,
                                                  s.lyap_transient, s.lyap_periods, h_max=h,
                                                  x0=self.x0)
        regimes = bif.regimes(curve.lam, chaos_threshold=study.CHAOS_THRESHOLD)
        return study.Diagram(case, bif, curve, regimes, self.ref)

    def diagram(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.study.Diagram` of ``case`` on the reading's
        axis, computed on first use.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.cases.CASES`.
        kind : {"main", "tpass"}
            The sweep: :data:`GRID` or :data:`TPASS`.

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            self._diagrams[key] = self._compute(case, kind)
        return self._diagrams[key]


class CachedReadingInputs(ReadingInputs):
    """:class:`ReadingInputs` whose sweeps come from the on-disk results cache
    (:mod:`gearmodel.services.cache`, keyed by parameters, settings and code version): the
    book recomputes its best readings once per code version, not at every build. The
    search itself does not cache the diagrams (a thousand readings would fill the disk);
    it caches each reading's verdicts."""

    def _compute(self, case, kind):
        from ..services import cache
        p = self.case_params(case)
        s = self._settings[kind]
        h = study.step(case, s, p)
        bif, curve = cache.bifurcation_and_lyapunov(p, s.omegas, s.n_transient, s.n_points,
                                                    s.lyap_transient, s.lyap_periods,
                                                    h_max=h, x0=self.x0)
        regimes = bif.regimes(curve.lam, chaos_threshold=study.CHAOS_THRESHOLD)
        return study.Diagram(case, bif, curve, regimes, self.ref)


@dataclass(frozen=True)
class Score:
    """One reading's verdicts: ``codes`` over :data:`gearmodel.paper.claims.CLAIMS`
    (:data:`CODES`, -1 not judged), the fitted ``omega_ref`` and the reading."""
    reading: dict
    codes: np.ndarray
    omega_ref: float

    @property
    def held(self):
        """Returns the number of judged claims that hold (reproduced, or qualitatively).

        Returns
        -------
        int
        """
        return int(np.sum((self.codes == 1) | (self.codes == 2)))


def score(reading, sections=("3.1", "3.2", "3.3"), grid=None, tpass=None, inputs=None):
    """Returns the :class:`Score` of one reading: every claim of ``sections`` judged by
    its scorecard judge on the reading's diagrams.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES` (missing names take their default).
    sections : sequence of str, optional
        Keys of :data:`SECTIONS` (default all three).
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).
    inputs : ReadingInputs, optional
        Diagrams already computed for this reading (the book reuses them for figures).

    Returns
    -------
    Score

    Raises
    ------
    ValueError
        If a section is unknown, or as :func:`params`.
    """
    for s in sections:
        if s not in SECTIONS:
            raise ValueError(f"sections must be among {', '.join(SECTIONS)}; got {s!r}")
    inputs = inputs or ReadingInputs(reading, grid, tpass)
    ids = [c for s in sections for c in SECTIONS[s]]
    codes = np.full(len(claims.CLAIMS), NOT_JUDGED, dtype=np.int8)
    with warnings.catch_warnings():
        # a reading that diverges at every frequency leaves all-NaN amplitudes: the
        # judges then say "not reproduced", numpy's warning adds nothing
        warnings.simplefilter("ignore", RuntimeWarning)
        for j, (cid, claim) in enumerate(claims.CLAIMS.items()):
            if cid in ids:
                codes[j] = CODES[claims.judge(claim, inputs).verdict]
    return Score(inputs.reading, codes, float(inputs.ref))


def rules_version():
    """Returns a hash (16 hex digits) of what a score depends on beyond the computational
    core (:func:`gearmodel.services.store.code_version`): the source of every claim's
    judge and of the rules they call, the rules' shares and chaos threshold, the regimes'
    analysis (:mod:`gearmodel.paper.analysis`), the cases and this module's sweeps and
    scoring. Prose elsewhere in those modules does not change it.

    Returns
    -------
    str
        With the code version, part of the key of a cached score. Computed once per
        process, when this module is imported (the sources of the loaded functions: an
        edit made later is seen by the next process).
    """
    global _RULES_VERSION
    if _RULES_VERSION is not None:
        return _RULES_VERSION
    import inspect

    from . import analysis
    h = hashlib.sha256(store.code_version().encode())
    parts = [inspect.getsource(analysis), inspect.getsource(cases)]
    parts += [inspect.getsource(c.judge) for c in claims.CLAIMS.values()]
    parts += [inspect.getsource(f) for f in (
        claims.interval_claim, claims.exponent_claim, claims.divergence_claim,
        claims.chaos_everywhere_claim, claims.sequence_claim, claims._nearby_band,
        claims._count_changes, claims.judge, study.fit_omega_ref, study.step,
        study.chaotic_fraction, ReadingInputs, score, params, _case_changes)]
    parts.append(repr((claims.REPRODUCED, claims.QUALITATIVE, claims.QUALITATIVE_INTERVAL,
                       study.CHAOS_THRESHOLD, GRID, TPASS)))
    for part in parts:
        h.update(part.encode())
    _RULES_VERSION = h.hexdigest()[:16]
    return _RULES_VERSION


_RULES_VERSION = None


def _key_settings(reading, sections, grid, tpass):
    r = _complete(reading)
    return dict(sections=list(sections), n_transient=int(r["n_transient"]), x0=r["x0"],
                grid=dataclasses.asdict(grid or GRID), tpass=dataclasses.asdict(tpass or TPASS),
                rules=rules_version())


def cached_score(reading, sections=("3.1", "3.2", "3.3"), grid=None, tpass=None):
    """Returns :func:`score` (same arguments but ``inputs``), from the disk cache when
    this reading was scored with this code.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES`.
    sections : sequence of str, optional
        Keys of :data:`SECTIONS`.
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).

    Returns
    -------
    Score
    """
    p = params(reading)
    st = _key_settings(reading, sections, grid, tpass)
    om = (grid or GRID).omegas
    hit = store.lookup("search_reading", p, om, st)
    if hit is not None:
        return Score(_complete(reading), hit["codes"].astype(np.int8), float(hit["omega_ref"]))
    sc = score(reading, sections, grid, tpass)
    store.store("search_reading", p, om, st, dict(codes=sc.codes,
                                                  omega_ref=np.array(sc.omega_ref)))
    return sc


# -----------------------------------------------------------------------------------------
# the whole design


class SearchInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`run`: ``done`` of ``total`` readings had finished; they are
    in the cache (``cached`` True), so the same command resumes from them."""

    def __init__(self, done, total):
        super().__init__(f"{done} of {total} readings finished")
        self.done, self.total, self.cached, self.unit = done, total, True, "readings"


@dataclass
class SearchResult:
    """A scored design: ``readings`` (list of dict, row 0 the default reading),
    ``codes`` (n, 22) over :data:`gearmodel.paper.claims.CLAIMS` (:data:`CODES`, -1 not
    judged), ``omega_ref`` (n,), and what produced it (``meta``: seed, n, n_full, code
    and rules versions, the sweeps, the elapsed time)."""
    readings: list
    codes: np.ndarray
    omega_ref: np.ndarray
    meta: dict

    @property
    def claim_ids(self):
        """Returns the claim ids of the columns of :attr:`codes`.

        Returns
        -------
        tuple of str
        """
        return tuple(self.meta["claims"])

    def column(self, cid):
        """Returns the verdict codes of one claim over the readings.

        Parameters
        ----------
        cid : str
            A claim id (B1 ... X1).

        Returns
        -------
        numpy.ndarray of int8
        """
        if cid not in self.claim_ids:
            raise ValueError(f"unknown claim {cid!r}; known: {', '.join(self.claim_ids)}")
        return self.codes[:, self.claim_ids.index(cid)]

    def held(self, ids=None):
        """Returns, per reading, the number of claims among ``ids`` that hold
        (reproduced, or reproduced qualitatively).

        Parameters
        ----------
        ids : sequence of str, optional
            Claim ids (default every searched claim, :data:`SEARCHED`).

        Returns
        -------
        numpy.ndarray of int
            -1 for a reading on which some of ``ids`` were not judged.
        """
        ids = SEARCHED if ids is None else ids
        cols = np.stack([self.column(c) for c in ids], axis=1)
        n = np.sum((cols == 1) | (cols == 2), axis=1)
        return np.where(np.any(cols == NOT_JUDGED, axis=1), -1, n)

    def values(self, name):
        """Returns one unknown over the readings.

        Parameters
        ----------
        name : str
            A name of :data:`NAMES`.

        Returns
        -------
        numpy.ndarray
            Floats for a range, level names (str) for a choice.
        """
        if name not in NAMES:
            raise ValueError(f"unknown name {name!r}; known: {', '.join(NAMES)}")
        return np.array([r[name] for r in self.readings])

    def save(self, path):
        """Writes the result as a ``.npz`` (readings, codes, axes and the metadata as
        JSON; no pickled objects).

        Parameters
        ----------
        path : str or pathlib.Path
            The file to write.

        Returns
        -------
        pathlib.Path
        """
        path = Path(path)
        cols = {}
        for d in SPACE:
            v = self.values(d.name)
            cols["r_" + d.name] = v.astype(float) if isinstance(d, Range) else v.astype("U16")
        np.savez_compressed(path, codes=self.codes, omega_ref=self.omega_ref,
                            meta=np.array(json.dumps(self.meta, sort_keys=True)), **cols)
        return path


def load(path):
    """Returns the :class:`SearchResult` stored at ``path`` by :meth:`SearchResult.save`.

    Parameters
    ----------
    path : str or pathlib.Path
        A ``.npz`` written by :meth:`SearchResult.save`.

    Returns
    -------
    SearchResult
    """
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        n = z["codes"].shape[0]
        readings = []
        for i in range(n):
            r = {}
            for d in SPACE:
                x = z["r_" + d.name][i]
                r[d.name] = float(x) if isinstance(d, Range) else str(x)
            readings.append(r)
        return SearchResult(readings, z["codes"].astype(np.int8),
                            z["omega_ref"].astype(float), meta)


def _task(reading, sections, grid, tpass):
    """One reading on a worker: its codes and axis (cached there too)."""
    sc = cached_score(reading, sections, grid, tpass)
    return dict(codes=sc.codes, omega_ref=np.array(sc.omega_ref))


def _warm():
    """Compiles the sweep kernels of both kinds of lanes on a worker (a two-frequency,
    few-period sweep on the tables and one with the forcing per lane), before the
    readings start."""
    om = np.array([1.5, 2.0])
    for p in (GearParams.paper(), GearParams.paper(sampling="nearest")):
        api.bifurcation_and_lyapunov(p, om, 2, 2, 1, 2)


def run(n=1024, n_full=256, seed=None, scheduler=None, n_workers=None, progress=True,
        grid=None, tpass=None):
    """Returns the :class:`SearchResult` of a design of ``n`` readings (plus the default).

    Every reading is judged on section 3.1's claims; the default reading and the first
    ``n_full`` drawn readings also on sections 3.2 and 3.3. Readings already scored with
    this code are read from the cache (an interrupted search resumes where it stopped).

    Parameters
    ----------
    n : int, optional
        Readings drawn by :func:`design`, >= 1 (default 1024).
    n_full : int, optional
        How many of them (the first) are judged on every searched section,
        0 <= n_full <= n (default 256).
    seed : int, optional
        Root of the design, >= 0 (default None: :data:`SEED`).
    scheduler : None, str or distributed.Client, optional
        "serial", "local" (a LocalCluster, one single-threaded worker per core), a
        scheduler address or a Client (:func:`gearmodel.services.distributed.resolve`;
        default None: ``$GEARMODEL_SCHEDULER``, else "local").
    n_workers : int, optional
        Workers of a "local" cluster, >= 1 (default one per core).
    progress : bool, optional
        A tqdm bar over readings (default True; off with ``TQDM_DISABLE``).
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).

    Returns
    -------
    SearchResult

    Raises
    ------
    ValueError
        If ``n``, ``n_full`` or ``seed`` is out of range, or the scheduler is unknown.
    SearchInterrupted
        On Ctrl-C (a KeyboardInterrupt): how many readings finished; they are in the
        cache.
    """
    import time

    from tqdm import tqdm
    n = checks.integer("n", n, 1)
    n_full = checks.integer("n_full", n_full, 0)
    seed = SEED if seed is None else seed
    if n_full > n:
        raise ValueError(f"n_full must be <= n = {n}, got {n_full}")
    scheduler = distributed.resolve(scheduler)
    rows = design(n, seed)
    full = ("3.1", "3.2", "3.3")
    secs = [full if i <= n_full else ("3.1",) for i in range(len(rows))]
    codes = np.full((len(rows), len(claims.CLAIMS)), NOT_JUDGED, dtype=np.int8)
    refs = np.full(len(rows), np.nan)
    todo = []
    t0 = time.perf_counter()
    for i, r in enumerate(rows):
        p = params(r)
        st = _key_settings(r, secs[i], grid, tpass)
        hit = store.lookup("search_reading", p, (grid or GRID).omegas, st)
        if hit is None:
            todo.append(i)
        else:
            codes[i], refs[i] = hit["codes"], float(hit["omega_ref"])
    n_cached = len(rows) - len(todo)
    bar = tqdm(total=len(rows), initial=n_cached, desc="search", unit="reading",
               disable=api.bar_disabled(progress))

    finished = [n_cached]

    def on_result(i, out):
        codes[i], refs[i] = out["codes"], float(out["omega_ref"])
        finished[0] += 1
        if scheduler != "serial":
            # a remote worker's cache is not ours: store each reading as it arrives
            st = _key_settings(rows[i], secs[i], grid, tpass)
            store.store("search_reading", params(rows[i]), (grid or GRID).omegas, st, out)
        bar.update(1)
        if api.STOP.is_set():
            raise KeyboardInterrupt

    try:
        distributed.run([(i, (rows[i], secs[i], grid, tpass)) for i in todo], _task,
                        scheduler, on_result, warm=_warm, n_workers=n_workers)
    except KeyboardInterrupt:
        raise SearchInterrupted(finished[0], len(rows)) from None
    finally:
        bar.close()
    meta = dict(seed=int(seed), n=n, n_full=n_full, code=store.code_version(),
                rules=rules_version(), claims=list(claims.CLAIMS),
                grid=dataclasses.asdict(grid or GRID), tpass=dataclasses.asdict(tpass or TPASS),
                chaos_threshold=study.CHAOS_THRESHOLD, readings_cached=n_cached,
                readings_computed=len(todo), seconds=round(time.perf_counter() - t0, 1),
                space=[dataclasses.asdict(d) for d in SPACE])
    return SearchResult(rows, codes, refs, meta)


rules_version()      # at import: the hash of the loaded functions' sources
