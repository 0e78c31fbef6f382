"""Command line: ``python -m gearmodel`` (or ``gearmodel``).

    gearmodel bifurcation --w-min 1.0 --w-max 3.1 --n 400 --k_w 0.248 -o kw.npz
    gearmodel lyapunov --w-min 1.0 --w-max 3.1 --n 200 --friction coulomb -o le.npz
    gearmodel map --axis k_w --values 0:0.4:21 --n 106 -o kw_map.npz [--scheduler tcp://h:8786]
    gearmodel figure 13 -o fig13.npz [--quick]
    gearmodel cache path | clear

Every model parameter of :class:`GearParams` is an option (``--help`` lists them with their
defaults and meaning). Each analysis writes an ``.npz`` with the data and the parameters
(JSON) and a PNG beside it. Bad input exits with status 2 and one line on stderr.
"""

import argparse
import json
import sys
from dataclasses import fields
from pathlib import Path

import numpy as np

from .params import GearParams


def _param_options(ap):
    g = ap.add_argument_group("model parameters (GearParams)")
    for f in fields(GearParams):
        md = f.metadata
        kw = dict(default=None, help=f"{md['meaning']} [default {f.default!r}]")
        if md["kind"] == "choice":
            kw["choices"] = md["allowed"]
        else:
            kw["type"] = float
        g.add_argument(f"--{f.name}", **kw)


def _sweep_options(ap, n_default):
    ap.add_argument("--w-min", type=float, default=1.0, help="first w_h* (default 1.0)")
    ap.add_argument("--w-max", type=float, default=3.1, help="last w_h* (default 3.1)")
    ap.add_argument("--n", type=int, default=n_default, help=f"frequencies ({n_default})")
    ap.add_argument("--h-max", type=float, default=0.05, help="largest RK4 step (0.05)")
    ap.add_argument("--seed", type=int, default=None, help="seed of the perturbations")
    ap.add_argument("-o", "--output", required=True, help="output .npz (a .png beside it)")
    ap.add_argument("--no-cache", action="store_true", help="do not use the results cache")
    ap.add_argument("--engine", choices=("direct", "ensemble", "auto"), default="direct",
                    help="direct: forcing evaluated every stage (any model, default); "
                         "ensemble: lanes of frequencies on tabulated forcing (unperturbed, "
                         "mesh-synchronous models; several times faster); auto: ensemble "
                         "when the model allows it")
    _param_options(ap)


def build_parser():
    ap = argparse.ArgumentParser(prog="gearmodel", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("bifurcation", help="bifurcation diagram of x10 over w_h*")
    _sweep_options(b, 400)
    b.add_argument("--n-transient", type=int, default=2000, help="transient periods (2000)")
    b.add_argument("--n-points", type=int, default=64, help="section points (64)")
    ly = sub.add_parser("lyapunov", help="maximal Lyapunov exponent over w_h*")
    _sweep_options(ly, 200)
    ly.add_argument("--n-transient", type=int, default=1000, help="transient periods (1000)")
    ly.add_argument("--n-periods", type=int, default=1000, help="averaging periods (1000)")
    m = sub.add_parser("map", help="2-D regime and exponent map over w_h* and one parameter")
    _sweep_options(m, 106)
    m.add_argument("--axis", required=True,
                   help="the second parameter: k_w, mu0, bearing or any real model parameter")
    m.add_argument("--values", required=True,
                   help="its values: start:stop:count (evenly spaced) or a,b,c")
    m.add_argument("--n-transient", type=int, default=1000, help="transient periods (1000)")
    m.add_argument("--n-points", type=int, default=48, help="section points (48)")
    m.add_argument("--lyap-transient", type=int, default=500,
                   help="exponent transient periods (500)")
    m.add_argument("--lyap-periods", type=int, default=600,
                   help="exponent averaging periods (600)")
    m.add_argument("--scheduler", default=None,
                   help="serial, local (a LocalCluster, the default) or a dask scheduler "
                        "address tcp://host:port; default $GEARMODEL_SCHEDULER or local")
    m.add_argument("--workers", type=int, default=None,
                   help="worker processes of a local cluster (default: one per core)")
    f = sub.add_parser("figure", help="one of the paper's figures 4-48, recomputed with the "
                                      "book's parameters (.npz + PNG)")
    f.add_argument("number", type=int, help="the paper's figure number (4-48)")
    f.add_argument("-o", "--output", required=True, help="output .npz (a .png beside it)")
    f.add_argument("--quick", action="store_true",
                   help="the book's reduced resolution (minutes instead of tens of minutes)")
    c = sub.add_parser("cache", help="the results cache")
    c.add_argument("action", choices=("path", "clear"))
    return ap


def _params(args):
    changes = {f.name: getattr(args, f.name) for f in fields(GearParams)
               if getattr(args, f.name, None) is not None}
    return GearParams.paper(**changes)


def _output(path):
    out = Path(path)
    if out.suffix != ".npz":
        raise ValueError(f"--output must end in .npz, got {path!r}")
    if not out.parent.exists():
        raise ValueError(f"--output folder {str(out.parent)!r} does not exist")
    return out


def _save(out, p, data, plot):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import plotting
    meta = json.dumps({"params": p.to_dict(), **data.pop("meta")})
    np.savez(out, meta=np.array(meta), **data)
    plotting.use()
    fig, ax = plt.subplots()
    plot(ax)
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out} and {out.with_suffix('.png')}")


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


