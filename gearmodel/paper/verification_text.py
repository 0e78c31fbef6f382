"""The lines and sentences chapter 7 (07_verification) prints of the numerical checks of
:mod:`gearmodel.paper.verification`, each a function of the numbers it is given. The
functions and data named without a module are those of
:mod:`gearmodel.paper.verification`."""

import numpy as np

from ..dynamics.blocks import N_BLOCKS
from .verification import LORENZ_LAMBDA, STEPS


def convergence_text(rows, prefix=""):
    """Returns the lines the chapter prints of :func:`convergence_rows`: per initial state
    its errors and observed orders.

    Parameters
    ----------
    rows : sequence of (str, ndarray, ndarray)
        As returned by :func:`convergence_rows`.
    prefix : str
        Put before each line (e.g. "split steps, ").

    Returns
    -------
    str
        Newline-separated lines "name (22 characters) errors 1.2e-05 ...  orders 4.0 ...".
    """
    return "\n".join(f"{prefix}{name:22s} errors {' '.join(f'{e:.1e}' for e in errs)}  "
                     f"orders {' '.join(f'{o:.1f}' for o in orders)}"
                     for name, errs, orders in rows)


def split_text(rows, split_rows, steps=STEPS):
    """Returns the Markdown paragraph of chapter 7 on event location: the errors and
    orders of :func:`step_convergence` (``rows``) beside those of
    :func:`split_step_convergence` (``split_rows``), every number computed.

    Parameters
    ----------
    rows, split_rows : sequence of (name, errors, orders)
        The same initial states, in the same order, without and with step splitting.
    steps : sequence of float
        The step sizes of the errors.

    Returns
    -------
    str
    """
    parts = []
    for (name, e, o), (_, es, os_) in zip(rows, split_rows):
        gain = e[0] / es[0]
        parts.append(f"{name}: at $h_{{max}}$ = {steps[0]:g} the error is {e[0]:.1e} "
                     f"without and {es[0]:.1e} with splitting "
                     + (f"({gain:.0f} times smaller)" if gain >= 2 else
                        "(no kink is crossed: the same integration)")
                     + f", the observed order {np.mean(o):.1f} without and "
                     f"{np.mean(os_):.1f} with it")
    return ("**With event location.** Splitting each RK4 step at the times where the "
            "mesh or a bearing enters or leaves its dead zone (the ten switching "
            "functions $x_i = \\pm 1$, located inside the step by the Illinois method: "
            "the integrator of the monodromy, which the shooting and the continuation of "
            "{ref}`the scenario chapter <ch-scenario>` use) restores fourth order where "
            "kinks are crossed: " + "; ".join(parts) + ". The brute-force sweeps of the "
            "chapters from {ref}`the baseline <ch-baseline>` to {ref}`the numerics "
            "<ch-numerics>` and of {ref}`the maps <ch-maps>` keep the paper's unsplit "
            "scheme. At this frequency the orbit itself crosses no kink, so there its "
            "larger error is that of the transient; on orbits that lose contact "
            "({ref}`the scenario chapter <ch-scenario>`) every period crosses kinks, so there "
            "the unsplit scheme's extra error does not die out with the transient.")


def textbook_text(lam_b, spec, lin, stable, lam_err=None):
    """Returns the lines the chapter prints on the textbook systems, each beside its
    published or exact value.

    Parameters
    ----------
    lam_b : float
        Lorenz's largest exponent by Benettin's method (:func:`lorenz_max_lyapunov`).
    spec : ndarray (3,)
        Lorenz's spectrum by the QR method (:func:`lorenz_spectrum`).
    lin : ndarray (3,)
        The linear system's spectrum (:func:`linear_spectrum`).
    stable : float
        Lorenz's largest exponent at :data:`LORENZ_STABLE`.
    lam_err : float, optional
        The standard error of ``lam_b`` (default None: not printed).

    Returns
    -------
    str
        Four lines.
    """
    err = "" if lam_err is None else f" ± {lam_err:.3f}"
    return (f"Lorenz, Benettin: lambda_1 = {lam_b:.3f}{err} (published 0.906)\n"
            f"Lorenz, QR: {spec[0]:.3f} {spec[1]:.3f} {spec[2]:.2f}, sum {spec.sum():.3f} "
            f"(exact -13.667)\n"
            f"linear system: {' '.join(f'{v:.3f}' for v in lin)} "
            f"(exact -0.500 -1.000 -2.000)\n"
            f"Lorenz rho = 20: lambda_max = {stable:.3f} (<= 0)")


