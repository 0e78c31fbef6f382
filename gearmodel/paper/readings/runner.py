"""The search over a whole design: each reading's score cached on disk under the code
and the rules that produced it (:func:`cached_score`, :func:`rules_version`), and
:func:`run`, which scores a design on the dask path of
:mod:`gearmodel.services.distributed` (a LocalCluster by default, or a scheduler address),
each reading cached as it finishes, so that an interrupted search resumes. A file is
judged again under what it records (:func:`rescore`: its rules version, its axis rule and
profiled scales, its sweeps).

Every reading is judged on section 3.1's claims; those of sections 3.2 and 3.3 are judged
on the first ``n_full`` readings of the design only (a prefix of a Sobol sequence, itself
balanced when ``n_full`` is a power of two), as they need seven more diagrams.
"""

import dataclasses
import hashlib

import numpy as np

from ... import api
from ...dynamics import checks
from ...model.params import GearParams
from ...services import distributed, store
from .. import axis, cases, claims, study
from . import axes
from .reading import (AXIS_FALLBACK, BASINS, GRID, RULES, TPASS, CachedReadingInputs, ReadingInputs,
                      Score, _case_changes, score)
from .result import NOT_JUDGED, SearchResult
from .space import SPACE, _complete, design, params

#: the root seed of the committed search (:data:`COMMITTED`)
SEED = 20261216


def rules_version():
    """Returns a hash (16 hex digits) of what a score depends on beyond the computational
    core (:func:`gearmodel.services.store.code_version`): the source of every claim's
    judge and of the rules they call, the rules' shares and chaos threshold, the regimes'
    analysis (:mod:`gearmodel.paper.analysis`), the cases and the search's sweeps and
    scoring (:mod:`gearmodel.paper.readings.reading`). Prose elsewhere in those modules
    does not change it.

    Returns
    -------
    str
        With the code version, part of the key of a cached score. Computed once per
        process, when this package is imported (the sources of the loaded functions: an
        edit made later is seen by the next process).
    """
    global _RULES_VERSION
    if _RULES_VERSION is not None:
        return _RULES_VERSION
    import inspect

    from .. import analysis
    h = hashlib.sha256(store.code_version().encode())
    parts = [inspect.getsource(analysis), inspect.getsource(cases)]
    parts += [inspect.getsource(c.judge) for c in claims.CLAIMS.values()]
    parts += [inspect.getsource(f) for f in (
        claims.interval_claim, claims.exponent_claim, claims.divergence_claim,
        claims.chaos_everywhere_claim, claims.sequence_claim, claims._nearby_band,
        claims._count_changes, claims.count_claim, claims.judge, claims.judged_on,
        study.grid_cell_omega_ref, study.step, axis.from_diagram, axis._lower_period,
        axis.located, axis.basin_branches, axis.from_branches, axis._birth_fold,
        axes.profile, axes.favour, axes.profiled_fit, claims.ConfirmedTori,
        study.chaotic_fraction, ReadingInputs, score, params, _case_changes)]
    from .. import tori
    parts.append(inspect.getsource(tori))
    parts.append(repr((claims.REPRODUCED, claims.QUALITATIVE, claims.QUALITATIVE_INTERVAL,
                       study.CHAOS_THRESHOLD, GRID, TPASS, claims.VERSIONS, axes.RULE_OF,
                       AXIS_FALLBACK, axis.SPAN, axis.LOWER_TOL, axis.MAX_CELLS,
                       BASINS, cases.scenario_settings(False, BASINS))))
    for part in parts:
        h.update(part.encode())
    _RULES_VERSION = h.hexdigest()[:16]
    return _RULES_VERSION


_RULES_VERSION = None


def _rules(rules):
    return claims.rules_of(rules) if isinstance(rules, str) else rules


def _profile(rules, profile):
    # the scales profiled: only under the located-fold rule (the book's band by default)
    if axes.RULE_OF.get(rules.version) != axes.LOCATED:
        return None
    return axes.book_profile() if profile is None else profile


def _key_settings(reading, sections, grid, tpass, rules=RULES, profile=None):
    r = _complete(reading)
    rules = _rules(rules)
    prof = _profile(rules, profile)
    key = dict(sections=list(sections), n_transient=int(r["n_transient"]), x0=r["x0"],
               grid=dataclasses.asdict(grid or GRID), tpass=dataclasses.asdict(tpass or TPASS),
               rules=rules_version(), rules_version=rules.version,
               axis_rule=axes.RULE_OF[rules.version])
    if prof is not None:
        key.update(axis_scales=list(prof.scales), axis_fitted=prof.fitted)
    return key