def main(argv=None):
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        return _dispatch(args)
    except (ValueError, TypeError, OSError) as exc:
        print(f"gearmodel: error: {exc}", file=sys.stderr)
        return 2


def _dispatch(args):
    from . import api, cache, plotting
    if args.command == "cache":
        if args.action == "path":
            print(cache.directory())
        else:
            print(f"removed {cache.clear()} files from {cache.directory()}")
        return 0
    if args.command == "figure":
        return _figure(args)
    p = _params(args)
    out = _output(args.output)
    if args.n < 1:
        raise ValueError(f"--n must be >= 1, got {args.n}")
    if not args.w_max > args.w_min > 0:
        raise ValueError(f"need 0 < --w-min < --w-max, got {args.w_min}, {args.w_max}")
    omegas = np.linspace(args.w_min, args.w_max, args.n)
    src = api if args.no_cache else cache
    if args.command == "map":
        return _map(args, p, omegas, out)
    if args.command == "bifurcation":
        b = src.bifurcation(p, omegas, args.n_transient, args.n_points, args.h_max,
                            args.seed, engine=args.engine)
        _save(out, p, dict(omega=b.omega, points=b.points, status=np.array(b.status),
                           meta=dict(settings=b.settings)),
              lambda ax: plotting.bifurcation(ax, b, p.omega_ref))
    else:
        c = src.lyapunov_curve(p, omegas, args.n_transient, args.n_periods, args.h_max,
                               args.seed, engine=args.engine)
        _save(out, p, dict(omega=c.omega, lam=c.lam, status=np.array(c.status),
                           meta=dict(settings=c.settings)),
              lambda ax: plotting.lyapunov(ax, c, p.omega_ref))
    return 0


def _figure(args):
    import matplotlib
    matplotlib.use("Agg")

    from . import figures
    out = _output(args.output)
    fig, data = figures.make(args.number, args.quick)
    meta = data.pop("meta")
    np.savez(out, meta=np.array(json.dumps(meta)), **data)
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out} and {out.with_suffix('.png')}")
    return 0


def _map(args, p, omegas, out):
    from . import maps, plotting
    s = maps.MapSettings(args.n_transient, args.n_points, args.lyap_transient,
                         args.lyap_periods, args.h_max, seed=args.seed, engine=args.engine)
    m = maps.regime_map(p, args.axis, _values(args.values), omegas, s,
                        scheduler=args.scheduler, use_cache=not args.no_cache,
                        n_workers=args.workers)
    data = m.arrays()
    meta = json.loads(str(data.pop("meta")))
    meta.pop("params")

    def plot(ax):
        plotting.regime_map(ax, m, p.omega_ref, args.axis,
                            title=f"regime over w and {args.axis}")
    _save(out, p, dict(data, meta=meta), plot)
    print(", ".join(f"{k} {v}" for k, v in m.counts().items() if v))
    return 0


if __name__ == "__main__":
    sys.exit(main())