def engine_text(cmp, omega_ref):
    """Returns the lines the chapter prints of
    :func:`gearmodel.paper.study.engine_comparison`: statuses and labels, the periodic
    frequencies' agreement, and one line per periodic frequency whose points differ.

    Parameters
    ----------
    cmp : dict
        As returned by :func:`gearmodel.paper.study.engine_comparison`.
    omega_ref : float
        The paper's axis per unit w_h* (the frequencies of the last lines).

    Returns
    -------
    str
        Newline-separated lines.
    """
    lines = [f"{cmp['n']} frequencies, statuses equal: {cmp['status_equal']}; regime "
             f"labels that differ: {cmp['labels_differ']}",
             f"periodic (direct path): {cmp['periodic']}; section points equal within 1e-8 "
             f"(relative) at {cmp['same']}, largest difference there "
             f"{cmp['max_point_diff']:.0e}, largest exponent difference "
             f"{cmp['max_lam_diff']:.0e}"]
    lines += [f"  w = {w * omega_ref:.1f}: period-{per}, points differ by {d:.1e}; lambda "
              f"{la:+.4f} (direct) vs {lb:+.4f} (ensemble)"
              for w, per, d, la, lb in cmp["others"]]
    return "\n".join(lines)


def perturbed_engine_text(cmp):
    """Returns the lines the chapter prints of
    :func:`gearmodel.paper.study.perturbed_engine_comparison`.

    Parameters
    ----------
    cmp : dict
        As returned by :func:`gearmodel.paper.study.perturbed_engine_comparison`.

    Returns
    -------
    str
        Two lines: statuses and equal points, the median spreads of x10.
    """
    return (f"{cmp['n']} frequencies, statuses equal: {cmp['status_equal']}; section points "
            f"equal within 1e-8 (relative) at {cmp['same']}\n"
            f"median spread of x10 at the section: {cmp['spread'][0]:.4f} (direct) vs "
            f"{cmp['spread'][1]:.4f} (ensemble)")


def exponent_text(counts, threshold):
    """Returns the lines the chapter prints of :func:`exponent_against_diagram`.

    Parameters
    ----------
    counts : dict
        As returned by :func:`exponent_against_diagram`.
    threshold : float
        The chaos threshold of lambda it was counted with.

    Returns
    -------
    str
        Two lines: the periodic frequencies with lambda < 0, the aperiodic ones with
        lambda above the threshold.
    """
    return (f"periodic frequencies: {counts['periodic']}, of which lambda < 0: "
            f"{counts['periodic_negative']}\n"
            f"aperiodic frequencies: {counts['aperiodic']}, of which lambda > "
            f"{threshold:g}: {counts['aperiodic_chaotic']}")


def opening(rows, dop853, lam_b, counts, threshold, lam_err=None):
    """Returns the sentences chapter 7 opens with: the observed order of the scheme on
    the orbit, its agreement with an adaptive integrator, the Lorenz exponent against
    the published value, and how the exponent agrees with the diagram.

    Parameters
    ----------
    rows : sequence of (str, ndarray, ndarray)
        As returned by :func:`convergence_rows`; the first is the start on the orbit.
    dop853 : float
        :func:`dop853_difference`.
    lam_b : float
        :func:`lorenz_max_lyapunov` at :data:`LORENZ`.
    counts : dict
        As returned by :func:`exponent_against_diagram`.
    threshold : float
        The chaos threshold of the exponent.
    lam_err : float, optional
        The standard error of ``lam_b`` (default None: not given).

    Returns
    -------
    str
        Three sentences.
    """
    name, errors, orders = rows[0]
    first = (f"Started {name}, the fixed-step RK4 scheme converges at an observed order "
             f"{np.mean(orders):.1f} and agrees with an adaptive eighth-order integrator to "
             f"{dop853:.0e} over 20 mesh periods.")
    if lam_err is None:
        second = (f"It gives the Lorenz system a largest exponent of {lam_b:.4f}, against "
                  f"the published {LORENZ_LAMBDA:.4f}.")
    else:
        k = abs(lam_b - LORENZ_LAMBDA) / lam_err if lam_err > 0 else np.inf
        second = (f"It gives the Lorenz system a largest exponent of {lam_b:.4f} ± "
                  f"{lam_err:.4f} (standard error over {N_BLOCKS} blocks), against the "
                  f"published {LORENZ_LAMBDA:.4f}: "
                  + (f"within {np.ceil(k):.0f} standard errors." if k <= 3 else
                     f"{k:.1f} standard errors away."))
    third = (f"On the baseline diagram {counts['periodic_negative']} of the "
             f"{counts['periodic']} frequencies with a finite set of section points have a "
             f"negative exponent, and {counts['aperiodic_chaotic']} of the "
             f"{counts['aperiodic']} with a cloud one above {threshold:g}.")
    return " ".join((first, second, third))
