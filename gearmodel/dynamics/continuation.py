"""Pseudo-arclength continuation of periodic orbits in one parameter, with stability and
the codimension-one bifurcations of the stroboscopic map located by test functions.

A branch is a curve of zeros of G(x, lam) = phi(x; lam) - x, phi the RK4 flow over k forcing
periods. Keller's pseudo-arclength method (Keller 1977; Seydel 2010, *Practical
Bifurcation and Stability Analysis*, ch. 4; Kuznetsov 2004, *Elements of Applied
Bifurcation Theory*, ch. 10) follows it through folds:
from a point y = (x, lam) with unit tangent tau, predict y + ds tau and correct by Newton
on [G(y); tau . (y - y_pred)] = 0, whose Jacobian [[M - I, G_lam], [tau^T]] stays regular
at a fold. M is the monodromy over k periods (advanced with the state), G_lam a central
difference in the parameter (of the state alone: :func:`.floquet.state_flow`).
With ``segments`` > 1 the corrector is multiple shooting (:mod:`._multiple`): the unknowns
are the states at the starts of the segments, the Newton matrix is block-cyclic, and the
fold and period-doubling test functions are determinants of that matrix.

Test functions along the branch, from the multipliers mu (Kuznetsov 2004, ch. 10):
fold / branch point: det(M - I) = prod(mu - 1); period doubling: det(M + I) =
prod(mu + 1); Neimark-Sacker: the bialternate product prod_{i<j}(mu_i mu_j - 1). A sign
change between two points is located by the Illinois variant of regula falsi on the
arclength coordinate of the step. A zero of det(M - I) is a fold when the parameter
component of the tangent changes sign there, else a branch point; a zero of the
bialternate product is a Neimark-Sacker point only when the pair with mu_i mu_j nearest 1
is a complex-conjugate pair (else it is a neutral saddle, not reported). With switching
surfaces g_j = C[j] . x - d[j], the minimum and maximum of each g_j along the orbit
(:func:`gearmodel.dynamics.surface_extremes`) are test functions too: their zeros are
grazings, where the orbit starts or stops touching surface j (a clearance closes or
opens). In a conservative system a complex pair stays on the unit circle, the bialternate
product is zero up to the integration error and its sign means nothing: Neimark-Sacker
events there are artefacts (none arises on the Mathieu test branch, where RK4's slight
damping keeps it negative).

The module holds one algorithm past 500 lines: the predictor-corrector, the branch
switching and the event location share the private corrector :class:`_Problem`.
"""

import numbers
from dataclasses import dataclass

import numpy as np

from . import checks as a
from ._multiple import _MultipleShooting
from ._rk4 import OK
from .continuation_settings import ContinuationSettings, check_settings
from .floquet import flow, multipliers, state_flow, switching_surfaces
from .grazing import extremes
from .integrate import BOUND, check_params, check_rhs
from .shooting import newton

#: kinds of :class:`Event`
EVENT_KINDS = ("fold", "branch-point", "period-doubling", "neimark-sacker", "grazing")


@dataclass(frozen=True)
class Event:
    """A bifurcation located on a branch: ``kind`` (one of :data:`EVENT_KINDS`), the
    parameter ``value``, the section point ``x``, the ``multipliers`` there, ``index``
    (the event lies between branch points ``index`` and ``index + 1``) and ``residual``:
    how far the critical multiplier is from its critical value at the located point
    (min |mu - 1| for a fold or branch point, min |mu + 1| for a period doubling,
    | |mu| - 1 | of the pair for a Neimark-Sacker point, |extreme of g_j| for a grazing);
    ``surface``: for a grazing, the index j of the switching surface touched (else -1),
    and ``extreme``: "min" or "max", the extreme of g_j that passes 0 there (else "")."""
    kind: str
    value: float
    x: np.ndarray
    multipliers: np.ndarray
    index: int
    residual: float = 0.0
    surface: int = -1
    extreme: str = ""


