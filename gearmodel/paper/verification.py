"""The numerical checks of chapter 7 (07_verification), one function each, which the unit
tests of ``tests/dynamics`` and ``tests/model`` call too: the chapter reports the numbers
whose known answers the tests assert.

- step-size convergence of the Poincare samples (:func:`step_convergence`),
- agreement with scipy's DOP853 (:func:`dop853_difference`),
- Lyapunov exponents of textbook systems (:func:`lorenz_max_lyapunov`,
  :func:`lorenz_spectrum`, :func:`linear_spectrum`) against published and analytic values,
- the sum of the gear model's exponents against the mean trace (:func:`damping_trace`),
- the exponent against the bifurcation diagram (:func:`exponent_against_diagram`).

The lines the chapter prints of each are in :mod:`gearmodel.paper.verification_text`.
"""

import numpy as np

from .. import api
from .. import dynamics as dyn
from ..model.gear import gear_rhs
from ..model.textbook import linear_jac, linear_rhs, lorenz_jac, lorenz_rhs

#: Lorenz parameters (sigma, rho, beta) of the chaotic textbook case
LORENZ = np.array([10.0, 28.0, 8.0 / 3.0])
#: the exact sum of its exponents, -(sigma + 1 + beta) (the divergence of the flow)
LORENZ_SUM = -(10.0 + 1.0 + 8.0 / 3.0)
#: the published largest exponent at LORENZ (Sprott 2003)
LORENZ_LAMBDA = 0.9056
#: rho = 20 < 24.74: the fixed points C+- are stable attractors
LORENZ_STABLE = np.array([10.0, 20.0, 8.0 / 3.0])
#: a non-normal upper-triangular matrix: its exponents are the diagonal, -0.5, -1, -2
LINEAR_A = np.array([[-0.5, 2.0, 0.3], [0.0, -1.0, 1.0], [0.0, 0.0, -2.0]])
#: the step sizes of the convergence study and the reference step (h_max / 16)
STEPS = (0.05, 0.025, 0.0125)
H_REFERENCE = 0.05 / 16


def orbit_point(params, omega, n_transient=1500):
    """Returns the Poincare sample (10,) after ``n_transient`` mesh periods from the
    paper's initial state: a point on the attractor when that attracts.

    Parameters
    ----------
    params : GearParams
    omega : float
        Dimensionless mesh frequency w_h*.
    n_transient : int
        Mesh periods discarded.

    Returns
    -------
    ndarray (10,)
    """
    return api.poincare(params, omega, n_transient, 1)[0]


def step_convergence(params, omega, x0, n_periods=20, steps=STEPS, h_reference=H_REFERENCE):
    """Returns ``(errors, orders)``: the largest deviation of the Poincare samples over
    ``n_periods`` mesh periods from ``x0`` at each step size from those at
    ``h_reference``, and the observed orders log2(e_k / e_(k+1)) between halved steps.

    RK4 converges at order four where the flow is smooth along the orbit; a dead-zone kink
    crossed inside a step lowers it (the paper's initial state lies inside every dead zone).

    Parameters
    ----------
    params : GearParams
    omega : float
        Dimensionless mesh frequency w_h*.
    x0 : array_like (10,)
        Initial state.
    n_periods : int
        Mesh periods compared (n_periods + 1 samples, the first being x0).
    steps : sequence of float
        Largest step sizes h_max, each half the previous one for ``orders`` to be orders.
    h_reference : float
        The step of the reference solution.

    Returns
    -------
    errors : ndarray (len(steps),)
    orders : ndarray (len(steps) - 1,)
    """
    ref = api.poincare(params, omega, 0, n_periods + 1, h_max=h_reference, x0=x0)
    errs = np.array([np.max(np.abs(api.poincare(params, omega, 0, n_periods + 1, h_max=h,
                                                x0=x0) - ref)) for h in steps])
    return errs, np.log2(errs[:-1] / errs[1:])


