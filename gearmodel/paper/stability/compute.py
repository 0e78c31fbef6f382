"""The stability study computed: every variant of the design (:data:`.design.DESIGN`)
judged on all claims (:func:`judge_variant`), on the dask path of
:mod:`gearmodel.services.distributed` like the search (:func:`run`): first the split
step's blocks of frequencies (its dearest diagram, spread over the workers), then one
task per variant; each block and each variant's verdicts cached (the verdicts under the
code, the rules and the judges' sources), so that an interrupted run resumes and a rerun
under other rules only judges again (the diagrams stay in the results cache).
:func:`write` commits the result to an ``.npz`` file.
"""

import dataclasses
import hashlib
import json
import re
import time
from pathlib import Path

import numpy as np

from ...dynamics import checks
from ...model.params import GearParams
from ...services import distributed, store
from .. import analysis, claims, study
from . import design
from . import split
from .design import DESIGN, NotRun

#: the verdict of a (claim, variant) the variant cannot apply to
NOT_RUN = "not run"
#: the judged quantities of the baseline diagram (on the paper's axis) the file keeps
QUANTITIES = ("first chaos", "last chaos", "end of period-1")
_PERCENT = re.compile(r"(\d+(?:\.\d+)?)%")
#: the sources a verdict depends on beyond the store's code version (those present)
JUDGED_SOURCES = ("analysis.py", "cases.py", "study.py", "perturbation.py", "axis.py",
                  "tori.py", "stability/design.py", "stability/split.py",
                  "stability/compute.py")


def rules_version(rules=None):
    """Returns the version string of ``rules`` (``rules.version``, else "unversioned").

    Parameters
    ----------
    rules : gearmodel.paper.claims.Rules, optional
        Default :data:`gearmodel.paper.claims.BOOK`.

    Returns
    -------
    str
    """
    return getattr(claims.BOOK if rules is None else rules, "version", "unversioned")