@dataclass(frozen=True)
class Branch:
    """A continued branch of k-periodic orbits.

    ``values`` (m,) parameter values, ``x`` (m, n) section points, ``multipliers`` (m, n)
    complex (each row by modulus, largest first), ``stable`` (m,) bool (every |mu| < 1),
    ``events`` a tuple of :class:`Event` in branch order, ``jumps`` the sign changes of a
    test function that were jumps, not zeros (located, but with a residual above
    ``jump_tol``: the discrete map's derivative is discontinuous there, as when RK4
    stages cross a clearance boundary), ``status`` why it stopped:
    "completed" (the parameter reached ``start`` or ``end``), "max points", "step too
    small" (the corrector failed at ``ds_min``), "start not converged" (no first point),
    or, from :func:`period_doubled_branch`, "no doubled branch" / "outside interval".
    With switching surfaces, ``extremes`` (m_points, m, 2) holds the minimum and maximum
    of each g_j = C[j] . x - d[j] along each orbit (:func:`surface_extremes`): its
    distance to each boundary; else None.
    """
    values: np.ndarray
    x: np.ndarray
    multipliers: np.ndarray
    stable: np.ndarray
    events: tuple
    status: str
    k: int
    jumps: tuple = ()
    extremes: np.ndarray = None


def _tests(mu):
    """Returns the three test functions (fold, period doubling, Neimark-Sacker) of ``mu``."""
    n = mu.size
    iu, ju = np.triu_indices(n, 1)
    return np.array([np.prod(mu - 1.0).real, np.prod(mu + 1.0).real,
                     np.prod(mu[iu] * mu[ju] - 1.0).real if n > 1 else 1.0])


def _residual(kind, mu):
    """Returns the distance of the critical multiplier of ``kind`` from its critical value."""
    if kind == "period-doubling":
        return float(np.min(np.abs(mu + 1.0)))
    if kind == "neimark-sacker":
        iu, ju = np.triu_indices(mu.size, 1)
        m = np.argmin(np.abs(mu[iu] * mu[ju] - 1.0))
        return float(abs(abs(mu[iu[m]]) - 1.0))
    return float(np.min(np.abs(mu - 1.0)))


def _is_torus(mu, tol):
    """True when the pair with mu_i mu_j nearest 1 is a complex-conjugate pair."""
    n = mu.size
    if n < 2:
        return False
    iu, ju = np.triu_indices(n, 1)
    m = np.argmin(np.abs(mu[iu] * mu[ju] - 1.0))
    i, j = iu[m], ju[m]
    return abs(mu[i].imag) > tol and abs(mu[i] - np.conj(mu[j])) <= 1e-6 * (1 + abs(mu[i]))