def split_step_convergence(params, omega, x0, n_periods=20, steps=STEPS,
                           h_reference=H_REFERENCE):
    """Returns ``(errors, orders)`` as :func:`step_convergence`, with every RK4 step split
    at the times where the mesh or a bearing enters or leaves its dead zone (event
    location on the ten switching functions x_i = +-1,
    :func:`gearmodel.orbits.switching_surfaces`; the integrator of
    :func:`gearmodel.dynamics.monodromy`, whose state is the one compared here).

    The reference is the split integration at ``h_reference``. The number of steps per
    mesh period is ceil(T / h_max), as :func:`gearmodel.poincare` takes them.

    Parameters
    ----------
    params : GearParams
        An unperturbed model (the forcing must be a function of time alone).
    omega : float
        Dimensionless mesh frequency w_h*.
    x0 : array_like (10,)
        Initial state.
    n_periods : int
        Mesh periods compared (n_periods + 1 samples, the first being x0).
    steps : sequence of float
        Largest step sizes h_max, each half the previous one.
    h_reference : float
        The step of the reference solution.

    Returns
    -------
    errors : ndarray (len(steps),)
    orders : ndarray (len(steps) - 1,)
    """
    from .. import orbits
    from ..model.gear import gear_jac
    T = 2.0 * np.pi / omega
    pk = params.pack(omega)
    switch = orbits.switching_surfaces()

    def samples(h):
        n = int(np.ceil(T / h))
        out = np.empty((n_periods + 1, 10))
        out[0] = x = np.asarray(x0, dtype=np.float64)
        for j in range(n_periods):
            x, _ = dyn.monodromy(gear_rhs, gear_jac, x, pk, j * T, T, n,
                                 bound=params.bound, switch=switch)
            out[j + 1] = x
        return out

    ref = samples(h_reference)
    errs = np.array([np.max(np.abs(samples(h) - ref)) for h in steps])
    return errs, np.log2(errs[:-1] / errs[1:])


def convergence_rows(params, omega, starts, split=False):
    """Returns ``[(name, errors, orders), ...]``: the step-size convergence from each of
    ``starts`` (:func:`step_convergence`, or :func:`split_step_convergence` with ``split``).

    Parameters
    ----------
    params : GearParams
    omega : float
        Dimensionless mesh frequency w_h*.
    starts : sequence of (str, array_like (10,))
        The initial states, each with its name.
    split : bool
        Split every RK4 step at the dead-zone kinks.

    Returns
    -------
    list of (str, ndarray, ndarray)
        In the order of ``starts``.
    """
    convergence = split_step_convergence if split else step_convergence
    return [(name, *convergence(params, omega, x0)) for name, x0 in starts]


def dop853_difference(params, omega, x0, n_periods=20, h_max=0.0125):
    """Returns the largest difference between our RK4 Poincare samples (step ``h_max``)
    and scipy's DOP853 (rtol 1e-10, atol 1e-12, steps <= 0.05) over ``n_periods``
    mesh periods from ``x0``.

    Parameters
    ----------
    params : GearParams
        Unperturbed (DOP853 integrates the deterministic right-hand side).
    omega : float
        Dimensionless mesh frequency w_h*.
    x0 : array_like (10,)
        Initial state.
    n_periods : int
        Mesh periods compared.
    h_max : float
        Our largest step.

    Returns
    -------
    float
        max |RK4 - DOP853| over the n_periods + 1 samples and 10 coordinates.

    Raises
    ------
    RuntimeError
        If DOP853 fails.
    """
    from scipy.integrate import solve_ivp
    T = 2 * np.pi / omega
    pk = params.pack(omega)

    def f(t, x):
        out = np.empty(10)
        gear_rhs.py_func(t, x, pk, out)
        return out

    sol = solve_ivp(f, (0, n_periods * T), x0, method="DOP853", rtol=1e-10, atol=1e-12,
                    max_step=0.05, t_eval=np.arange(n_periods + 1) * T)
    if not sol.success:
        raise RuntimeError(f"DOP853 failed: {sol.message}")
    ours = api.poincare(params, omega, 0, n_periods + 1, h_max=h_max, x0=x0)
    return float(np.max(np.abs(sol.y.T - ours)))


