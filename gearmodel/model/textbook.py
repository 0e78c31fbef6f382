"""Textbook systems with published answers, used to check the generic engine.

* Lorenz (1963), p = (sigma, rho, beta): for (10, 28, 8/3) the exponents are about
  (0.9056, 0, -14.5723) (Sprott 2003, *Chaos and Time-Series Analysis*, table A.1),
  their sum is exactly -(sigma + 1 + beta) = -13.6667.
* A linear system dx/dt = A x, p = A flattened row-major: the exponents are the real parts
  of the eigenvalues of A.
* A harmonic oscillator x'' = -w^2 x, p = (w,): the exact solution is known in closed
  form, for the order of convergence of RK4.
* A forced damped linear oscillator x'' + 2 z x' + x = F cos(W t), p = (z, F, W): the
  steady state is a period-1 orbit of known amplitude; with F = 0 it is the damped linear
  oscillator x' = A x, A = [[0, 1], [-1, -2 z]], whose monodromy over T is expm(A T).
* Mathieu's equation y'' + (a - 2 q cos 2t) y = 0, p = (a, q), period pi: at the
  characteristic values a_r(q), b_r(q) (Abramowitz & Stegun 1964, ch. 20, table 20.1;
  ``scipy.special.mathieu_a``/``mathieu_b``) the monodromy matrix has trace +2 (r even)
  or -2 (r odd): the boundaries of the instability tongues.
* The forced Duffing oscillator x'' + 2 z x' + x + b x^3 = F cos(W t), p = (z, b, F, W):
  for b > 0 its frequency response bends to the right and, past a critical F, has two
  folds (jump up and jump down, with hysteresis between them); first-order harmonic
  balance, A^2 [(1 - W^2 + 3/4 b A^2)^2 + (2 z W)^2] = F^2 (Nayfeh & Mook 1979,
  *Nonlinear Oscillations*, sect. 4.1), places them up to the neglected harmonics (the
  third's relative amplitude is about b A^2 / 32).
* A damped Mathieu-Duffing oscillator y'' + 2 z y' + (a - 2 q cos 2t) y + b y^3 = 0,
  p = (a, q, z, b): on the trivial branch y = 0 its multipliers are exp(-z pi) times
  those of Mathieu's equation at a - z^2 (y = exp(-z t) u), so a multiplier passes -1
  where that trace equals -2 cosh(z pi): a period doubling. For b > 0 the period-2
  branch bends toward lower a at both edges of the first tongue: into the tongue, stable
  (supercritical), at its upper edge; out of it, unstable (subcritical), at its lower edge.
* A forced oscillator with a dead zone (a backlash spring), x'' + 2 z x' + g(x) =
  F cos(W t), g(x) = x - b sign(x) for |x| > b, 0 inside, p = (z, b, F, W): continuous but
  not differentiable at |x| = b, the kind of field of the gear mesh and bearings, for the
  accuracy of the monodromy across a clearance boundary.
* The saddle-node normal form x' = lambda - x^2, p = (lambda,): equilibria +-sqrt(lambda)
  (fixed points of any stroboscopic map, multipliers exp(-+2 sqrt(lambda) T)) that meet
  in a fold at lambda = 0.
"""

import math

from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def lorenz_rhs(t, x, p, out):
    """Writes the Lorenz (1963) field: x' = sigma (y - x), y' = x (rho - z) - y, z' = x y -
    beta z.

    Parameters
    ----------
    t : float
        Time (the field is autonomous: unused).
    x : numpy.ndarray, shape (3,)
        The state, (x, y, z).
    p : numpy.ndarray, shape (3,)
        (sigma, rho, beta), e.g. (10, 28, 8/3).
    out : numpy.ndarray, shape (3,)
        Written: dx/dt.
    """
    out[0] = p[0] * (x[1] - x[0])
    out[1] = x[0] * (p[1] - x[2]) - x[1]
    out[2] = x[0] * x[1] - p[2] * x[2]


