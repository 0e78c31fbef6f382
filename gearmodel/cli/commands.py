"""The commands of the command line, one function each: ``run_<command>(args)`` checks the
parsed arguments, computes, writes and returns the exit status. :data:`COMMANDS` maps each
command's name to its function; the dispatcher reads nothing else."""

import json
import sys
from dataclasses import fields

import numpy as np

from ..model.params import GearParams
from ..viz import sweeps
from .memory import check_memory
from .outputs import changes, output, save


def _params(args):
    given = {f.name: getattr(args, f.name) for f in fields(GearParams)
             if getattr(args, f.name, None) is not None}
    return GearParams.paper(**given)


def _values(text):
    """Returns the --values grid: "start:stop:count" or "a,b,c"."""
    try:
        if ":" in text:
            a, b, n = text.split(":")
            if int(n) < 1:
                raise ValueError
            return np.linspace(float(a), float(b), int(n))
        return np.array([float(x) for x in text.split(",")])
    except ValueError:
        raise ValueError(f"--values must be start:stop:count or a comma list of numbers, "
                         f"got {text!r}") from None


def _sweep(args):
    """Returns ``(p, out, omegas)`` of a bifurcation, lyapunov or map command once its
    parameters, output, frequencies and memory need are checked (in that order)."""
    p = _params(args)
    out = output(args.output)
    if args.n < 1:
        raise ValueError(f"--n must be >= 1, got {args.n}")
    if not args.w_max > args.w_min > 0:
        raise ValueError(f"need 0 < --w-min < --w-max, got {args.w_min}, {args.w_max}")
    check_memory(args, p, _values(args.values).size if args.command == "map" else 1)
    return p, out, np.linspace(args.w_min, args.w_max, args.n)


def _source(args):
    """Returns what computes a sweep: the results cache, or the api with --no-cache."""
    from .. import api
    from ..services import cache
    return api if args.no_cache else cache


def run_bifurcation(args):
    """Runs ``gearmodel bifurcation``: the diagram over w_h*, as .npz or .csv and a PNG.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    from .. import api
    p, out, omegas = _sweep(args)
    src = _source(args)
    title = f"{args.command}, {changes(p)}"
    with api.progress_bars():
        b = src.bifurcation(p, omegas, args.n_transient, args.n_points,
                            h_max=args.h_max, seed=args.seed, engine=args.engine)
    n, k = b.points.shape[:2]
    cols = [np.repeat(b.omega, k), np.repeat(b.omega * p.omega_ref, k),
            np.tile(np.arange(args.n_transient, args.n_transient + k), n)]
    cols += [b.points[:, :, i].ravel() for i in range(10)]
    cols.append(np.repeat(np.array(b.status), k))
    header = ["omega_h", "w_paper", "period_k"] + [f"x{i}" for i in range(1, 11)] + \
        ["status"]
    save(out, p, dict(omega=b.omega, points=b.points, status=np.array(b.status),
                      meta=dict(settings=b.settings)),
         lambda: sweeps.bifurcation_figure(b, p, title), (header, cols))
    return 0


def run_lyapunov(args):
    """Runs ``gearmodel lyapunov``: the maximal exponent over w_h*, as .npz or .csv and a
    PNG with the chaos threshold.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    from .. import api
    p, out, omegas = _sweep(args)
    src = _source(args)
    title = f"{args.command}, {changes(p)}"
    with api.progress_bars():
        c = src.lyapunov_curve(p, omegas, args.n_transient, args.n_periods,
                               h_max=args.h_max, seed=args.seed, engine=args.engine)
    save(out, p, dict(omega=c.omega, lam=c.lam, lam_err=c.err, status=np.array(c.status),
                      meta=dict(settings=c.settings)),
         lambda: sweeps.lyapunov_figure(c, p, title, args.chaos_threshold),
         (["omega_h", "w_paper", "lambda_max", "lambda_err", "status"],
          [c.omega, c.omega * p.omega_ref, c.lam, c.err, c.status]))
    return 0