class _Problem:
    """G(x, lam), its derivatives and the corrector, for one right-hand side."""

    def __init__(self, rhs, jac, p_of, period_of, n_steps, k, t0, bound, tol, max_iter,
                 switch):
        self.rhs, self.jac, self.switch = rhs, jac, switch
        self.p_of, self.period_of = p_of, period_of
        self.n_steps, self.k, self.t0, self.bound = n_steps, k, t0, bound
        self.tol, self.max_iter = tol, max_iter

    def h(self, lam):
        return self.period_of(lam) / self.n_steps

    def phi(self, x, lam):
        """Returns the state after k periods at parameter ``lam`` (None on divergence):
        the map whose fixed points the corrector finds, so with switching surfaces the
        split steps (an unsplit G_lam differs from the split map's derivative by O(h)
        wherever the orbit crosses a surface, and the corrector then converges only
        linearly)."""
        y, st = state_flow(self.rhs, self.jac, x, self.p_of(lam), self.t0, self.h(lam),
                           self.k * self.n_steps, self.bound, self.switch)
        return y if st == OK else None

    def evaluate(self, y):
        """Returns ``(G, M, G_lam)`` at ``y = (x, lam)``, or None on divergence."""
        x, lam = y[:-1], y[-1]
        end, M, st = flow(self.rhs, self.jac, x, self.p_of(lam), self.t0, self.h(lam),
                          self.k * self.n_steps, self.bound, self.switch)
        if st != OK:
            return None
        # central difference: the error is O(d^2) + O(eps / d) (G_lam only enters the
        # Newton matrix, never the residual). d is small because a map over many periods
        # with a large multiplier is strongly curved in lam: a larger d makes G_lam wrong
        # enough that the corrector converges only linearly (and with still larger
        # multipliers single shooting stalls even so: that needs multiple shooting).
        d = 1e-7 * max(1.0, abs(lam))
        hi = self.phi(x, lam + d)
        lo = self.phi(x, lam - d)
        if hi is None or lo is None:
            return None
        return end - x, M, (hi - lo) / (2 * d)

    def psi(self, y, mu):
        """Returns the test functions at ``y``: fold, period doubling, Neimark-Sacker,
        then (with switching surfaces) the minimum and maximum of each g_j."""
        t = _tests(mu)
        if self.switch is None:
            return t
        lam = y[-1]
        lo, hi = extremes(self.rhs, y[:-1], self.p_of(lam), self.t0, self.h(lam),
                          self.k * self.n_steps, *self.switch, self.bound)
        return np.concatenate([t, np.column_stack([lo, hi]).ravel()])

    def converged(self, G, x):
        return np.max(np.abs(G)) <= self.tol * (1.0 + np.max(np.abs(x)))

    def multipliers(self, M):
        """Returns the multipliers of the monodromy ``M`` (by modulus)."""
        return multipliers(M)

    def lift(self, x, lam):
        """Returns the unknowns of a section point ``x`` (itself, by single shooting)."""
        return np.array(x, dtype=np.float64)

    def section(self, x):
        """Returns the section point of the unknowns ``x`` (themselves)."""
        return x

    def fix(self, x, lam, max_iter):
        """Returns ``(status, x)`` of Newton at the fixed parameter ``lam``."""
        st, x, _, _, _ = newton(self.rhs, self.jac, x, self.p_of(lam), self.t0, self.h(lam),
                                self.k * self.n_steps, self.bound, self.tol, max_iter,
                                self.switch)
        return st, x

    def correct(self, y_pred, tau):
        """Returns ``(y, M, G_lam, iterations)`` of Newton on the pseudo-arclength system
        from ``y_pred`` on the hyperplane through it normal to ``tau``, or None."""
        y = y_pred.copy()
        n = y.size - 1
        for it in range(self.max_iter + 1):
            r = self.evaluate(y)
            if r is None:
                return None
            G, M, Gl = r
            if self.converged(G, y[:-1]):
                return y, M, Gl, it
            if it == self.max_iter:
                return None
            A = np.empty((n + 1, n + 1))
            A[:n, :n] = M - np.eye(n)
            A[:n, n] = Gl
            A[n] = tau
            rhs = np.append(-G, -tau @ (y - y_pred))
            try:
                dy = np.linalg.solve(A, rhs)
            except np.linalg.LinAlgError:
                return None
            if not np.all(np.isfinite(dy)):
                return None
            y = y + dy
        return None


def _tangent(M, Gl, tau_prev):
    """Returns the unit tangent of the branch (null vector of [M - I, G_lam]) oriented
    along ``tau_prev``, or None if the bordered matrix is singular."""
    n = M.shape[0]
    A = np.empty((n + 1, n + 1))
    A[:n, :n] = M - np.eye(n)
    A[:n, n] = Gl
    A[n] = tau_prev
    e = np.zeros(n + 1)
    e[n] = 1.0
    try:
        t = np.linalg.solve(A, e)
    except np.linalg.LinAlgError:
        return None
    norm = np.linalg.norm(t)
    return t / norm if np.isfinite(norm) and norm > 0 else None


def _problem(rhs, jac, p, parameter, period, n_steps, k, t0, settings, bound, switch, n):
    """Returns the :class:`_Problem` of validated arguments (see :func:`continuation`)."""
    check_rhs("rhs", rhs)
    check_rhs("jac", jac)
    p = check_params(p)
    if isinstance(parameter, numbers.Integral) and not isinstance(parameter, bool):
        if not 0 <= parameter < p.size:
            raise ValueError(f"parameter must be an index 0 <= i < {p.size} or a callable, "
                             f"got {parameter!r}")
        i_par = int(parameter)

        def p_of(lam):
            q = p.copy()
            q[i_par] = lam
            return q
    elif callable(parameter):
        def p_of(lam):
            return check_params(parameter(lam))
    else:
        raise TypeError(f"parameter must be an index into p or a callable, got "
                        f"{type(parameter).__name__} {parameter!r}")
    if callable(period):
        def period_of(lam):
            return a.positive("period(lam)", period(lam))
    else:
        T = a.positive("period", period)

        def period_of(lam):
            return T
    return _Problem(rhs, jac, p_of, period_of, a.integer("n_steps", n_steps, 1),
                    a.integer("k", k, 1), a.finite_real("t0", t0), a.positive("bound", bound),
                    settings.tol, settings.max_iter, switching_surfaces(switch, n))


