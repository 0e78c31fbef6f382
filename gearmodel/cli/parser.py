"""The command line's argument parser: the subcommands and their options, every model
parameter an option in both spellings (--k-w, --k_w), no abbreviations, and errors as one
line with a "did you mean" hint."""

import argparse
import difflib
import re
import sys
from dataclasses import fields

from ..model.params import GearParams, range_text

# the top-level --help: the commands, an example of each, and the conventions
DESCRIPTION = """\
Command line: ``gearmodel`` (in the project's venv: ``. .venv/bin/activate`` first, or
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
  stability    every claim under each numerical setting of the design (resumable)
                 gearmodel stability -o stability.npz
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
    from ..services.maps import MapSettings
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
    ap = _Parser(prog="gearmodel", description=DESCRIPTION,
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
    se.add_argument("--rules", choices=("V1", "V2"), default="V2",
                    help="the rules version the readings are judged under, with its axis "
                         "rule: V1 the grid cell with a fallback, V2 (the book's) the "
                         "located fold, else the reading's most favourable scale of the "
                         "band (default V2)")
    se.add_argument("-o", "--output", required=True,
                    help="output .npz (readings, verdict codes, axes, seed and code "
                         "version); a .png beside it")
    st = sub.add_parser("stability", help="every claim judged under each numerical setting "
                                          "(grid, transient, points, step, initial state); "
                                          "resumable")
    st.add_argument("--scheduler", default=None,
                    help="serial, local (a LocalCluster, the default) or a dask scheduler "
                         "address tcp://host:port; default $GEARMODEL_SCHEDULER or local")
    st.add_argument("--workers", type=int, default=None,
                    help="worker processes of a local cluster (default: one per core)")
    st.add_argument("-o", "--output", required=True,
                    help="output .npz (verdicts per setting and claim, rules and code "
                         "versions)")
    c = sub.add_parser("cache", help="the results cache")
    c.add_argument("action", choices=("path", "clear"))
    return _aliases(ap)
