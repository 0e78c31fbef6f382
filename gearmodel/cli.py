"""Command line: ``gearmodel`` (in the project's venv: ``. .venv/bin/activate`` first, or
``.venv/bin/gearmodel``), or ``python -m gearmodel``.

commands (``gearmodel COMMAND --help`` lists each one's options):
  bifurcation  bifurcation diagram of x10 (stroboscopic samples) over w_h*
                 gearmodel bifurcation --w-min 1.0 --w-max 3.1 --n 400 --k-w 0.248 -o kw.npz
  lyapunov     maximal Lyapunov exponent over w_h*
                 gearmodel lyapunov --n 200 --friction coulomb -o le.npz
  map          2-D regime and exponent map over w_h* and one parameter
                 gearmodel map --axis k-w --values 0:0.4:21 --n 106 -o kw_map.npz
  continue     the periodic orbits continued over w_h*, with their transitions
                 gearmodel continue --from 1.0 --to 3.1 -o branch.npz
  search       score readings of the paper against its claims (resumable)
                 gearmodel search --n 1024 --n-full 256 -o search.npz
  figure       one of the paper's figures 4-48, as the book computes it
                 gearmodel figure 13 --quick -o fig13.npz
  chapter      rerun one chapter of the book with other parameters
                 gearmodel chapter 02 -p k_w 0.3 --quick --html
  cache        the results cache: where it is, or empty it
                 gearmodel cache path

Every model parameter of GearParams is an option, spelt with hyphens (--k-w, --sigma-F;
the underscore spelling --k_w is accepted too); options are never abbreviated. Each
analysis writes an .npz with the data and the parameters (JSON), or a .csv (with a .json
beside it) when -o ends in .csv, and a PNG beside it whose title says what differs from
the paper's values. Bad input exits with status 2 and one line on stderr; Ctrl-C stops
within about a second with status 130 (a map keeps its finished rows in the cache, a search its finished readings).
"""

import argparse
import difflib
import json
import re
import sys
from dataclasses import fields
from pathlib import Path

import numpy as np