def _interval(start, end):
    start = a.finite_real("start", start)
    end = a.finite_real("end", end)
    if start == end:
        raise ValueError(f"end must differ from start, got start = end = {start!r}")
    return start, end


def _empty(n, k, status):
    empty = np.empty((0, n))
    return Branch(np.empty(0), empty, empty.astype(complex), np.empty(0, bool), (), status,
                  k)


def continuation(rhs, jac, x_guess, p, parameter, start, end, period, n_steps, k=1,
                 t0=0.0, settings=ContinuationSettings(), bound=BOUND, switch=None,
                 segments=1):
    """Returns a :class:`Branch`: the k-periodic orbits continued in one parameter from
    ``start`` toward ``end`` by Keller's pseudo-arclength method, with their multipliers,
    stability and bifurcation events located by the test functions of Seydel / Kuznetsov.

    Method: the first point is found by damped Newton at ``start`` from ``x_guess``
    (as :func:`gearmodel.dynamics.shoot`, up to 30 steps); the branch is then followed by
    Keller's pseudo-arclength predictor-corrector (see the module docstring), so it passes
    folds. Step control: the arclength step grows by 1.3 (up to ``ds_max``) after a
    corrector that needed at most 3 Newton steps and is halved when the corrector fails or
    the tangent turns by more than about 25 degrees; continuation stops at ``ds_min``
    (``ds``, ``ds_min``, ``ds_max`` and the tolerances are the fields of ``settings``). The
    branch ends where the parameter leaves the interval between ``start`` and ``end``: the
    last point is then corrected at that boundary value exactly. Events (fold, branch
    point, period doubling, Neimark-Sacker) are located to ``event_tol`` in the arclength
    coordinate of the step, so their parameter value is within ``event_tol`` of the
    discrete map's (on a smooth field the RK4 error adds O(h^4)). A sign change whose
    located point has a critical multiplier farther than ``jump_tol`` from its critical
    value was a jump of the test function, not a zero: it goes to ``Branch.jumps``, not
    to ``events``. With ``switch``, grazing events (an extreme of some g_j through 0) are
    located too. The arclength norm weighs every component of x and the parameter alike:
    scale them to comparable sizes.

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``.
    x_guess : (n,) array_like, a guess of the section point at ``start``.
    p : 1-D float64 parameter array (the values of the parameters not continued).
    parameter : int or callable. An int ``i`` (0 <= i < len(p)) continues ``p[i]``; a
        callable ``f(lam)`` returns the whole parameter array at ``lam`` (``p`` is then
        ignored except for validation).
    start, end : float, the parameter interval (``start != end``).
    period : float > 0 or callable ``f(lam)`` returning the forcing period at ``lam``.
    n_steps : int >= 1, RK4 steps per period (fixed along the branch, so the map is
        smooth in the parameter).
    k : int >= 1, periods per orbit (default 1).
    t0 : float, section time (default 0.0).
    settings : ContinuationSettings, the step control and tolerances (``ds``, ``ds_min``,
        ``ds_max``, ``max_points``, ``tol``, ``max_iter``, ``event_tol``, ``jump_tol``;
        default ``ContinuationSettings()``).
    bound : float > 0, divergence bound on |x_i| (default 1e8).
    switch : None or ``(C, d)``, switching surfaces ``C[j] . x = d[j]`` at whose crossings
        the RK4 steps are split (see :func:`gearmodel.dynamics.monodromy`) and whose
        grazings are located (default None).
    segments : int >= 1, a divisor of ``k``: the orbit is cut into that many segments of
        ``k / segments`` periods, shot together (multiple shooting,
        :mod:`gearmodel.dynamics._multiple`), so that a strongly unstable orbit, whose
        k-period derivative single shooting cannot solve with, is still corrected; the
        arclength then weighs every segment's state. Default 1: single shooting.

    Returns
    -------
    Branch
        ``values``, ``x``, ``multipliers``, ``stable``, ``events``, ``jumps``, ``status``,
        ``k``, ``extremes``.

    Raises
    ------
    TypeError
        If ``rhs`` or ``jac`` is not a numba function, ``parameter`` is neither an int nor
        a callable, ``settings`` is not a :class:`ContinuationSettings`, an argument has
        the wrong type, or ``switch`` is not None or a pair of real arrays.
    ValueError
        If ``parameter`` is an index outside ``0 <= i < len(p)``, ``start == end`` or
        either is not finite, ``period`` (or ``period(lam)``) or ``bound`` is not > 0,
        ``n_steps`` or ``k`` is < 1, ``t0`` is not finite, ``p`` is not 1-D, ``switch``
        has the wrong shapes or non-finite values, ``segments`` is not a divisor of ``k``,
        or ``x_guess`` is empty or not finite (the fields of ``settings`` are checked
        when it is made).
    """
    x = a.vector("x_guess", x_guess)
    settings = check_settings(settings)
    prob = _problem(rhs, jac, p, parameter, period, n_steps, k, t0, settings, bound,
                    switch, x.size)
    segments = a.integer("segments", segments, 1)
    if prob.k % segments:
        raise ValueError(f"segments must divide k = {prob.k}, got {segments!r}")
    if segments > 1:
        prob = _MultipleShooting(prob, segments)
    start, end = _interval(start, end)
    n = x.size
    # first point: Newton at the fixed parameter value
    status, x = prob.fix(prob.lift(x, start), start, 30)
    y = np.append(x, start)
    r = prob.evaluate(y) if status == "converged" else None
    if r is None:
        return _empty(n, prob.k, "start not converged")
    _, M, Gl = r
    e = np.zeros(y.size)
    e[-1] = np.sign(end - start)
    tau = _tangent(M, Gl, e)
    if tau is None:
        return _empty(n, prob.k, "start not converged")
    return _follow(prob, y, M, Gl, tau, min(start, end), max(start, end), settings,
                   settings.ds)


