"""Multiple shooting for the continuation: the corrector problem of
:mod:`gearmodel.dynamics.continuation` with the orbit cut into segments.

A k-periodic orbit of a map over k forcing periods is, by single shooting, a zero of
G(x) = phi(x) - x; the Newton matrix M - I holds the product of the k one-period
derivatives, whose norm grows like |mu_max|^k on an unstable orbit, so that beyond
|mu_max|^k ~ 1/eps no corrector converges. Multiple shooting (Stoer & Bulirsch 2002,
*Introduction to Numerical Analysis*, sect. 7.3.5; Seydel 2010, *Practical Bifurcation
and Stability Analysis*, sect. 7.2) keeps the states X_0 .. X_{m-1} at the starts of m
segments of k/m periods each as unknowns, with the m residuals

    G_i = phi_i(X_i; lam) - X_{(i + 1) mod m},

phi_i the flow over segment i. The Jacobian is block-cyclic: the segment derivatives M_i
on the diagonal, -I beside them, and its conditioning is that of one segment.

The test functions come from the cyclic matrix, not from the product: by block Gaussian
elimination det(J) = c det(M_{m-1} ... M_0 - I) with c a constant sign (so det(J)
vanishes exactly at a fold or branch point of the k-map), and the same matrix with its
wrap-around block +I instead of -I has determinant c' det(M_{m-1} ... M_0 + I) (period
doubling). Each is used as sign * |det|^(1 / (m n)), which keeps the zero and the sign and
does not overflow. The multipliers (for stability, the Neimark-Sacker test and the
reports) are the eigenvalues of the product, as single shooting has them.
"""

import numpy as np

from ._rk4 import OK
from .floquet import flow, multipliers, state_flow
from .grazing import extremes


def _scaled_det(A):
    """Returns sign(det A) |det A|^(1/dim) (0 where A is singular)."""
    sign, logdet = np.linalg.slogdet(A)
    if sign == 0:
        return 0.0
    return float(sign * np.exp(logdet / A.shape[0]))


