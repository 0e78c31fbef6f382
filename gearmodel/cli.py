"""Command line: ``python -m gearmodel`` (or ``gearmodel``).

    gearmodel bifurcation --w-min 1.0 --w-max 3.1 --n 400 --k_w 0.248 -o kw.npz
    gearmodel lyapunov --w-min 1.0 --w-max 3.1 --n 200 --friction coulomb -o le.npz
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
    p = _params(args)
    out = _output(args.output)
    if args.n < 1:
        raise ValueError(f"--n must be >= 1, got {args.n}")
    if not args.w_max > args.w_min > 0:
        raise ValueError(f"need 0 < --w-min < --w-max, got {args.w_min}, {args.w_max}")
    omegas = np.linspace(args.w_min, args.w_max, args.n)
    src = api if args.no_cache else cache
    if args.command == "bifurcation":
        b = src.bifurcation(p, omegas, args.n_transient, args.n_points, args.h_max,
                            args.seed)
        _save(out, p, dict(omega=b.omega, points=b.points, status=np.array(b.status),
                           meta=dict(settings=b.settings)),
              lambda ax: plotting.bifurcation(ax, b, p.omega_ref))
    else:
        c = src.lyapunov_curve(p, omegas, args.n_transient, args.n_periods, args.h_max,
                               args.seed)
        _save(out, p, dict(omega=c.omega, lam=c.lam, status=np.array(c.status),
                           meta=dict(settings=c.settings)),
              lambda ax: plotting.lyapunov(ax, c, p.omega_ref))
    return 0


if __name__ == "__main__":
    sys.exit(main())