def period_doubled_branch(rhs, jac, event, p, parameter, start, end, period, n_steps, k=1,
                          t0=0.0, settings=ContinuationSettings(), bound=BOUND,
                          switch=None):
    """Returns the :class:`Branch` of 2k-periodic orbits born at a period-doubling
    ``event`` of a branch of k-periodic orbits, switched onto by the eigenvector of the
    multiplier -1 (Kuznetsov 2004; Seydel 2010) and continued away from it by Keller's
    pseudo-arclength method within the interval between ``start`` and ``end``.

    Method (branch switching; Kuznetsov 2004, sect. 10.2; Seydel 2010, sect. 5.6): at a
    period doubling of the k-map, the 2k-map has a pitchfork whose new branch leaves the
    old one along (v, 0), v the eigenvector of the multiplier -1. The first point is the
    corrector's solution for the 2k-map on the hyperplane (v, 0) . (y - y*) = ds through
    y* + ds (v, 0); the branch is then followed as by :func:`continuation`. The status is
    "no doubled branch" if that point is a k-periodic orbit (the corrector fell back onto
    the old branch) and "outside interval" if the new branch leaves toward the other side.

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``,
        those of the old branch.
    event : :class:`Event` of kind "period-doubling" on a branch of ``k``-periodic orbits
        computed with the same ``p``, ``parameter``, ``period``, ``n_steps``, ``t0``
        (``event.x``, the section point, must be finite; ``event.value`` within the
        interval).
    p : 1-D float64 parameter array (the values of the parameters not continued).
    parameter : int or callable. An int ``i`` (0 <= i < len(p)) continues ``p[i]``; a
        callable ``f(lam)`` returns the whole parameter array at ``lam``.
    start, end : float, the parameter interval (``start != end``, finite); it must
        contain ``event.value``, and the new branch is followed until it leaves it.
    period : float > 0 or callable ``f(lam)`` returning the forcing period at ``lam``.
    n_steps : int >= 1, RK4 steps per forcing period (the new orbit takes
        ``2 k n_steps``).
    k : int >= 1, the periods of the old orbit (the new one has ``2 k``; default 1).
    t0 : float, section time (default 0.0).
    settings : ContinuationSettings, the step control and tolerances, as for
        :func:`continuation` (default ``ContinuationSettings()``). ``settings.ds`` is also
        the distance of the first point from the bifurcation along v; it is halved (down
        to ``settings.ds_min``) until that first corrector converges.
    bound : float > 0, divergence bound on |x_i| (default 1e8).
    switch : None or ``(C, d)``, switching surfaces ``C[j] . x = d[j]`` at whose crossings
        the RK4 steps are split and whose grazings are located (default None).

    Returns
    -------
    Branch
        of ``2 k``-periodic orbits (``k`` field ``2 k``), starting next to ``event``;
        empty with status "no doubled branch", "outside interval" or "step too small"
        when no new branch is found.

    Raises
    ------
    TypeError
        If ``rhs`` or ``jac`` is not a numba function, ``parameter`` is neither an int nor
        a callable, ``settings`` is not a :class:`ContinuationSettings`, an argument has
        the wrong type, or ``switch`` is not None or a pair of real arrays.
    ValueError
        If ``parameter`` is an index outside ``0 <= i < len(p)``, ``start == end`` or
        either is not finite, ``period`` (or ``period(lam)``) or ``bound`` is not > 0,
        ``n_steps`` or ``k`` is < 1, ``t0`` is not finite, ``p`` is not 1-D, ``switch``
        has the wrong shapes or non-finite values, ``event`` is not an :class:`Event` of
        kind "period-doubling", ``event.x`` is not finite, or ``event.value`` lies
        outside the interval.
    """
    if not isinstance(event, Event) or event.kind != "period-doubling":
        raise ValueError(f"event must be a period-doubling Event, got {event!r}")
    x = a.vector("event.x", event.x)
    settings = check_settings(settings)
    old = _problem(rhs, jac, p, parameter, period, n_steps, k, t0, settings, bound, switch,
                   x.size)
    new = _problem(rhs, jac, p, parameter, period, n_steps, 2 * old.k, t0, settings, bound,
                   switch, x.size)
    start, end = _interval(start, end)
    ds, ds_min = settings.ds, settings.ds_min
    lo, hi = min(start, end), max(start, end)
    lam = event.value
    if not lo <= lam <= hi:
        raise ValueError(f"the event's parameter value {lam!r} must lie between start and "
                         f"end [{lo!r}, {hi!r}]")
    n = x.size
    y_star = np.append(x, lam)
    r = old.evaluate(y_star)
    if r is None:
        return _empty(n, new.k, "no doubled branch")
    mu, V = np.linalg.eig(r[1])
    v = V[:, np.argmin(np.abs(mu + 1.0))].real
    tau0 = np.append(v / np.linalg.norm(v), 0.0)
    while True:
        res = new.correct(y_star + ds * tau0, tau0)
        if res is not None:
            break
        if ds <= ds_min:
            return _empty(n, new.k, "step too small")
        ds = max(ds / 2.0, ds_min)
    y, M, Gl, _ = res
    back = old.phi(y[:-1], y[-1])
    if back is None or np.max(np.abs(back - y[:-1])) <= 1e-3 * ds:
        return _empty(n, new.k, "no doubled branch")
    tau = _tangent(M, Gl, tau0)
    if tau is None:
        return _empty(n, new.k, "no doubled branch")
    if not lo <= y[-1] <= hi:
        return _empty(n, new.k, "outside interval")
    return _follow(new, y, M, Gl, tau, lo, hi, settings, ds)