def judged_version(rules=None):
    """Returns a hash (16 hex digits) of what a variant's verdicts depend on beyond the
    results cache: the store's code version, the rules (their repr) and the sources of
    the claims package and of :data:`JUDGED_SOURCES`.

    Parameters
    ----------
    rules : gearmodel.paper.claims.Rules, optional
        Default :data:`gearmodel.paper.claims.BOOK`.

    Returns
    -------
    str
    """
    root = Path(claims.__file__).resolve().parent.parent
    h = hashlib.sha256(store.code_version().encode())
    h.update(repr(claims.BOOK if rules is None else rules).encode())
    files = sorted((root / "claims").glob("*.py")) + [root / f for f in JUDGED_SOURCES]
    for f in files:
        if f.exists():
            h.update(f.name.encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def share(evidence):
    """Returns the fraction a rule judged, as its evidence states it: the first
    percentage of ``evidence`` over 100 (NaN if it states none).

    Parameters
    ----------
    evidence : str

    Returns
    -------
    float
    """
    m = _PERCENT.search(evidence)
    return float(m.group(1)) / 100 if m else float("nan")


def quantities(d):
    """Returns the judged quantities :data:`QUANTITIES` of a diagram on the paper's axis:
    the first and last chaotic frequency (:func:`gearmodel.paper.analysis.chaotic_band`)
    and the last frequency of the period-1 run the grid starts with (NaN where none).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram

    Returns
    -------
    numpy.ndarray, shape (3,)
    """
    lo, hi = analysis.chaotic_band(d.paper_omega, d.regimes)
    seg = analysis.segments(d.paper_omega, d.regimes)
    end1 = seg[0][1] if seg and seg[0][2] == "period-1" else float("nan")
    return np.array([lo, hi, end1])


def judge_variant(v, rules=None, quick=False):
    """Returns the verdicts of every claim under the variant ``v``: a dict with
    ``claims`` and ``verdicts`` (str arrays, one per claim; :data:`NOT_RUN` where the
    variant cannot apply to what the claim is judged on), ``shares`` (:func:`share` of
    each evidence), ``quantities`` (:func:`quantities` of the baseline) and ``omega_ref``.

    Parameters
    ----------
    v : gearmodel.paper.stability.design.Variant
    rules : gearmodel.paper.claims.Rules, optional
        Default :data:`gearmodel.paper.claims.BOOK`.
    quick : bool
        The book's reduced resolution.

    Returns
    -------
    dict
    """
    rules = claims.BOOK if rules is None else rules
    inputs = claims.Inputs(quick, variant=v)
    ids, verdicts, shares = [], [], []
    for cid in claims.CLAIMS:
        try:
            out = claims.judge_all(inputs, rules, ids=[cid])
        except NotRun:
            ids.append(cid)
            verdicts.append(NOT_RUN)
            shares.append(float("nan"))
            continue
        for vd in out:
            ids.append(vd.id)
            verdicts.append(vd.verdict)
            shares.append(share(vd.evidence))
    return dict(claims=np.array(ids), verdicts=np.array(verdicts),
                shares=np.array(shares), quantities=quantities(inputs.diagram("baseline")),
                omega_ref=np.array(float(inputs.ref)))


def _key(v, rules, quick):
    # through JSON, as the store keeps it (a tuple would never equal its stored list)
    return json.loads(json.dumps(dict(variant=dataclasses.asdict(v), quick=bool(quick),
                                      rules=rules_version(rules),
                                      judged=judged_version(rules))))


def _grid(v, quick):
    return v.settings(study.settings(quick)).omegas


def cached_variant(v, rules=None, quick=False):
    """Returns :func:`judge_variant` (same arguments), from the disk cache when this
    variant was judged with this code, these rules and these judges.

    Parameters
    ----------
    v : gearmodel.paper.stability.design.Variant
    rules : gearmodel.paper.claims.Rules, optional
    quick : bool

    Returns
    -------
    dict
    """
    rules = claims.BOOK if rules is None else rules
    p, om, key = GearParams.paper(), _grid(v, quick), _key(v, rules, quick)
    hit = store.lookup("stability_variant", p, om, key)
    if hit is not None:
        return {k: hit[k] for k in ("claims", "verdicts", "shares", "quantities", "omega_ref")}
    out = judge_variant(v, rules, quick)
    store.store("stability_variant", p, om, key, out)
    return out


def _split_blocks(v, quick):
    """The split step's blocks of the baseline under ``v``: (p, omegas, settings, h, x0)."""
    s = v.settings(study.settings(quick))
    p = study.case_params("baseline")
    h = study.step("baseline", s, p) / v.step
    om = s.omegas
    return [(p, om[i:i + split.BLOCK], s, h, v.x0) for i in range(0, om.size, split.BLOCK)]


def warm():
    """Compiles the kernels a variant runs (the sweeps' lanes, the split step's flow) on
    a worker before its first task.

    Returns
    -------
    None
    """
    from ... import api, orbits
    from ...dynamics.floquet import flow, switching_surfaces
    from ...model.gear import gear_jac, gear_rhs
    om = np.array([1.5, 2.0])
    for p in (GearParams.paper(), GearParams.paper(friction="coulomb")):
        api.bifurcation_and_lyapunov(p, om, 2, 2, 1, 2)
    p = GearParams.paper()
    flow(gear_rhs, gear_jac, np.zeros(10), p.pack(1.5), 0.0, 0.05, 2, p.bound,
         switching_surfaces(orbits.switching_surfaces(), 10))


def run(variants=None, rules=None, quick=False, scheduler=None, n_workers=None):
    """Returns the study: ``(names, verdicts, meta, extra)`` for ``variants`` (default the
    design and the control), each judged (or read from the cache) on the dask path.

    Parameters
    ----------
    variants : sequence of Variant, optional
        Default :data:`DESIGN`.
    rules : gearmodel.paper.claims.Rules, optional
        Default :data:`gearmodel.paper.claims.BOOK`.
    quick : bool
        The book's reduced resolution.
    scheduler : None, str or distributed.Client
        As for :func:`gearmodel.services.distributed.resolve`.
    n_workers : int, optional
        Workers of a "local" cluster, >= 1.

    Returns
    -------
    dict
        ``names``, ``claims``, ``verdicts`` (variants x claims), ``shares``,
        ``quantities`` (variants x :data:`QUANTITIES`), ``omega_ref`` and ``meta``.
    """
    rules = claims.BOOK if rules is None else rules
    variants = tuple(DESIGN if variants is None else variants)
    if n_workers is not None:
        checks.integer("n_workers", n_workers, 1)
    scheduler = distributed.resolve(scheduler)
    t0 = time.perf_counter()
    outs = [None] * len(variants)
    todo = []
    for i, v in enumerate(variants):
        hit = store.lookup("stability_variant", GearParams.paper(), _grid(v, quick),
                           _key(v, rules, quick))
        if hit is None:
            todo.append(i)
        else:
            outs[i] = hit

    def on_result(i, out):
        outs[i] = out
        if scheduler != "serial":
            store.store("stability_variant", GearParams.paper(), _grid(variants[i], quick),
                        _key(variants[i], rules, quick), out)

    # the split step's diagram block by block over the workers first (its variant's task
    # then reads the blocks from the cache)
    blocks = [b for i in todo if variants[i].scheme == "split"
              for b in _split_blocks(variants[i], quick)]
    blocks = [b for b in blocks if not split.stored(*b)]
    distributed.run(list(enumerate(blocks)), split.block, scheduler, lambda i, out: None,
                    warm=warm, n_workers=n_workers)
    distributed.run([(i, (variants[i], rules, quick)) for i in todo], cached_variant,
                    scheduler, on_result, warm=warm, n_workers=n_workers)
    ids = [str(c) for c in outs[0]["claims"]]
    for v, o in zip(variants, outs):
        if [str(c) for c in o["claims"]] != ids:
            raise RuntimeError(f"variant {v.name!r} judged other claims than the first")
    meta = dict(rules=rules_version(rules), code=store.code_version(),
                judged=judged_version(rules), quick=bool(quick),
                variants=[dataclasses.asdict(v) for v in variants],
                described=[v.describe() for v in variants],
                design=[v.name for v in DESIGN], split_blocks=len(blocks),
                quantities=list(QUANTITIES),
                grid_step=float(np.diff(study.settings(quick).omegas[:2])[0]),
                computed=len(todo), seconds=round(time.perf_counter() - t0, 1))
    return dict(names=np.array([v.name for v in variants]), claims=np.array(ids),
                verdicts=np.array([o["verdicts"] for o in outs]).astype(str),
                shares=np.array([o["shares"] for o in outs], dtype=float),
                quantities=np.array([o["quantities"] for o in outs], dtype=float),
                omega_ref=np.array([float(o["omega_ref"]) for o in outs]), meta=meta)


def write(result, path):
    """Writes a :func:`run` result to ``path`` (``.npz``, no pickles; meta as JSON).

    Parameters
    ----------
    result : dict
        As returned by :func:`run`.
    path : str or pathlib.Path

    Returns
    -------
    pathlib.Path
    """
    path = Path(path)
    arrays = {k: v for k, v in result.items() if k != "meta"}
    np.savez_compressed(path, meta=np.array(json.dumps(result["meta"])), **arrays)
    return path
