"""The memory check of a sweep: the memory available to a new allocation, and the
refusal (one line) of a run that would need more, before it starts."""

import os


def available_memory():
    """Returns the bytes of memory available to a new allocation.

    Returns
    -------
    int or None
        MemAvailable of /proc/meminfo, else the available physical pages; None if unknown.
    """
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def check_memory(args, p, n_values=1):
    """Raises MemoryError (one line) when the run would need more memory than is
    available: the estimate counts the samples (and their plot copies) and the
    per-frequency arrays of the sweep kernels.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line of a bifurcation, lyapunov or map command.
    p : GearParams
        The run's parameters (a perturbed model needs a noise buffer).
    n_values : int, optional
        The number of values of a map's second axis (default 1).
    """
    from ..model import layout
    n = args.n
    per_freq = (layout.NP + 32) * 8 + 200       # parameter row, states, schedule, status
    if args.command == "lyapunov":
        need, what = n * per_freq, f"{n} frequencies"
    else:
        # the samples (10 states) plus about 4 floats of each in the plot and the row
        row = n * args.n_points * 14 * 8 + n * per_freq
        workers = 1
        if args.command == "map" and args.scheduler != "serial":
            workers = args.workers or max(1, os.cpu_count() or 1)
        need = row * workers + n_values * n * 11 * 2
        what = f"{n} frequencies x {args.n_points} section points" + \
            (f" on {workers} workers" if workers > 1 else "")
    if p.perturbed:
        need += 200e6                            # the noise buffer of a perturbed sweep
    avail = available_memory()
    if avail is not None and need > avail:
        raise MemoryError(f"--n {n} needs about {need / 1e9:,.1f} GB of memory ({what}), "
                          f"more than the {avail / 1e9:,.1f} GB available; lower --n"
                          f"{'' if args.command == 'lyapunov' else ' or --n-points'}")