def run_map(args):
    """Runs ``gearmodel map``: regimes and exponents over w_h* and one parameter, as .npz
    or .csv and a PNG; the finished rows are cached (a rerun resumes from them).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    from ..services import maps
    p, out, omegas = _sweep(args)
    axis = args.axis.replace("-", "_")
    s = maps.MapSettings(args.n_transient, args.n_points, args.lyap_transient,
                         args.lyap_periods, args.h_max, args.chaos_threshold, seed=args.seed,
                         engine=args.engine)
    values = _values(args.values)
    m = maps.regime_map(p, axis, values, omegas, s, scheduler=args.scheduler,
                        use_cache=not args.no_cache, n_workers=args.workers)
    if m.rows_cached:
        print(f"{m.rows_cached} of {m.values.size} rows came from the cache")
    data = m.arrays()
    meta = json.loads(str(data.pop("meta")))
    meta.pop("params")
    varied = ("eta_px", "eta_py", "eta_gx", "eta_gy") if axis == "bearing" else (axis,)
    title = f"over w and {axis}; other parameters: {changes(p, varied)}"
    nv, nw = m.code.shape
    table = (["axis", "value", "omega_h", "w_paper", "regime", "period", "lambda_max",
              "lambda_err"],
             [[axis] * (nv * nw), np.repeat(m.values, nw), np.tile(m.omega, nv),
              np.tile(m.omega * p.omega_ref, nv), [m.labels[c] for c in m.code.ravel()],
              m.period.ravel(), m.lam.ravel(), m.lam_err.ravel()])
    save(out, p, dict(data, meta=meta), lambda: sweeps.map_figure(m, p, axis, title), table)
    print(", ".join(f"{k} {v}" for k, v in m.counts().items() if v))
    return 0


def run_continue(args):
    """Runs ``gearmodel continue``: a branch of periodic orbits over w_h* with its
    transitions, as .npz and a PNG; prints the transitions.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    from .. import orbits
    from ..viz import scenario
    p = _params(args)
    out = output(args.output, csv=False)
    if not (args.start > 0 and args.end > 0) or args.start == args.end:
        raise ValueError(f"need --from and --to > 0 and different, got {args.start}, "
                         f"{args.end}")
    if args.k < 1:
        raise ValueError(f"--k must be >= 1, got {args.k}")
    if args.max_points < 2:
        raise ValueError(f"--max-points must be >= 2, got {args.max_points}")
    if not args.ds_max > 0:
        raise ValueError(f"--ds-max must be > 0, got {args.ds_max}")
    br = orbits.continuation(p, args.start, args.end, k=args.k, h_max=args.h_max,
                             forcing=args.forcing,
                             settings=orbits.BRANCH_SETTINGS.replace(
                                 ds=min(0.01, args.ds_max), ds_max=args.ds_max,
                                 max_points=args.max_points))
    ev = br.events
    events = [dict(kind=e.kind, omega_h=e.value, w_paper=e.value * p.omega_ref,
                   clearance=e.clearance, surface=e.surface_name, extreme=e.extreme,
                   residual=e.residual) for e in ev]
    meta = dict(settings=dict(start=args.start, end=args.end, k=args.k, h_max=args.h_max,
                              forcing=args.forcing, ds_max=args.ds_max,
                              max_points=args.max_points),
                status=br.status, periods=br.periods, n_steps=br.n_steps, events=events)
    data = dict(values=br.values, x=br.x, multipliers=br.multipliers,
                multipliers_per_mesh_period=br.multipliers_per_mesh_period,
                stable=np.asarray(br.stable, dtype=bool), extremes=br.extremes,
                event_kind=np.array([e.kind for e in ev], dtype=str),
                event_value=np.array([e.value for e in ev], dtype=float),
                event_x=np.array([e.x for e in ev], dtype=float).reshape(len(ev), 10),
                event_multipliers=np.array([e.multipliers for e in ev],
                                           dtype=complex).reshape(len(ev), -1),
                meta=meta)
    title = f"continue, period-{br.k}, {changes(p)}"
    save(out, p, data, lambda: scenario.branch_figure(br, p, title), None)
    print(f"{br.values.size} points, {br.status}; " + (", ".join(
        f"{e['kind']} at w_h* = {e['omega_h']:.6f} (paper {e['w_paper']:.1f})"
        for e in events) or "no transitions"))
    return 0