def lorenz_max_lyapunov(params=LORENZ, n_transient=5000, n_steps=200000, with_error=False):
    """Returns the maximal Lyapunov exponent of the Lorenz system by Benettin's method
    (step 0.01, from (1, 1, 1)); 0.9056 at :data:`LORENZ` (Sprott 2003), <= 0 at
    :data:`LORENZ_STABLE`.

    Parameters
    ----------
    params : array_like (3,)
        (sigma, rho, beta).
    n_transient, n_steps : int
        Steps discarded, and steps averaged over.
    with_error : bool
        Also return the standard error by batch means (default False).

    Returns
    -------
    float or (float, float)
    """
    return dyn.max_lyapunov(lorenz_rhs, [1.0, 1.0, 1.0], params, 0.01, n_transient, n_steps,
                            with_error=with_error)


def lorenz_spectrum(params=LORENZ, n_transient=5000, n_steps=200000):
    """Returns the Lyapunov spectrum (3,) of the Lorenz system by the QR method (step 0.01,
    from (1, 1, 1)); at :data:`LORENZ`: 0.9056, 0, and a sum of :data:`LORENZ_SUM`.

    Parameters
    ----------
    params : array_like (3,)
        (sigma, rho, beta).
    n_transient, n_steps : int
        Steps discarded, and steps averaged over.

    Returns
    -------
    ndarray (3,)
        Decreasing.
    """
    return dyn.lyapunov_spectrum(lorenz_rhs, lorenz_jac, [1.0, 1.0, 1.0], params, 0.01,
                                 n_transient, n_steps)


def linear_spectrum(A=LINEAR_A, n_steps=50000):
    """Returns the Lyapunov spectrum of x' = A x by the QR method (step 0.01, from
    (1, 1, 1), no transient): the real parts of the eigenvalues of A.

    Parameters
    ----------
    A : ndarray (3, 3)
    n_steps : int
        Steps averaged over.

    Returns
    -------
    ndarray (3,)
        Decreasing.
    """
    return dyn.lyapunov_spectrum(linear_rhs, linear_jac, [1.0, 1.0, 1.0], A.ravel(), 0.01,
                                 0, n_steps)


def damping_trace(params):
    """Returns -2 * (the sum of the damping ratios): the trace of the gear model's
    Jacobian without friction, which the sum of its Lyapunov exponents equals.

    Parameters
    ----------
    params : GearParams
        Without friction (friction makes the trace depend on time).

    Returns
    -------
    float
    """
    p = params
    return -2 * (p.gamma_px + p.gamma_py + p.gamma_gx + p.gamma_gy + p.gamma_h1
                 + p.gamma_h2 + p.gamma_h3)


def exponent_against_diagram(d, threshold):
    """Returns the counts of the grid frequencies of a diagram by regime and sign of the
    exponent: a finite set of section points must have lambda < 0; a cloud, lambda >
    ``threshold`` (chaos) or about 0 (quasi-periodicity).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With its exponent curve.
    threshold : float
        The chaos threshold of lambda.

    Returns
    -------
    dict
        ``periodic``, ``periodic_negative`` (of those, lambda < 0), ``aperiodic``,
        ``aperiodic_chaotic`` (of those, lambda > threshold): ints.
    """
    periodic = np.array([r.period > 0 for r in d.bif.regimes()])
    lam = d.curve.lam
    return dict(periodic=int(periodic.sum()),
                periodic_negative=int(np.sum(periodic & (lam < 0))),
                aperiodic=int((~periodic).sum()),
                aperiodic_chaotic=int(np.sum(~periodic & (lam > threshold))))
