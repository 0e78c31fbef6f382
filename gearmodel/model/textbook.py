"""Textbook systems with published answers, used to check the generic engine.

* Lorenz (1963), p = (sigma, rho, beta): for (10, 28, 8/3) the exponents are about
  (0.9056, 0, -14.5723) (Sprott 2003, *Chaos and Time-Series Analysis*, table A.1),
  their sum is exactly -(sigma + 1 + beta) = -13.6667.
* A linear system dx/dt = A x, p = A flattened row-major: the exponents are the real parts
  of the eigenvalues of A.
* A harmonic oscillator x'' = -w^2 x, p = (w,): the exact solution is known in closed
  form, for the order of convergence of RK4.
* A forced damped linear oscillator x'' + 2 z x' + x = F cos(W t), p = (z, F, W): the
  steady state is a period-1 orbit of known amplitude.
"""

import math

from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def lorenz_rhs(t, x, p, out):
    out[0] = p[0] * (x[1] - x[0])
    out[1] = x[0] * (p[1] - x[2]) - x[1]
    out[2] = x[0] * x[1] - p[2] * x[2]


@njit(cache=True, inline="always", error_model="numpy")
def lorenz_jac(t, x, p, J):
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
    n = x.shape[0]
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += p[i * n + j] * x[j]
        out[i] = s


@njit(cache=True, inline="always", error_model="numpy")
def linear_jac(t, x, p, J):
    n = x.shape[0]
    for i in range(n):
        for j in range(n):
            J[i, j] = p[i * n + j]


@njit(cache=True, inline="always", error_model="numpy")
def harmonic_rhs(t, x, p, out):
    out[0] = x[1]
    out[1] = -p[0] * p[0] * x[0]


@njit(cache=True, inline="always", error_model="numpy")
def forced_oscillator_rhs(t, x, p, out):
    out[0] = x[1]
    out[1] = -2.0 * p[0] * x[1] - x[0] + p[1] * math.cos(p[2] * t)


def forced_oscillator_amplitude(zeta, force, omega):
    """Returns the steady-state amplitude F / sqrt((1 - W^2)^2 + (2 z W)^2)."""
    return force / math.sqrt((1.0 - omega**2) ** 2 + (2.0 * zeta * omega) ** 2)
