"""Running a command line: parse it, run its command, and turn what stops it into an exit
status with one line on stderr (2 for bad input, 130 for Ctrl-C, saying what was kept)."""

import sys

from .commands import COMMANDS
from .parser import build_parser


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
        return COMMANDS[args.command](args)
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

    from .. import api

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