@njit(cache=True, inline="always", error_model="numpy")
def lorenz_jac(t, x, p, J):
    """Writes the Jacobian of :func:`lorenz_rhs`.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (3,)
        The state, (x, y, z).
    p : numpy.ndarray, shape (3,)
        (sigma, rho, beta).
    J : numpy.ndarray, shape (3, 3)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = -p[0]
    J[0, 1] = p[0]
    J[0, 2] = 0.0
    J[1, 0] = p[1] - x[2]
    J[1, 1] = -1.0
    J[1, 2] = -x[0]
    J[2, 0] = x[1]
    J[2, 1] = x[0]
    J[2, 2] = -p[2]


@njit(cache=True, inline="always", error_model="numpy")
def linear_rhs(t, x, p, out):
    """Writes the linear field dx/dt = A x.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (n,)
        The state, of any dimension n.
    p : numpy.ndarray, shape (n * n,)
        A flattened row-major: ``A[i, j] = p[i * n + j]``.
    out : numpy.ndarray, shape (n,)
        Written: dx/dt.
    """
    n = x.shape[0]
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += p[i * n + j] * x[j]
        out[i] = s


@njit(cache=True, inline="always", error_model="numpy")
def linear_jac(t, x, p, J):
    """Writes the Jacobian A of :func:`linear_rhs`.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (n,)
        The state, of any dimension n.
    p : numpy.ndarray, shape (n * n,)
        A flattened row-major.
    J : numpy.ndarray, shape (n, n)
        Written: the Jacobian d(dx/dt)/dx.
    """
    n = x.shape[0]
    for i in range(n):
        for j in range(n):
            J[i, j] = p[i * n + j]


@njit(cache=True, inline="always", error_model="numpy")
def harmonic_rhs(t, x, p, out):
    """Writes the harmonic oscillator x'' = -w^2 x as a first-order field.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (1,)
        (w,), the angular frequency.
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    out[0] = x[1]
    out[1] = -p[0] * p[0] * x[0]


@njit(cache=True, inline="always", error_model="numpy")
def forced_oscillator_rhs(t, x, p, out):
    """Writes the forced damped linear oscillator x'' + 2 z x' + x = F cos(W t).

    Parameters
    ----------
    t : float
        Time (the forcing phase is W t).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (3,)
        (z, F, W): damping ratio, forcing amplitude, forcing frequency.
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    out[0] = x[1]
    out[1] = -2.0 * p[0] * x[1] - x[0] + p[1] * math.cos(p[2] * t)


def forced_oscillator_amplitude(zeta, force, omega):
    """Returns the steady-state amplitude F / sqrt((1 - W^2)^2 + (2 z W)^2) of
    :func:`forced_oscillator_rhs`.

    Parameters
    ----------
    zeta : float
        Damping ratio z, >= 0 (z > 0 when ``omega`` is 1).
    force : float
        Forcing amplitude F.
    omega : float
        Forcing frequency W.

    Returns
    -------
    float
        The amplitude of the period-1 steady state x(t).
    """
    return force / math.sqrt((1.0 - omega**2) ** 2 + (2.0 * zeta * omega) ** 2)


@njit(cache=True, inline="always", error_model="numpy")
def forced_oscillator_jac(t, x, p, J):
    """Writes the (constant) Jacobian of :func:`forced_oscillator_rhs`.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (3,)
        (z, F, W).
    J : numpy.ndarray, shape (2, 2)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -1.0
    J[1, 1] = -2.0 * p[0]


