"""Where a continued branch changes stability and by which multiplier
(:func:`stability_changes`), the critical multiplier of a transition
(:func:`critical_multiplier`) and the largest multiplier modulus along a branch
(:func:`largest_modulus`).

A smooth bifurcation moves a multiplier continuously across the unit circle; at a
grazing the map is non-smooth (the orbit touches a clearance boundary, the Jacobian
jumps), so a multiplier can jump across |mu| = 1 between two close branch points with no
smooth event between them. :func:`stability_changes` tells the two apart by the event
located in the bracketing step and by the jump of the modulus."""

from dataclasses import dataclass

import numpy as np


def largest_modulus(br):
    """Returns the largest multiplier modulus |mu| at each point of a branch.

    Parameters
    ----------
    br : OrbitBranch
        A continued branch (:func:`gearmodel.orbits.continuation`); its
        ``multipliers`` (n, 10) are read.

    Returns
    -------
    numpy.ndarray, shape (n,)
    """
    mu = np.asarray(br.multipliers)
    return np.abs(mu).max(axis=1) if mu.size else np.empty(0)


def multiplier_kind(mu, tol=1e-6):
    """Returns the kind of a multiplier: "real +", "real -" or "complex pair".

    Parameters
    ----------
    mu : complex
    tol : float >= 0
        The largest |Im mu| / |mu| still read as real (default 1e-6).

    Returns
    -------
    str
    """
    if tol < 0:
        raise ValueError(f"tol must be >= 0, got {tol!r}")
    mu = complex(mu)
    if abs(mu.imag) <= tol * max(abs(mu), 1e-300):
        return "real +" if mu.real >= 0 else "real -"
    return "complex pair"


#: the multiplier each kind of smooth transition puts on the unit circle
_TARGET = {"fold": 1.0, "branch-point": 1.0, "period-doubling": -1.0}


def critical_multiplier(event):
    """Returns ``(mu, mu_mesh, modulus, turns)``: the critical multiplier of a transition
    (of the map over the branch's section period), its principal root per mesh period,
    its modulus and the root's angle in turns per mesh period (in [0, 0.5]).

    The critical multiplier is the one nearest +1 at a fold or branch point, nearest -1
    at a period doubling (of the map over the event's section period), the one nearest
    the unit circle with positive imaginary part at a Neimark–Sacker point, and the
    largest one at a grazing (the map has no smooth critical multiplier there).

    Parameters
    ----------
    event : BranchEvent
        With ``kind``, ``multipliers`` and ``multipliers_per_mesh_period``.

    Returns
    -------
    (complex, complex, float, float)
    """
    mu = np.asarray(event.multipliers)
    per = np.asarray(event.multipliers_per_mesh_period)
    if event.kind in _TARGET:
        i = int(np.argmin(np.abs(mu - _TARGET[event.kind])))
    elif event.kind == "neimark-sacker":
        score = np.abs(np.abs(mu) - 1.0) + np.where(mu.imag > 0, 0.0, 1.0)
        i = int(np.argmin(score))
    else:
        i = int(np.argmax(np.abs(mu)))
    m = complex(per[i])
    return complex(mu[i]), m, abs(mu[i]), abs(np.angle(m)) / (2 * np.pi)


@dataclass(frozen=True)
class StabilityChange:
    """A change of stability of a branch between its points ``index`` and
    ``index + 1`` (parameter values ``lo`` < ``hi``, in the branch's order ``before``
    -> ``after``): ``gained`` (stable after), the largest multiplier before and after
    (``mu_before``, ``mu_after``, of the branch's map) and its kind (``kind_before``,
    ``kind_after``: :func:`multiplier_kind`), ``event`` (the smooth transition located in
    the step, None without one), ``grazing`` (a grazing located in the step, None
    without one) and ``smooth`` (a fold, period doubling or Neimark–Sacker point lies in
    the step: the multiplier crossed continuously)."""
    index: int
    before: float
    after: float
    gained: bool
    mu_before: complex
    mu_after: complex
    kind_before: str
    kind_after: str
    event: object
    grazing: object
    smooth: bool

    @property
    def lo(self):
        """Returns the step's lower parameter value.

        Returns
        -------
        float
        """
        return min(self.before, self.after)

    @property
    def hi(self):
        """Returns the step's upper parameter value.

        Returns
        -------
        float
        """
        return max(self.before, self.after)