def _score_of(reading, hit):
    # a cached score; entries without a source were stored by the grid-cell rule
    src = (str(hit["axis_source"]) if "axis_source" in hit else
           axes.FALLBACK if bool(hit["fallback"]) else axes.GRID_CELL)
    return Score(_complete(reading), hit["codes"].astype(np.int8), float(hit["omega_ref"]),
                 src)


def _arrays(sc):
    return dict(codes=sc.codes, omega_ref=np.array(sc.omega_ref),
                fallback=np.array(sc.fallback), axis_source=np.array(sc.axis_source))


def cached_score(reading, sections=("3.1", "3.2", "3.3"), grid=None, tpass=None,
                 rules=RULES, profile=None):
    """Returns :func:`score` (same arguments but ``inputs``), from the disk cache when
    this reading was scored with this code, these rules and these profiled scales.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES`.
    sections : sequence of str, optional
        Keys of :data:`SECTIONS`.
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).
    rules : Rules or str, optional
        Default :data:`RULES`.
    profile : Profile, optional
        The profiled scales of the located-fold rule (default
        :func:`.axes.book_profile`).

    Returns
    -------
    Score
        Its ``axis_source`` stored and read back with the codes.
    """
    rules = _rules(rules)
    prof = _profile(rules, profile)
    p = params(reading)
    st = _key_settings(reading, sections, grid, tpass, rules, prof)
    om = (grid or GRID).omegas
    hit = store.lookup("search_reading", p, om, st)
    if hit is not None:
        return _score_of(reading, hit)
    sc = score(reading, sections, grid, tpass, rules=rules, profile=prof)
    store.store("search_reading", p, om, st, _arrays(sc))
    return sc


class SearchInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`run`: ``done`` of ``total`` readings had finished; they are
    in the cache (``cached`` True), so the same command resumes from them."""

    def __init__(self, done, total):
        super().__init__(f"{done} of {total} readings finished")
        self.done, self.total, self.cached, self.unit = done, total, True, "readings"


def _task(reading, sections, grid, tpass, rules=RULES, profile=None):
    """One reading on a worker: its codes, axis and axis source (cached there too)."""
    return _arrays(cached_score(reading, sections, grid, tpass, rules, profile))


def warm():
    """Compiles the sweep kernels of both kinds of lanes (a two-frequency, few-period
    sweep on the tables and one with the forcing per lane): :func:`run` calls it on every
    worker before the readings start, so that no reading's time includes a compilation.

    Returns
    -------
    None
    """
    om = np.array([1.5, 2.0])
    for p in (GearParams.paper(), GearParams.paper(sampling="nearest")):
        api.bifurcation_and_lyapunov(p, om, 2, 2, 1, 2)


def run(n=1024, n_full=256, seed=None, scheduler=None, n_workers=None, progress=True,
        grid=None, tpass=None, rules=RULES, rows=None):
    """Returns the :class:`SearchResult` of a design of ``n`` readings (plus the default).

    Every reading is judged on section 3.1's claims; the default reading and the first
    ``n_full`` drawn readings also on sections 3.2 and 3.3, under ``rules`` and the axis
    rule of their version (:data:`.axes.RULE_OF`; the source of each reading's axis is
    stored). Readings already scored with this code are read from the cache (an
    interrupted search resumes where it stopped).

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
    rules : Rules or str, optional
        The rules or their version name (default :data:`RULES`), recorded in the file.
    rows : list of dict, optional
        The readings themselves instead of the design (row 0 first, judged on every
        section like the design's default); ``n`` is then ``len(rows) - 1``.

    Returns
    -------
    SearchResult

    Raises
    ------
    ValueError
        If ``n``, ``n_full``, ``seed`` or ``rules`` is out of range, or the scheduler is
        unknown.
    SearchInterrupted
        On Ctrl-C (a KeyboardInterrupt): how many readings finished; they are in the
        cache.
    """
    import time

    from tqdm import tqdm
    rules = _rules(rules)
    if rules.version not in axes.RULE_OF:
        raise ValueError(f"rules must be one of {', '.join(axes.RULE_OF)}, got "
                         f"{rules.version!r}")
    if rows is not None:
        rows = [_complete(r) for r in rows]
        n = len(rows) - 1
    n = checks.integer("n", n, 1)
    n_full = checks.integer("n_full", n_full, 0)
    seed = SEED if seed is None else seed
    if n_full > n:
        raise ValueError(f"n_full must be <= n = {n}, got {n_full}")
    scheduler = distributed.resolve(scheduler)
    rows = design(n, seed) if rows is None else rows
    prof = _profile(rules, None)
    full = ("3.1", "3.2", "3.3")
    secs = [full if i <= n_full else ("3.1",) for i in range(len(rows))]
    codes = np.full((len(rows), len(claims.CLAIMS)), NOT_JUDGED, dtype=np.int8)
    refs = np.full(len(rows), np.nan)
    source = np.full(len(rows), "", dtype="U16")
    todo = []
    t0 = time.perf_counter()
    om = (grid or GRID).omegas

    def put(i, out):
        sc = _score_of(rows[i], out)
        codes[i], refs[i], source[i] = sc.codes, sc.omega_ref, sc.axis_source

    for i, r in enumerate(rows):
        hit = store.lookup("search_reading", params(r), om,
                           _key_settings(r, secs[i], grid, tpass, rules, prof))
        if hit is None:
            todo.append(i)
        else:
            put(i, hit)
    n_cached = len(rows) - len(todo)
    bar = tqdm(total=len(rows), initial=n_cached, desc="search", unit="reading",
               disable=api.bar_disabled(progress))

    finished = [n_cached]

    def on_result(i, out):
        put(i, out)
        finished[0] += 1
        if scheduler != "serial":
            # a remote worker's cache is not ours: store each reading as it arrives
            st = _key_settings(rows[i], secs[i], grid, tpass, rules, prof)
            store.store("search_reading", params(rows[i]), om, st, out)
        bar.update(1)
        if api.STOP.is_set():
            raise KeyboardInterrupt

    try:
        distributed.run([(i, (rows[i], secs[i], grid, tpass, rules, prof)) for i in todo],
                        _task, scheduler, on_result, warm=warm, n_workers=n_workers)
    except KeyboardInterrupt:
        raise SearchInterrupted(finished[0], len(rows)) from None
    finally:
        bar.close()
    rule = axes.RULE_OF[rules.version]
    meta = dict(seed=int(seed), n=n, n_full=n_full, code=store.code_version(),
                rules=rules_version(), rules_version=rules.version, axis_rule=rule,
                claims=list(claims.CLAIMS),
                grid=dataclasses.asdict(grid or GRID), tpass=dataclasses.asdict(tpass or TPASS),
                chaos_threshold=study.CHAOS_THRESHOLD, readings_cached=n_cached,
                readings_computed=len(todo), seconds=round(time.perf_counter() - t0, 1),
                space=[dataclasses.asdict(d) for d in SPACE])
    if rule == axes.GRID_CELL:
        meta["axis_fallback"] = AXIS_FALLBACK
    else:
        meta.update(axis_scales=list(prof.scales), axis_fitted=prof.fitted)
    return SearchResult(rows, codes, refs, meta, axis_source=source)


def judged_as(res):
    """Returns what the readings of a file are judged under: (rules, axis rule, profile,
    grid, tpass), as the file records them (a file that records no rules version: the
    grid-cell rule's V1, under which such files were written).

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    (Rules, str, Profile or None, Settings, Settings)
    """
    rules = claims.rules_of(res.rules_version or claims.V1.version)
    rule = res.meta.get("axis_rule", axes.RULE_OF[rules.version])
    if rule != axes.RULE_OF[rules.version]:
        raise ValueError(f"the file's axis rule {rule!r} is not that of its rules "
                         f"{rules.version} ({axes.RULE_OF[rules.version]!r})")
    prof = (axes.Profile(tuple(res.meta["axis_scales"]), res.meta["axis_fitted"])
            if rule == axes.LOCATED else None)
    grid = dataclasses.replace(GRID, **res.meta["grid"]) if "grid" in res.meta else GRID
    tpass = dataclasses.replace(TPASS, **res.meta["tpass"]) if "tpass" in res.meta else TPASS
    return rules, rule, prof, grid, tpass


def rescore(res, i, cached=False):
    """Returns reading ``i`` of a file judged again under what the file records
    (:func:`judged_as`), on the sections it was judged on, and the inputs it was judged
    on.

    Parameters
    ----------
    res : SearchResult
    i : int
        A reading index, 0 <= i < len(res.readings).
    cached : bool
        Take the diagrams through the results cache (:class:`CachedReadingInputs`, the
        book's recomputed readings) rather than computing them.

    Returns
    -------
    (Score, ReadingInputs)
    """
    if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not (
            0 <= i < len(res.readings)):
        raise ValueError(f"i must be an integer in [0, {len(res.readings)}), got {i!r}")
    rules, rule, prof, grid, tpass = judged_as(res)
    secs = ("3.1", "3.2", "3.3") if res.held()[i] >= 0 else ("3.1",)
    cls = CachedReadingInputs if cached else ReadingInputs
    inp = cls(res.readings[i], grid, tpass, fallback=res.meta.get("axis_fallback",
                                                                   AXIS_FALLBACK),
              axis_rule=rule)
    return score(res.readings[i], secs, grid, tpass, inputs=inp, rules=rules,
                 profile=prof), inp


rules_version()      # at import: the hash of the loaded functions' sources
