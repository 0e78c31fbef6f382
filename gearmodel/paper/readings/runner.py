"""The search over a whole design: each reading's score cached on disk under the code
and the rules that produced it (:func:`cached_score`, :func:`rules_version`), and
:func:`run`, which scores a design on the dask path of
:mod:`gearmodel.services.distributed` (a LocalCluster by default, or a scheduler address),
each reading cached as it finishes, so that an interrupted search resumes.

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
from .. import cases, claims, study
from .reading import (AXIS_FALLBACK, AXIS_RULE, GRID, RULES, TPASS, ReadingInputs, Score,
                      _case_changes, score)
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
        study.grid_cell_omega_ref, study.step,
        study.chaotic_fraction, ReadingInputs, score, params, _case_changes)]
    parts.append(repr((claims.REPRODUCED, claims.QUALITATIVE, claims.QUALITATIVE_INTERVAL,
                       study.CHAOS_THRESHOLD, GRID, TPASS, RULES, AXIS_RULE, AXIS_FALLBACK)))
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
        return Score(_complete(reading), hit["codes"].astype(np.int8), float(hit["omega_ref"]),
                     bool(hit["fallback"]))
    sc = score(reading, sections, grid, tpass)
    store.store("search_reading", p, om, st, dict(codes=sc.codes,
                                                  omega_ref=np.array(sc.omega_ref),
                                                  fallback=np.array(sc.fallback)))
    return sc


class SearchInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`run`: ``done`` of ``total`` readings had finished; they are
    in the cache (``cached`` True), so the same command resumes from them."""

    def __init__(self, done, total):
        super().__init__(f"{done} of {total} readings finished")
        self.done, self.total, self.cached, self.unit = done, total, True, "readings"


def _task(reading, sections, grid, tpass):
    """One reading on a worker: its codes and axis (cached there too)."""
    sc = cached_score(reading, sections, grid, tpass)
    return dict(codes=sc.codes, omega_ref=np.array(sc.omega_ref), fallback=np.array(sc.fallback))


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
    fallback = np.zeros(len(rows), dtype=bool)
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
            fallback[i] = bool(hit["fallback"])
    n_cached = len(rows) - len(todo)
    bar = tqdm(total=len(rows), initial=n_cached, desc="search", unit="reading",
               disable=api.bar_disabled(progress))

    finished = [n_cached]

    def on_result(i, out):
        codes[i], refs[i] = out["codes"], float(out["omega_ref"])
        fallback[i] = bool(out["fallback"])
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
                        scheduler, on_result, warm=warm, n_workers=n_workers)
    except KeyboardInterrupt:
        raise SearchInterrupted(finished[0], len(rows)) from None
    finally:
        bar.close()
    meta = dict(seed=int(seed), n=n, n_full=n_full, code=store.code_version(),
                rules=rules_version(), rules_version=RULES.version, axis_rule=AXIS_RULE,
                axis_fallback=AXIS_FALLBACK, claims=list(claims.CLAIMS),
                grid=dataclasses.asdict(grid or GRID), tpass=dataclasses.asdict(tpass or TPASS),
                chaos_threshold=study.CHAOS_THRESHOLD, readings_cached=n_cached,
                readings_computed=len(todo), seconds=round(time.perf_counter() - t0, 1),
                space=[dataclasses.asdict(d) for d in SPACE])
    return SearchResult(rows, codes, refs, meta, fallback)


rules_version()      # at import: the hash of the loaded functions' sources