from .model.params import GearParams, range_text


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser that never abbreviates options and reports an error as one line
    (with a "did you mean" suggestion where one is close) and a pointer to ``--help``."""

    def __init__(self, *a, **kw):
        kw.setdefault("allow_abbrev", False)
        super().__init__(*a, **kw)

    def parse_known_args(self, args=None, namespace=None):
        # kept for error(): a missing required option is reported after a mistyped one
        self._argv = list(sys.argv[1:] if args is None else args)
        return super().parse_known_args(args, namespace)

    def _hint(self, word):
        """Returns " (did you mean --x?)" for the long option of this parser closest to
        ``word`` (its own spellings, not the underscore aliases), or ""."""
        return _did_you_mean(word, [o for a in self._actions for o in a.option_strings
                                    if o.startswith("--")])

    def _unknown_option(self):
        """Returns the first token of this parser's command line that looks like a long
        option but is none of its options (``--n-omgea`` for ``--n-omega``), or None."""
        known = self._option_string_actions
        for t in getattr(self, "_argv", ()):
            word = t.split("=")[0]
            if word.startswith("--") and len(word) > 2 and word not in known:
                return word
        return None

    def error(self, message):
        if message.startswith("the following arguments are required") and not any(
                isinstance(a, argparse._SubParsersAction) for a in self._actions):
            # argparse checks the required options before it hands back the unknown
            # ones: "--n-omgea 5" would be reported as a missing -o, not as the typo
            word = self._unknown_option()
            if word:
                message = f"unrecognized argument {word}{self._hint(word)}"
        m = re.search(r"invalid choice: '([^']*)' \(choose from (.*)\)", message)
        argv = getattr(self, "_argv", [])
        if m and message.startswith("argument command") and argv and \
                argv[0].startswith("-") and argv[0] not in self._option_string_actions:
            # "gearmodel --n 3 ...": argparse took the option's value for the command
            message = (f"{argv[0]} is an option of a command, not of {self.prog}: give "
                       f"the command first (e.g. {self.prog} bifurcation {argv[0]} ...)")
        elif m:
            options = re.findall(r"'([^']*)'", m.group(2))
            message += _did_you_mean(m.group(1), options)
        self.exit(2, f"{self.prog}: error: {message}; see '{self.prog} --help'\n")

    def parse_args(self, args=None, namespace=None):
        args, extra = self.parse_known_args(args, namespace)
        if extra:
            sub = self._subparser(args)
            bad = [t for t in extra if t.startswith("-")] or extra
            word = bad[0].split("=")[0]
            hint = sub._hint(word) if word.startswith("--") else ""
            sub.error(f"unrecognized argument{'s' if len(extra) > 1 else ''} "
                      f"{' '.join(extra)}{hint}")
        return args

    def _subparser(self, args):
        for a in self._actions:
            if isinstance(a, argparse._SubParsersAction):
                return a.choices.get(getattr(args, a.dest, None), self)
        return self


def _did_you_mean(word, options):
    """Returns " (did you mean X?)" for the option closest to ``word``, or ""."""
    norm = {o.replace("_", "-").lower(): o for o in options}
    close = difflib.get_close_matches(word.replace("_", "-").lower(), list(norm), n=1,
                                      cutoff=0.6)
    return f" (did you mean {norm[close[0]]}?)" if close else ""


def _spelling(name):
    """Returns the option of a parameter name: hyphens for underscores (--k-w, --sigma-F)."""
    return "--" + name.replace("_", "-")


def _aliases(parser):
    """Accepts the underscore spelling of every hyphenated long option of ``parser`` (and
    of its subcommands) as a hidden alias: --k_w for --k-w, --w_min for --w-min."""
    for a in list(parser._actions):
        if isinstance(a, argparse._SubParsersAction):
            for sub in a.choices.values():
                _aliases(sub)
        for o in list(a.option_strings):
            alias = "--" + o[2:].replace("-", "_")
            if o.startswith("--") and alias != o and alias not in parser._option_string_actions:
                parser._option_string_actions[alias] = a
    return parser


def _param_options(ap):
    g = ap.add_argument_group("model parameters (GearParams; the range in brackets)")
    for f in fields(GearParams):
        md = f.metadata
        rng = "" if md["kind"] == "choice" else f"; {range_text(md['range'])}"
        kw = dict(default=None, dest=f.name, metavar=f.name.upper() if md["kind"] != "choice"
                  else None, help=f"{md['meaning']} [default {f.default!r}{rng}]")
        if md["kind"] == "choice":
            kw["choices"] = md["allowed"]
        else:
            kw["type"] = float
        g.add_argument(_spelling(f.name), **kw)


def _sweep_options(ap, n_default):
    ap.add_argument("--w-min", type=float, default=1.0, help="first w_h* (default 1.0)")
    ap.add_argument("--w-max", type=float, default=3.1, help="last w_h* (default 3.1)")
    ap.add_argument("--n", type=int, default=n_default, help=f"frequencies ({n_default})")
    ap.add_argument("--h-max", type=float, default=0.05, help="largest RK4 step (0.05)")
    ap.add_argument("--seed", type=int, default=None, help="seed of the perturbations")
    ap.add_argument("-o", "--output", required=True,
                    help="output .npz, or .csv (columns in the README; a .json with the "
                         "parameters beside it); a .png beside either")
    ap.add_argument("--no-cache", action="store_true", help="do not use the results cache")
    ap.add_argument("--engine", choices=("direct", "ensemble", "auto"), default="auto",
                    help="auto (default) or ensemble (the same): lanes of frequencies, "
                         "on tabulated forcing for unperturbed mesh-synchronous models "
                         "with exact sampling, with the forcing evaluated per lane for "
                         "every other model (perturbed, nearest sampling, non-integer "
                         "teeth, --renorm-periods > 1); several times faster, equal to "
                         "direct to rounding; direct: one trajectory at a time, the "
                         "forcing evaluated every stage (the bitwise reference)")
    _param_options(ap)


def _threshold_option(ap):
    from .services.maps import MapSettings
    default = MapSettings.chaos_threshold
    ap.add_argument("--chaos-threshold", type=float, default=default,
                    help=f"exponent above which a non-periodic orbit is chaotic, drawn on "
                         f"the exponent plot (default {default:g}, the book's)")


def build_parser():
    """Returns the command line's argument parser (subcommands bifurcation, lyapunov, map,
    continue, search, figure, chapter and cache).

    Returns
    -------
    argparse.ArgumentParser
        A parser that never abbreviates options, reports errors as one line with a "did
        you mean" hint, and accepts the underscore spelling of every hyphenated option.
    """
    ap = _Parser(prog="gearmodel", description=__doc__,
                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("bifurcation", help="bifurcation diagram of x10 over w_h*")
    _sweep_options(b, 400)
    b.add_argument("--n-transient", type=int, default=2000, help="transient periods (2000)")
    b.add_argument("--n-points", type=int, default=64, help="section points (64)")
    ly = sub.add_parser("lyapunov", help="maximal Lyapunov exponent over w_h*")
    _sweep_options(ly, 200)
    _threshold_option(ly)
    ly.add_argument("--n-transient", type=int, default=1000, help="transient periods (1000)")
    ly.add_argument("--n-periods", type=int, default=1000, help="averaging periods (1000)")
    m = sub.add_parser("map", help="2-D regime and exponent map over w_h* and one parameter")
    _sweep_options(m, 106)
    _threshold_option(m)
    m.add_argument("--axis", required=True,
                   help="the second parameter: k-w (or k_w), mu0, bearing or any real model "
                        "parameter")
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
    co = sub.add_parser("continue", help="periodic orbits continued over w_h*: stability, "
                        "folds, period doublings, Neimark-Sacker and grazing points")
    co.add_argument("--from", dest="start", type=float, default=1.0,
                    help="first w_h* of the branch (default 1.0)")
    co.add_argument("--to", dest="end", type=float, default=3.1,
                    help="last w_h* (default 3.1; below --from continues downwards)")
    co.add_argument("--k", type=int, default=1, help="section period of the orbits (1)")
    co.add_argument("--h-max", type=float, default=0.05,
                    help="largest RK4 step at the lowest frequency (0.05)")
    co.add_argument("--forcing", choices=("mesh", "exact"), default="mesh",
                    help="the map continued: mesh (default; the first mesh period's) or "
                         "exact (the 30-mesh-period forcing period)")
    co.add_argument("--ds-max", type=float, default=0.1, help="largest arclength step (0.1)")
    co.add_argument("--max-points", type=int, default=2000,
                    help="most points on the branch (2000)")
    co.add_argument("-o", "--output", required=True,
                    help="output .npz (the branch, its events and the parameters as JSON); "
                         "a .png beside it")
    _param_options(co)
    f = sub.add_parser("figure", help="one of the paper's figures 4-48, recomputed with the "
                                      "book's parameters (.npz + PNG)")
    f.add_argument("number", type=int, help="the paper's figure number (4-48)")
    f.add_argument("-o", "--output", required=True, help="output .npz (a .png beside it)")
    f.add_argument("--quick", action="store_true",
                   help="the book's reduced resolution (minutes instead of tens of minutes)")
    ch = sub.add_parser("chapter", help="rerun one chapter of the book with other "
                                        "parameters (.ipynb, and an HTML page with --html)")
    ch.add_argument("name", help="the chapter: 02, 02_temperature or temperature")
    ch.add_argument("-p", "--parameter", nargs=2, action="append", default=[],
                    metavar=("NAME", "VALUE"),
                    help="a parameter of the chapter's parameters cell, e.g. -p k_w 0.3")
    ch.add_argument("--quick", action="store_true", help="the book's reduced resolution")
    ch.add_argument("--html", action="store_true",
                    help="also render the page with the book's theme and offline MathJax")
    ch.add_argument("-o", "--output", default=".",
                    help="output folder (default: the current one)")
    se = sub.add_parser("search", help="score readings of the paper (a Sobol design over its "
                                       "unknowns) against its claims; resumable")
    se.add_argument("--n", type=int, default=1024,
                    help="readings drawn, all judged on section 3.1's claims (1024)")
    se.add_argument("--n-full", type=int, default=256,
                    help="how many of them (the first) are also judged on sections 3.2 and "
                         "3.3 (256)")
    se.add_argument("--seed", type=int, default=None,
                    help="root seed of the design (default: the committed search's)")
    se.add_argument("--scheduler", default=None,
                    help="serial, local (a LocalCluster, the default) or a dask scheduler "
                         "address tcp://host:port; default $GEARMODEL_SCHEDULER or local")
    se.add_argument("--workers", type=int, default=None,
                    help="worker processes of a local cluster (default: one per core)")
    se.add_argument("-o", "--output", required=True,
                    help="output .npz (readings, verdict codes, axes, seed and code "
                         "version); a .png beside it")
    c = sub.add_parser("cache", help="the results cache")
    c.add_argument("action", choices=("path", "clear"))
    return _aliases(ap)


def _params(args):
    changes = {f.name: getattr(args, f.name) for f in fields(GearParams)
               if getattr(args, f.name, None) is not None}
    return GearParams.paper(**changes)


def _output(path, csv=True):
    out = Path(path)
    allowed = (".npz", ".csv") if csv else (".npz",)
    if out.suffix not in allowed:
        raise ValueError(f"--output must end in {' or '.join(allowed)}, got {path!r}")
    if not out.parent.exists():
        raise ValueError(f"--output folder {str(out.parent)!r} does not exist")
    return out


def _changes(p, skip=()):
    """Returns what ``p`` changes from the paper's values, e.g. "k_w = 0.3 (paper: 0)"
    (the fields in ``skip`` left out)."""
    ref = GearParams.paper().to_dict()
    diff = [f"{k} = {v:g} (paper: {ref[k]:g})" if isinstance(v, float) else
            f"{k} = {v} (paper: {ref[k]})" for k, v in p.to_dict().items()
            if v != ref[k] and k not in skip]
    return ", ".join(diff) if diff else "the paper's values"


def _save(out, p, data, plot, table):
    """Writes ``data`` (arrays and a "meta" dict) as .npz, or ``table`` (header, columns)
    as .csv with the metadata in a .json beside it, and the figure ``plot(fig)`` draws as
    a PNG beside either."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .viz import plotting
    meta = {"params": p.to_dict(), **data.pop("meta")}
    written = [out]
    if out.suffix == ".csv":
        import csv
        header, columns = table
        with open(out, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            w.writerows(zip(*[c.tolist() if hasattr(c, "tolist") else c for c in columns]))
        side = out.with_suffix(".json")
        side.write_text(json.dumps(dict(meta, columns=header), indent=1))
        written.append(side)
    else:
        np.savez(out, meta=np.array(json.dumps(meta)), **data)
    plotting.use()
    fig = plot()
    fig.savefig(out.with_suffix(".png"))
    plt.close(fig)
    written.append(out.with_suffix(".png"))
    print("wrote " + ", ".join(map(str, written)))


def bifurcation_figure(b, p, title):
    """Returns the PNG's figure of a Bifurcation ``b`` of parameters ``p``.

    Parameters
    ----------
    b : gearmodel.Bifurcation
        The diagram.
    p : GearParams
        Its parameters (``omega_ref`` gives the paper's axis).
    title : str
        The title (what was changed from the paper's values).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from .viz import plotting
    fig, ax = plt.subplots()
    plotting.bifurcation(ax, b, p.omega_ref, title=title)
    return fig


def lyapunov_figure(c, p, title, threshold):
    """Returns the PNG's figure of a LyapunovCurve ``c``, with the chaos threshold line.

    Parameters
    ----------
    c : gearmodel.LyapunovCurve
        The exponents.
    p : GearParams
        Their parameters.
    title : str
        The title.
    threshold : float
        The chaos threshold drawn as a dashed line.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from .viz import plotting
    fig, ax = plt.subplots()
    plotting.lyapunov(ax, c, p.omega_ref, title=title, threshold=threshold)
    return fig


def map_figure(m, p, axis, title):
    """Returns the PNG's figure of a RegimeMap ``m``: (a) the regimes, (b) the exponents.

    Parameters
    ----------
    m : gearmodel.services.maps.RegimeMap
        The map.
    p : GearParams
        Its base parameters.
    axis : str
        The map's second parameter (the y label).
    title : str
        The title of panel (a).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from .viz import plotting
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 7.4))
    plotting.regime_map(a, m, p.omega_ref, axis, title=f"(a) regime; {title}")
    mesh = plotting.exponent_map(b, m, p.omega_ref, axis,
                                 title="(b) maximal Lyapunov exponent (black: diverged)")
    fig.colorbar(mesh, ax=b, label=r"$\lambda_{max}$")
    return fig


def _available_memory():
    """Returns the bytes of memory available to a new allocation (None if unknown)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        import os
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def _check_memory(args, p, n_values=1):
    """Raises MemoryError (one line) when the run would need more memory than is
    available: the estimate counts the samples (and their plot copies) and the
    per-frequency arrays of the sweep kernels."""
    from .model import layout
    n = args.n
    per_freq = (layout.NP + 32) * 8 + 200       # parameter row, states, schedule, status
    if args.command == "lyapunov":
        need, what = n * per_freq, f"{n} frequencies"
    else:
        # the samples (10 states) plus about 4 floats of each in the plot and the row
        row = n * args.n_points * 14 * 8 + n * per_freq
        workers = 1
        if args.command == "map" and args.scheduler != "serial":
            import os
            workers = args.workers or max(1, os.cpu_count() or 1)
        need = row * workers + n_values * n * 11 * 2
        what = f"{n} frequencies x {args.n_points} section points" + \
            (f" on {workers} workers" if workers > 1 else "")
    if p.perturbed:
        need += 200e6                            # the noise buffer of a perturbed sweep
    avail = _available_memory()
    if avail is not None and need > avail:
        raise MemoryError(f"--n {n} needs about {need / 1e9:,.1f} GB of memory ({what}), "
                          f"more than the {avail / 1e9:,.1f} GB available; lower --n"
                          f"{'' if args.command == 'lyapunov' else ' or --n-points'}")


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
    """Runs the command line ``argv`` (default ``sys.argv[1:]``).

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name.

    Returns
    -------
    int
        The exit status: 0 done, 2 bad input (one line on stderr), 130 interrupted.
    """
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        _catch_sigint()
        return _dispatch(args)
    except KeyboardInterrupt as exc:
        print(f"gearmodel: interrupted{_interrupted(exc, args.command)}", file=sys.stderr)
        return 130
    except (ValueError, TypeError, OSError, MemoryError) as exc:
        print(f"gearmodel: error: {exc}", file=sys.stderr)
        return 2


def _catch_sigint():
    """Installs a SIGINT handler: during a sweep it asks the sweep to stop at the end of
    its block (``api.STOP``; a KeyboardInterrupt raised there could land in a finalizer,
    where Python ignores it and the sweep would run to the end), otherwise it raises
    KeyboardInterrupt."""
    import signal

    from . import api

    def handler(signum, frame):
        api.STOP.set()
        if not api.sweeping():
            raise KeyboardInterrupt
    try:
        signal.signal(signal.SIGINT, handler)
    except ValueError:          # not the main thread: keep Python's default
        pass


def _interrupted(exc, command):
    """Returns what an interruption kept, for its one line."""
    done, total = getattr(exc, "done", None), getattr(exc, "total", None)
    if done is None:
        return "; nothing written" if command in ("bifurcation", "lyapunov",
                                                  "continue", "search") else ""
    unit = getattr(exc, "unit", "map rows")
    if getattr(exc, "cached", False):
        return (f"; {done} of {total} {unit} finished and are in the cache (rerun the "
                f"same command to resume from them)")
    return f"; {done} of {total} map rows had finished; nothing written (--no-cache)"


def _dispatch(args):
    from . import api
    from .services import cache
    if args.command == "cache":
        if args.action == "path":
            print(cache.directory())
        else:
            print(f"removed {cache.clear()} files from {cache.directory()}")
        return 0
    if args.command == "figure":
        return _figure(args)
    if args.command == "chapter":
        return _chapter(args)
    if args.command == "continue":
        return _continue(args)
    if args.command == "search":
        return _search(args)
    p = _params(args)
    out = _output(args.output)
    if args.n < 1:
        raise ValueError(f"--n must be >= 1, got {args.n}")
    if not args.w_max > args.w_min > 0:
        raise ValueError(f"need 0 < --w-min < --w-max, got {args.w_min}, {args.w_max}")
    _check_memory(args, p, _values(args.values).size if args.command == "map" else 1)
    omegas = np.linspace(args.w_min, args.w_max, args.n)
    src = api if args.no_cache else cache
    if args.command == "map":
        return _map(args, p, omegas, out)
    title = f"{args.command}, {_changes(p)}"
    if args.command == "bifurcation":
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
        _save(out, p, dict(omega=b.omega, points=b.points, status=np.array(b.status),
                           meta=dict(settings=b.settings)),
              lambda: bifurcation_figure(b, p, title), (header, cols))
    else:
        with api.progress_bars():
            c = src.lyapunov_curve(p, omegas, args.n_transient, args.n_periods,
                                   h_max=args.h_max, seed=args.seed, engine=args.engine)
        _save(out, p, dict(omega=c.omega, lam=c.lam, status=np.array(c.status),
                           meta=dict(settings=c.settings)),
              lambda: lyapunov_figure(c, p, title, args.chaos_threshold),
              (["omega_h", "w_paper", "lambda_max", "status"],
               [c.omega, c.omega * p.omega_ref, c.lam, c.status]))
    return 0


def _figure(args):
    import matplotlib
    matplotlib.use("Agg")

    from .paper import figures
    out = _output(args.output, csv=False)
    fig, data = figures.make(args.number, args.quick)
    meta = data.pop("meta")
    np.savez(out, meta=np.array(json.dumps(meta)), **data)
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out} and {out.with_suffix('.png')}")
    return 0