def run_search(args):
    """Runs ``gearmodel search``: readings of the paper scored against its claims
    (resumable from the cache), as .npz and a histogram PNG; prints the summary.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    import matplotlib
    matplotlib.use("Agg")

    from ..paper import readings
    out = output(args.output, csv=False)
    for name, value, low in (("--n", args.n, 1), ("--n-full", args.n_full, 0),
                             ("--seed", args.seed, 0), ("--workers", args.workers, 1)):
        if value is not None and value < low:
            raise ValueError(f"{name} must be >= {low}, got {value}")
    if args.n_full > args.n:
        raise ValueError(f"--n-full must be <= --n = {args.n}, got {args.n_full}")
    res = readings.run(args.n, args.n_full, args.seed, scheduler=args.scheduler,
                       n_workers=args.workers, rules=getattr(args, "rules", None) or "V2")
    res.save(out)
    fig = readings.figures.histogram(res)
    fig.savefig(out.with_suffix(".png"))
    m = res.meta
    print(f"wrote {out} and {out.with_suffix('.png')}: {len(res.readings)} readings "
          f"({m['readings_cached']} from the cache) in {m['seconds']:g} s")
    print(readings.axis_line(res))
    print(readings.summary(res))
    return 0


def run_figure(args):
    """Runs ``gearmodel figure``: one of the paper's figures as the book computes it, as
    .npz and a PNG.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    import matplotlib
    matplotlib.use("Agg")

    from ..paper import figures
    out = output(args.output, csv=False)
    fig, data = figures.make(args.number, args.quick)
    meta = data.pop("meta")
    np.savez(out, meta=np.array(json.dumps(meta)), **data)
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out} and {out.with_suffix('.png')}")
    return 0


def run_chapter(args):
    """Runs ``gearmodel chapter``: one chapter of the book with other parameters, as
    .ipynb (and an HTML page with --html).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status: 0 written, 2 a parameter the chapter rejects, 1 a failed run.
    """
    import papermill

    from ..paper import chapters
    try:
        nb, page = chapters.run(args.name, args.parameter, quick=args.quick, html=args.html,
                                out_dir=args.output)
    except papermill.PapermillExecutionError as exc:
        # a parameter the checks let through but the chapter rejects is still the user's
        print(f"gearmodel: error: chapter {chapters.resolve(args.name)} failed: "
              f"{chapters.failure(exc)}", file=sys.stderr)
        return 2 if exc.ename == "ParameterError" else 1
    except RuntimeError as exc:
        print(f"gearmodel: error: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {nb}" + (f" and {page}" if page else ""))
    return 0


def run_cache(args):
    """Runs ``gearmodel cache``: prints the results cache's folder, or empties it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``action`` path or clear).

    Returns
    -------
    int
        The exit status, 0.
    """
    from ..services import cache
    if args.action == "path":
        print(cache.directory())
    else:
        print(f"removed {cache.clear()} files from {cache.directory()}")
    return 0


def run_stability(args):
    """Runs ``gearmodel stability``: every claim judged under every numerical setting of
    the stability design (resumable from the cache), written as .npz; prints each
    claim's agreement.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        The exit status, 0.
    """
    from ..paper import stability
    from ..paper.stability import compute
    out = output(args.output, csv=False)
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be >= 1, got {args.workers}")
    res = compute.run(scheduler=args.scheduler, n_workers=args.workers)
    compute.write(res, out)
    m = res["meta"]
    print(f"wrote {out}: {len(res['names'])} settings x {len(res['claims'])} claims "
          f"({m['computed']} settings judged, the others from the cache) in "
          f"{m['seconds']:g} s; rules {m['rules']}")
    for cid, st in stability.table(out).items():
        print(f"{cid:4s} {st.book:26s} {st.text()}" + (
            f"; flipped by {', '.join(st.flips)}" if st.flips else ""))
    return 0


COMMANDS = {"bifurcation": run_bifurcation, "lyapunov": run_lyapunov, "map": run_map,
            "continue": run_continue, "search": run_search, "stability": run_stability, "figure": run_figure,
            "chapter": run_chapter, "cache": run_cache}