class _MultipleShooting:
    """The corrector problem of the continuation by multiple shooting: the unknowns
    ``y = (X_0, ..., X_{m-1}, lam)`` (``m n + 1`` numbers) of ``m`` segments of ``k / m``
    periods each; the methods the continuation calls (``evaluate``, ``correct``,
    ``psi``, ``multipliers``, ``fix``, ``lift``, ``section``, ``converged``) on them.

    Parameters
    ----------
    single : gearmodel.dynamics.continuation._Problem
        The single-shooting problem of the same orbit (its right-hand side, parameters,
        period, steps, ``k``, section time, bound, tolerances and switching surfaces).
    segments : int
        ``m`` >= 2, a divisor of ``single.k``.
    """

    def __init__(self, single, segments):
        self.base = single
        self.m = int(segments)
        self.per = single.k // self.m
        # the attributes the continuation reads off its problem
        for name in ("rhs", "jac", "switch", "p_of", "period_of", "n_steps", "k", "t0",
                     "bound", "tol", "max_iter"):
            setattr(self, name, getattr(single, name))
        # the last system evaluated: the test functions at a corrected point reuse the
        # corrector's last evaluation of it
        self._last = (None, None)

    def h(self, lam):
        return self.base.h(lam)

    def _steps(self):
        return self.per * self.n_steps

    def _segment(self, x, lam, i, tangent):
        """Flow over segment i from x: (end, M, status) with the derivative, or the end
        alone (None on divergence) without it. Segment i covers the single map's steps
        i N .. (i + 1) N - 1, so its start time is t0 + i N h."""
        h, N = self.h(lam), self._steps()
        t = self.t0 + i * N * h
        p = self.p_of(lam)
        if tangent:
            return flow(self.rhs, self.jac, x, p, t, h, N, self.bound, self.switch)
        y, st = state_flow(self.rhs, self.jac, x, p, t, h, N, self.bound, self.switch)
        return y if st == OK else None

    def lift(self, x, lam):
        """Returns the unknowns X (m n,) from a section point ``x``: each segment started
        where the previous one ended (NaN from a divergence on)."""
        n = x.size
        X = np.full((self.m, n), np.nan)
        X[0] = x
        for i in range(1, self.m):
            end = self._segment(X[i - 1], lam, i - 1, False)
            if end is None:
                break
            X[i] = end
        return X.ravel()

    def section(self, X):
        """Returns the section point at t0 (X_0) of the unknowns ``X`` (m n,)."""
        return X[:X.size // self.m]

    def _system(self, X, lam):
        """Returns (G, J, M_list) at the states X (m, n), or None on divergence."""
        key = X.tobytes() + np.float64(lam).tobytes()
        if self._last[0] == key:
            return self._last[1]
        r = self._assemble(X, lam)
        self._last = (key, r)
        return r

    def _assemble(self, X, lam):
        m, n = X.shape
        G = np.empty(m * n)
        J = np.zeros((m * n, m * n))
        Ms = []
        for i in range(m):
            end, M, st = self._segment(X[i], lam, i, True)
            if st != OK or not np.all(np.isfinite(end)):
                return None
            j = (i + 1) % m
            G[i * n:(i + 1) * n] = end - X[j]
            J[i * n:(i + 1) * n, i * n:(i + 1) * n] = M
            J[i * n:(i + 1) * n, j * n:(j + 1) * n] -= np.eye(n)
            Ms.append(M)
        return G, J, Ms

    def evaluate(self, y):
        """Returns ``(G, J + I, G_lam)`` at ``y``, or None on divergence: the continuation
        builds its Newton matrix as (its second item) - I, which is then J."""
        X, lam = y[:-1].reshape(self.m, -1), y[-1]
        r = self._system(X, lam)
        if r is None:
            return None
        G, J, _ = r
        # central difference in lam, segment by segment (as the single problem's G_lam)
        d = 1e-7 * max(1.0, abs(lam))
        n = X.shape[1]
        Gl = np.empty(G.size)
        for i in range(self.m):
            hi = self._segment(X[i], lam + d, i, False)
            lo = self._segment(X[i], lam - d, i, False)
            if hi is None or lo is None:
                return None
            Gl[i * n:(i + 1) * n] = (hi - lo) / (2 * d)
        return G, J + np.eye(G.size), Gl

    def _blocks(self, M):
        n = M.shape[0] // self.m
        return [M[i * n:(i + 1) * n, i * n:(i + 1) * n] for i in range(self.m)]

    def multipliers(self, M):
        """Returns the multipliers of the k-map: the eigenvalues of the product of the
        segment derivatives (the diagonal blocks of ``M - I``), by modulus."""
        P = None
        for B in self._blocks(M - np.eye(M.shape[0])):
            P = B.copy() if P is None else B @ P
        return multipliers(P)

    def psi(self, y, mu):
        """Returns the test functions at ``y``: fold and period doubling from the cyclic
        matrix (module docstring), Neimark-Sacker from ``mu``, then (with switching
        surfaces) the minimum and maximum of each g_j over the segments."""
        X, lam = y[:-1].reshape(self.m, -1), y[-1]
        n = X.shape[1]
        r = self._system(X, lam)
        if r is None:
            return np.full(3 + (0 if self.switch is None else 2 * self.switch[0].shape[0]),
                           np.nan)
        _, J, _ = r
        plus = J.copy()
        plus[(self.m - 1) * n:, :n] += 2.0 * np.eye(n)
        iu, ju = np.triu_indices(mu.size, 1)
        t = np.array([_scaled_det(J), _scaled_det(plus),
                      np.prod(mu[iu] * mu[ju] - 1.0).real if mu.size > 1 else 1.0])
        if self.switch is None:
            return t
        C, d = self.switch
        h = self.h(lam)
        lo = np.full(C.shape[0], np.inf)
        hi = np.full(C.shape[0], -np.inf)
        for i in range(self.m):
            a, b = extremes(self.rhs, X[i], self.p_of(lam), self.t0 + i * self._steps() * h,
                            h, self._steps(), C, d, self.bound)
            lo, hi = np.minimum(lo, a), np.maximum(hi, b)
        return np.concatenate([t, np.column_stack([lo, hi]).ravel()])

    def converged(self, G, x):
        return np.max(np.abs(G)) <= self.tol * (1.0 + np.max(np.abs(x)))

    def correct(self, y_pred, tau):
        """The pseudo-arclength corrector (:meth:`_Problem.correct`) on these unknowns."""
        return type(self.base).correct(self, y_pred, tau)

    def fix(self, X, lam, max_iter):
        """Returns ``(status, X)`` of Newton with a backtracking line search on G(X) = 0
        at the fixed parameter ``lam`` (as :func:`gearmodel.dynamics.shooting.newton`,
        on the cyclic system)."""
        X = np.array(X, dtype=np.float64)
        if not np.all(np.isfinite(X)):
            return "diverged", X
        r = self._system(X.reshape(self.m, -1), lam)
        if r is None:
            return "diverged", X
        G, J, _ = r
        res = np.max(np.abs(G))
        for _ in range(max_iter + 1):
            if self.converged(G, X):
                return "converged", X
            try:
                dx = np.linalg.solve(J, -G)
            except np.linalg.LinAlgError:
                return "not converged", X
            if not np.all(np.isfinite(dx)):
                return "not converged", X
            step = 1.0
            for _ in range(31):
                Xt = X + step * dx
                rt = self._system(Xt.reshape(self.m, -1), lam)
                res_t = np.max(np.abs(rt[0])) if rt is not None else np.inf
                if res_t <= (1.0 - 0.25 * step) * res:
                    break
                step *= 0.5
            else:
                return "not converged", X
            X, (G, J, _), res = Xt, rt, res_t
        return "not converged", X