def event_steps(br):
    """Returns, for each event of a branch, the index i of the step (points i, i + 1)
    it lies in: the step whose segment in (x, parameter) is nearest the event's point
    (an event at a fold lies beyond both ends of its step in the parameter, so the
    parameter alone cannot place it).

    Parameters
    ----------
    br : OrbitBranch

    Returns
    -------
    list of int
    """
    y = np.column_stack([np.asarray(br.x, float), np.asarray(br.values, float)])
    if len(y) < 2:
        return [0 for _ in br.events]
    a, d = y[:-1], np.diff(y, axis=0)
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    out = []
    for e in br.events:
        q = np.append(np.asarray(e.x, float), e.value)
        t = np.clip(np.einsum("ij,ij->i", q - a, d) / dd, 0.0, 1.0)
        out.append(int(np.argmin(np.linalg.norm(a + t[:, None] * d - q, axis=1))))
    return out


def stability_changes(br):
    """Returns the :class:`StabilityChange` of every step of a branch at which its
    stability changes, in the branch's order.

    Parameters
    ----------
    br : OrbitBranch
        ``values``, ``multipliers``, ``stable`` and ``events`` are read.

    Returns
    -------
    tuple of StabilityChange
    """
    st = np.asarray(br.stable, dtype=bool)
    mu = np.asarray(br.multipliers)
    w = np.asarray(br.values, dtype=float)
    steps = event_steps(br)
    out = []
    for i in np.nonzero(st[:-1] != st[1:])[0]:
        ev = [e for e, j in zip(br.events, steps) if j == i]
        smooth = [e for e in ev if e.kind in ("fold", "period-doubling", "neimark-sacker",
                                              "branch-point")]
        graze = [e for e in ev if e.kind == "grazing"]
        a = mu[i][np.argmax(np.abs(mu[i]))]
        b = mu[i + 1][np.argmax(np.abs(mu[i + 1]))]
        out.append(StabilityChange(int(i), float(w[i]), float(w[i + 1]), bool(st[i + 1]),
                                   complex(a), complex(b), multiplier_kind(a),
                                   multiplier_kind(b), smooth[0] if smooth else None,
                                   graze[0] if graze else None, bool(smooth)))
    return tuple(out)


def located_intervals(br):
    """Returns the intervals ``(a, b)`` of the continued parameter over which a branch
    is stable, each end at the transition located in the step where the stability
    changes (the smooth event, else a grazing in that step) and at the computed point
    only when the step holds neither (or at the branch's own end).

    Parameters
    ----------
    br : OrbitBranch

    Returns
    -------
    list of (float, float)
    """
    w = np.asarray(br.values, dtype=float)
    st = np.asarray(br.stable, dtype=bool)
    if not st.any():
        return []
    cuts = {c.index: c for c in stability_changes(br)}

    def edge(i, side):
        # side: the stable point's index on this side of the change at step i
        c = cuts[i]
        e = c.event if c.event is not None else c.grazing
        return float(e.value) if e is not None else float(w[side])

    out = []
    i = 0
    while i < st.size:
        if not st[i]:
            i += 1
            continue
        j = i
        while j + 1 < st.size and st[j + 1]:
            j += 1
        a = edge(i - 1, i) if i > 0 else float(w[i])
        b = edge(j, j) if j + 1 < st.size else float(w[j])
        out.append((min(a, b), max(a, b)))
        i = j + 1
    return out