def _follow(prob, y, M, Gl, tau, lo, hi, settings, ds):
    """Returns the :class:`Branch` followed from the point ``y`` (monodromy ``M``,
    parameter derivative ``Gl``, unit tangent ``tau``) with the first step ``ds`` until
    the parameter leaves ``[lo, hi]`` (see :func:`continuation`)."""
    ds_min, ds_max, max_points = settings.ds_min, settings.ds_max, settings.max_points
    event_tol, jump_tol = settings.event_tol, settings.jump_tol
    mu = prob.multipliers(M)
    points = [(y, mu, tau, prob.psi(y, mu))]
    events = []
    status = "max points"
    while len(points) < max_points:
        y_a, mu_a, tau_a, psi_a = points[-1]
        res = prob.correct(y_a + ds * tau_a, tau_a)
        if res is not None:
            y_b, M_b, Gl_b, it = res
            tau_b = _tangent(M_b, Gl_b, tau_a)
            # a tangent turned by more than ~25 degrees: the step may have jumped branches
            if tau_b is None or tau_b @ tau_a < 0.9:
                res = None
        if res is None:
            if ds <= ds_min:
                status = "step too small"
                break
            ds = max(ds / 2.0, ds_min)
            continue
        done = not lo <= y_b[-1] <= hi
        if done:
            # the parameter left the interval: correct at the boundary value instead
            lam_b = hi if y_b[-1] > hi else lo
            f = (lam_b - y_a[-1]) / (y_b[-1] - y_a[-1])
            x_b = y_a[:-1] + f * (y_b[:-1] - y_a[:-1])
            st, x_b = prob.fix(x_b, lam_b, prob.max_iter)
            r = prob.evaluate(np.append(x_b, lam_b)) if st == "converged" else None
            tau_b = None if r is None else _tangent(r[1], r[2], tau_a)
            if tau_b is None:
                if ds <= ds_min:
                    status = "step too small"
                    break
                ds = max(ds / 2.0, ds_min)
                continue
            y_b = np.append(x_b, lam_b)
            _, M_b, Gl_b = r
        mu_b = prob.multipliers(M_b)
        psi_b = prob.psi(y_b, mu_b)
        events.extend(_locate(prob, y_a, tau_a, psi_a, y_b, tau_b, psi_b, len(points) - 1,
                              event_tol))
        points.append((y_b, mu_b, tau_b, psi_b))
        if done:
            status = "completed"
            break
        if it <= 3:
            ds = min(ds * 1.3, ds_max)
    values = np.array([pt[0][-1] for pt in points])
    xs = np.array([prob.section(pt[0][:-1]) for pt in points])
    mus = np.array([pt[1] for pt in points])
    stable = np.all(np.abs(mus) < 1.0, axis=1)
    zeros = tuple(e for e in events if e.residual <= jump_tol)
    jumps = tuple(e for e in events if e.residual > jump_tol)
    ext = None
    if prob.switch is not None:
        ext = np.array([pt[3][3:].reshape(-1, 2) for pt in points])
    return Branch(values, xs, mus, stable, zeros, status, prob.k, jumps, ext)


