"""What the command line writes: the checked output path, the title that says what differs
from the paper's values, and the .npz or .csv (with its .json) and the PNG beside it."""

import json
from pathlib import Path

import numpy as np

from ..model.params import GearParams


def output(path, csv=True):
    """Returns the checked ``-o`` path: a .npz (or a .csv) in a folder that exists.

    Parameters
    ----------
    path : str
        The ``-o`` argument.
    csv : bool, optional
        Whether the command can write a .csv table (default True).

    Returns
    -------
    pathlib.Path
        The path; a ValueError (one line) names what is wrong with it.
    """
    out = Path(path)
    allowed = (".npz", ".csv") if csv else (".npz",)
    if out.suffix not in allowed:
        raise ValueError(f"--output must end in {' or '.join(allowed)}, got {path!r}")
    if not out.parent.exists():
        raise ValueError(f"--output folder {str(out.parent)!r} does not exist")
    return out


def changes(p, skip=()):
    """Returns what ``p`` changes from the paper's values, e.g. "k_w = 0.3 (paper: 0)".

    Parameters
    ----------
    p : GearParams
        The parameters of the run.
    skip : tuple of str, optional
        Fields left out (a map's own axis).

    Returns
    -------
    str
        The changes joined by ", ", or "the paper's values" when there are none.
    """
    ref = GearParams.paper().to_dict()
    diff = [f"{k} = {v:g} (paper: {ref[k]:g})" if isinstance(v, float) else
            f"{k} = {v} (paper: {ref[k]})" for k, v in p.to_dict().items()
            if v != ref[k] and k not in skip]
    return ", ".join(diff) if diff else "the paper's values"


def save(out, p, data, plot, table):
    """Writes ``data`` as .npz, or ``table`` as .csv with the metadata in a .json beside
    it, and the figure ``plot()`` draws as a PNG beside either; prints what it wrote.

    Parameters
    ----------
    out : pathlib.Path
        The checked output path (:func:`output`).
    p : GearParams
        The parameters, stored in the metadata as "params".
    data : dict
        The arrays and a "meta" dict (popped from it).
    plot : callable
        Returns the PNG's matplotlib figure, drawn in the book's style.
    table : tuple or None
        ``(header, columns)`` of the .csv; None for a command that writes .npz only.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..viz import plotting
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