def _map(args, p, omegas, out):
    from .services import maps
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
    title = f"over w and {axis}; other parameters: {_changes(p, varied)}"
    nv, nw = m.code.shape
    table = (["axis", "value", "omega_h", "w_paper", "regime", "period", "lambda_max"],
             [[axis] * (nv * nw), np.repeat(m.values, nw), np.tile(m.omega, nv),
              np.tile(m.omega * p.omega_ref, nv), [m.labels[c] for c in m.code.ravel()],
              m.period.ravel(), m.lam.ravel()])
    _save(out, p, dict(data, meta=meta), lambda: map_figure(m, p, axis, title), table)
    print(", ".join(f"{k} {v}" for k, v in m.counts().items() if v))
    return 0


def _search(args):
    import matplotlib
    matplotlib.use("Agg")

    from .paper import readings as search
    from .paper.readings import figures as search_figures, report as search_report
    out = _output(args.output, csv=False)
    for name, value, low in (("--n", args.n, 1), ("--n-full", args.n_full, 0),
                             ("--seed", args.seed, 0), ("--workers", args.workers, 1)):
        if value is not None and value < low:
            raise ValueError(f"{name} must be >= {low}, got {value}")
    if args.n_full > args.n:
        raise ValueError(f"--n-full must be <= --n = {args.n}, got {args.n_full}")
    res = search.run(args.n, args.n_full, args.seed, scheduler=args.scheduler,
                     n_workers=args.workers)
    res.save(out)
    fig = search_figures.histogram(res)
    fig.savefig(out.with_suffix(".png"))
    m = res.meta
    print(f"wrote {out} and {out.with_suffix('.png')}: {len(res.readings)} readings "
          f"({m['readings_cached']} from the cache) in {m['seconds']:g} s")
    print(search_report.summary(res))
    return 0


def _continue(args):
    from . import orbits
    from .paper import scenario
    p = _params(args)
    out = _output(args.output, csv=False)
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
                             forcing=args.forcing, ds_max=args.ds_max,
                             ds=min(0.01, args.ds_max), max_points=args.max_points)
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
    title = f"continue, period-{br.k}, {_changes(p)}"
    _save(out, p, data, lambda: scenario.branch_figure(br, p, title), None)
    print(f"{br.values.size} points, {br.status}; " + (", ".join(
        f"{e['kind']} at w_h* = {e['omega_h']:.6f} (paper {e['w_paper']:.1f})"
        for e in events) or "no transitions"))
    return 0


def _chapter(args):
    import papermill

    from .paper import chapters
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


if __name__ == "__main__":
    sys.exit(main())