@njit(cache=True, inline="always", error_model="numpy")
def mathieu_rhs(t, x, p, out):
    """Writes Mathieu's equation y'' + (a - 2 q cos 2t) y = 0 (period pi).

    Parameters
    ----------
    t : float
        Time (the coefficient's phase is 2 t).
    x : numpy.ndarray, shape (2,)
        The state, (y, y').
    p : numpy.ndarray, shape (2,)
        (a, q).
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    out[0] = x[1]
    out[1] = -(p[0] - 2.0 * p[1] * math.cos(2.0 * t)) * x[0]


@njit(cache=True, inline="always", error_model="numpy")
def mathieu_jac(t, x, p, J):
    """Writes the Jacobian of :func:`mathieu_rhs`.

    Parameters
    ----------
    t : float
        Time.
    x : numpy.ndarray, shape (2,)
        The state, (y, y').
    p : numpy.ndarray, shape (2,)
        (a, q).
    J : numpy.ndarray, shape (2, 2)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -(p[0] - 2.0 * p[1] * math.cos(2.0 * t))
    J[1, 1] = 0.0


@njit(cache=True, inline="always", error_model="numpy")
def saddle_node_rhs(t, x, p, out):
    """Writes the saddle-node normal form x' = lambda - x^2.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (1,)
        The state, (x,).
    p : numpy.ndarray, shape (1,)
        (lambda,).
    out : numpy.ndarray, shape (1,)
        Written: dx/dt.
    """
    out[0] = p[0] - x[0] * x[0]


@njit(cache=True, inline="always", error_model="numpy")
def saddle_node_jac(t, x, p, J):
    """Writes the Jacobian -2 x of :func:`saddle_node_rhs`.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (1,)
        The state, (x,).
    p : numpy.ndarray, shape (1,)
        (lambda,).
    J : numpy.ndarray, shape (1, 1)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = -2.0 * x[0]


@njit(cache=True, inline="always", error_model="numpy")
def mathieu_duffing_rhs(t, x, p, out):
    """Writes the damped Mathieu-Duffing oscillator y'' + 2 z y' + (a - 2 q cos 2t) y + b y^3 =
    0.

    Parameters
    ----------
    t : float
        Time (the coefficient's phase is 2 t).
    x : numpy.ndarray, shape (2,)
        The state, (y, y').
    p : numpy.ndarray, shape (4,)
        (a, q, z, b).
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    out[0] = x[1]
    out[1] = (-2.0 * p[2] * x[1] - (p[0] - 2.0 * p[1] * math.cos(2.0 * t)) * x[0]
              - p[3] * x[0] * x[0] * x[0])


@njit(cache=True, inline="always", error_model="numpy")
def mathieu_duffing_jac(t, x, p, J):
    """Writes the Jacobian of :func:`mathieu_duffing_rhs`.

    Parameters
    ----------
    t : float
        Time.
    x : numpy.ndarray, shape (2,)
        The state, (y, y').
    p : numpy.ndarray, shape (4,)
        (a, q, z, b).
    J : numpy.ndarray, shape (2, 2)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -(p[0] - 2.0 * p[1] * math.cos(2.0 * t)) - 3.0 * p[3] * x[0] * x[0]
    J[1, 1] = -2.0 * p[2]


@njit(cache=True, inline="always", error_model="numpy")
def duffing_rhs(t, x, p, out):
    """Writes the forced Duffing oscillator x'' + 2 z x' + x + b x^3 = F cos(W t).

    Parameters
    ----------
    t : float
        Time (the forcing phase is W t).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (4,)
        (z, b, F, W): damping ratio, cubic stiffness, forcing amplitude, forcing frequency.
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    out[0] = x[1]
    out[1] = (-2.0 * p[0] * x[1] - x[0] - p[1] * x[0] * x[0] * x[0]
              + p[2] * math.cos(p[3] * t))


@njit(cache=True, inline="always", error_model="numpy")
def duffing_jac(t, x, p, J):
    """Writes the Jacobian of :func:`duffing_rhs`.

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (4,)
        (z, b, F, W).
    J : numpy.ndarray, shape (2, 2)
        Written: the Jacobian d(dx/dt)/dx.
    """
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = -1.0 - 3.0 * p[1] * x[0] * x[0]
    J[1, 1] = -2.0 * p[0]


@njit(cache=True, inline="always", error_model="numpy")
def dead_zone_rhs(t, x, p, out):
    """Writes the forced oscillator with a dead zone x'' + 2 z x' + g(x) = F cos(W t), g(x) = x
    - b sign(x) for |x| > b, 0 inside.

    Parameters
    ----------
    t : float
        Time (the forcing phase is W t).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (4,)
        (z, b, F, W): damping ratio, half-width b > 0 of the dead zone, forcing amplitude,
        forcing frequency.
    out : numpy.ndarray, shape (2,)
        Written: dx/dt.
    """
    b = p[1]
    g = x[0] - b if x[0] > b else (x[0] + b if x[0] < -b else 0.0)
    out[0] = x[1]
    out[1] = -2.0 * p[0] * x[1] - g + p[2] * math.cos(p[3] * t)


@njit(cache=True, inline="always", error_model="numpy")
def dead_zone_jac(t, x, p, J):
    """Writes the Jacobian of :func:`dead_zone_rhs`: that of the piece on whose side x lies (at
    |x| = b, the contact side).

    Parameters
    ----------
    t : float
        Time (unused).
    x : numpy.ndarray, shape (2,)
        The state, (x, x').
    p : numpy.ndarray, shape (4,)
        (z, b, F, W).
    J : numpy.ndarray, shape (2, 2)
        Written: the Jacobian d(dx/dt)/dx.
    """
    # the Jacobian of the piece on whose side x lies (at |x| = b: the contact side)
    J[0, 0] = 0.0
    J[0, 1] = 1.0
    J[1, 0] = 0.0 if abs(x[0]) < p[1] else -1.0
    J[1, 1] = -2.0 * p[0]
