"""Chapter 6's texts: the sentences it opens with, computed from its diagrams, and the
header of its divergence table."""

#: the columns of the divergence table ("|" escaped: the cells are those of a pipe table)
DIVERGENCE_HEADER = ("case", "frequencies", "diverged", "largest \\|x_i\\| at the section")


def opening(exact_regime, n_near, shares, short_transient, rows):
    """Returns the sentences chapter 6 opens with: what nearest-step sampling and a short
    transient do to the baseline diagram, and which diagrams diverge.

    Parameters
    ----------
    exact_regime : object
        The regime of the demonstration orbit sampled exactly (written with ``str``).
    n_near : int
        Its number of distinct section points under nearest-step sampling.
    shares : sequence of float
        The period-1 share of the baseline diagram with exact sampling, with nearest-step
        sampling and with the short transient, each in [0, 1].
    short_transient : int
        The short transient, in mesh periods.
    rows : sequence of (str, int, int, str)
        The divergence table (case, frequencies, diverged, largest state).

    Returns
    -------
    str
        Three sentences.
    """
    exact, near, short = (100 * s for s in shares)
    diverged = [f"{case} diverges at {n} of its {total} frequencies"
                for case, total, n, _ in rows if n]
    third = (f"None of the {len(rows)} diagrams diverges at any frequency." if not diverged
             else f"Of the {len(rows)} diagrams only " + "; ".join(diverged) + ".")
    return (f"Sampling at the nearest step of a fixed $h = 0.05$ turns one {exact_regime} "
            f"orbit into {n_near} distinct section points, and the baseline diagram's "
            f"period-1 share from {exact:.0f}% of the grid into {near:.0f}%. "
            f"A transient of {short_transient} mesh periods leaves period-1 at {short:.0f}% "
            f"of the grid. " + third)


def period1_shares(diagrams):
    """Returns the share of each diagram's grid on a period-1 orbit.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram
        Each with ``regimes`` (labelled regimes, at least one).

    Returns
    -------
    list of float
        In [0, 1], in the order of ``diagrams``.
    """
    return [sum(r.label == "period-1" for r in d.regimes) / len(d.regimes) for d in diagrams]