def _locate(prob, y_a, tau_a, psi_a, y_b, tau_b, psi_b, index, event_tol):
    """Returns the events between two consecutive branch points (test function values
    ``psi_a``, ``psi_b``), each located by the Illinois method on the arclength
    coordinate s of the step from ``y_a`` along ``tau_a`` (the hyperplanes
    tau_a . (y - y_a) = s sweep the segment)."""
    s_b = float(tau_a @ (y_b - y_a))
    out = []
    for j in range(psi_a.size):
        if not psi_a[j] * psi_b[j] < 0.0:
            continue
        found = _illinois(prob, y_a, tau_a, j, 0.0, psi_a[j], s_b, psi_b[j], event_tol)
        if found is None:
            continue
        y, mu, f = found
        s = float(tau_a @ (y - y_a))
        x = prob.section(y[:-1]).copy()
        if j >= 3:
            out.append((s, Event("grazing", float(y[-1]), x, mu, index, abs(f),
                                 (j - 3) // 2, "min" if (j - 3) % 2 == 0 else "max")))
            continue
        if j == 0:
            kind = "fold" if tau_a[-1] * tau_b[-1] < 0.0 else "branch-point"
        elif j == 1:
            kind = "period-doubling"
        else:
            if not _is_torus(mu, 1e-6):
                continue
            kind = "neimark-sacker"
        out.append((s, Event(kind, float(y[-1]), x, mu, index, _residual(kind, mu))))
    # in branch order: by the arclength coordinate of the step
    out.sort(key=lambda se: se[0])
    return [e for _, e in out]


def _illinois(prob, y_a, tau_a, j, s0, f0, s1, f1, event_tol, max_eval=100):
    """Returns ``(y, mu, psi_j)`` at the zero of test function ``j`` in s in (s0, s1), or
    None if a corrector fails. Illinois method (Dowell & Jarratt 1971): regula falsi whose
    retained end's value is halved each time that end is kept: bracketing, superlinear."""
    best = None
    for _ in range(max_eval):
        s = s1 - f1 * (s1 - s0) / (f1 - f0)
        if not min(s0, s1) < s < max(s0, s1):
            s = 0.5 * (s0 + s1)
        res = prob.correct(y_a + s * tau_a, tau_a)
        if res is None:
            return None
        y, M, _, _ = res
        mu = prob.multipliers(M)
        f = prob.psi(y, mu)[j]
        best = (y, mu, f)
        if f == 0.0:
            return best
        if f * f1 < 0.0:
            s0, f0 = s1, f1
        else:
            f0 *= 0.5
        s1, f1 = s, f
        if abs(s1 - s0) <= event_tol:
            return best
    return best
