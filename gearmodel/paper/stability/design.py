"""The design of the stability study: the numerical settings every claim is judged again
under (:class:`Variant`, :data:`DESIGN`), and the diagram of a case under one of them
(:func:`diagram`).

A variant changes every diagram that :class:`gearmodel.paper.claims.Inputs` serves: the
frequency grid (2n - 1 frequencies, the same ends), the transients (the section's and
the exponent's, both doubled), the section points, the RK4 step (halved) or the scheme
(every step split at the dead-zone crossings, :mod:`.split`), and the initial state (the
paper's, rest, or a state of the basin box of the scenario chapter). What a variant
cannot apply to raises :class:`NotRun`, so that its verdict is counted as not run and
never silently the book's: the section-3.4 measurements (R1-R3,
:mod:`gearmodel.paper.perturbation`) run at fixed frequencies under the transient, point,
step and initial-state variants (R3's noisy diagrams not from other initial states), and
the split scheme, which takes no perturbed model, runs on the baseline diagram
alone (on the book's whole grid; its variational equations make it the study's dearest
diagram, so the other cases keep the sweeps' lanes).
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from ...dynamics import checks
from ...model.params import PAPER_X0
from ...services import cache
from .. import study
from ..perturbation import Numerics

#: the basin box of the scenario chapter: (delta, delta') = components 8 and 9
BOX = ((0.5, 1.6), (-0.6, 0.6))
#: how many initial states are drawn from :data:`BOX` (a power of two: a balanced Sobol set)
N_BOX = 8
#: the root seed of the scrambled Sobol draw of the initial states
SEED = 20261223
#: the scheme names
SCHEMES = ("rk4", "split")


class NotRun(Exception):
    """A variant that cannot apply to an input: the verdicts that need it are "not run"."""


@dataclass(frozen=True)
class Variant:
    """One numerical setting of the study: factors on the book's grid, transients and
    section points, a divisor of the step, the scheme, and the initial state (None: the
    paper's)."""
    name: str
    grid: int = 1
    transient: int = 1
    points: int = 1
    step: int = 1
    scheme: str = "rk4"
    x0: tuple = None
    every: int = 1

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"name must be a non-empty str, got {self.name!r}")
        for f in ("grid", "every"):
            try:
                checks.integer(f, getattr(self, f), 1)
            except TypeError as exc:
                raise ValueError(str(exc)) from None
        # the transient, points, step and x0 are validated (x0 made a tuple) once, by
        # the Numerics they form
        object.__setattr__(self, "x0", self.numerics().x0)
        if self.scheme not in SCHEMES:
            raise ValueError(f"scheme must be one of {', '.join(SCHEMES)}; got "
                             f"{self.scheme!r}")
        if self.every > 1 and self.grid > 1:
            raise ValueError("every and grid cannot both refine/thin the grid")

    def numerics(self):
        """Returns the variant's transient, points, step and initial state as the
        :class:`gearmodel.paper.perturbation.Numerics` of the section-3.4 runs.

        Returns
        -------
        gearmodel.paper.perturbation.Numerics

        Raises
        ------
        ValueError
            If a factor is not an integer >= 1 or ``x0`` is not None or 10 finite numbers.
        """
        return Numerics(transient=self.transient, points=self.points, step=self.step,
                        x0=self.x0)

    @property
    def is_book(self):
        """Returns whether this variant is the book's own settings.

        Returns
        -------
        bool
        """
        return (self.grid, self.transient, self.points, self.step, self.every,
                self.scheme, self.x0) == (1, 1, 1, 1, 1, "rk4", None)

    def settings(self, s):
        """Returns the sweep settings ``s`` under this variant.

        Parameters
        ----------
        s : gearmodel.paper.cases.Settings
            The book's settings of a sweep kind.

        Returns
        -------
        gearmodel.paper.cases.Settings
            The grid with ``grid * (n - 1) + 1`` (or ``(n - 1) // every + 1``)
            frequencies between the same ends, the transients times ``transient``, the
            section points times ``points``.
        """
        n = (s.n_omega - 1) * self.grid + 1 if self.every == 1 else \
            (s.n_omega - 1) // self.every + 1
        return dataclasses.replace(s, n_omega=n, n_transient=s.n_transient * self.transient,
                                   lyap_transient=s.lyap_transient * self.transient,
                                   n_points=s.n_points * self.points)

    def diagram(self, case, s, omega_ref, lyapunov=True):
        """Returns :func:`diagram` of ``case`` under this variant (the method
        :class:`gearmodel.paper.claims.Inputs` calls).

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.study.CASES`.
        s : gearmodel.paper.cases.Settings
            The book's settings of the sweep kind.
        omega_ref : float
            The scale of the paper's axis.
        lyapunov : bool, optional
            Also compute the exponent curve (default True).

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        return diagram(case, s, self, omega_ref, lyapunov)

    def not_run(self, what):
        """Raises :class:`NotRun`: ``what`` cannot run under this variant.

        Parameters
        ----------
        what : str
            What cannot run, and why.

        Returns
        -------
        None
        """
        raise NotRun(f"{what}: not run under {self.name!r}")

    def describe(self):
        """Returns what this variant changes, in words.

        Returns
        -------
        str
        """
        bits = []
        if self.grid > 1:
            bits.append(f"{self.grid}x the frequencies")
        if self.every > 1:
            bits.append(f"every {self.every}th frequency")
        if self.transient > 1:
            bits.append(f"{self.transient}x the transients")
        if self.points > 1:
            bits.append(f"{self.points}x the section points")
        if self.step > 1:
            bits.append(f"h/{self.step}")
        if self.scheme == "split":
            bits.append("steps split at the dead-zone crossings (baseline only)")
        if self.x0 is not None:
            x = self.x0
            bits.append("from rest" if not any(x) else
                        f"from delta = {x[8]:.3f}, delta' = {x[9]:.3f}")
        return ", ".join(bits) or "the book's settings"


def box_states(n=N_BOX, seed=SEED):
    """Returns ``n`` initial states drawn from the basin box :data:`BOX` by a scrambled
    Sobol sequence (``scipy.stats.qmc``, seeded): (delta, delta') from the box, the other
    components the paper's.

    Parameters
    ----------
    n : int
        States, >= 1.
    seed : int
        Seed of the scrambling, >= 0.

    Returns
    -------
    numpy.ndarray, shape (n, 10)
    """
    from scipy.stats import qmc
    n = checks.integer("n", n, 1)
    seed = checks.integer("seed", seed, 0)
    u = qmc.Sobol(2, scramble=True, seed=seed).random(n)
    lo, hi = np.array([b[0] for b in BOX]), np.array([b[1] for b in BOX])
    x = np.tile(PAPER_X0, (n, 1))
    x[:, 8:10] = qmc.scale(u, lo, hi)
    return x


def _design():
    base = [Variant("book"), Variant("grid 2x", grid=2), Variant("transient 2x", transient=2),
            Variant("points 2x", points=2), Variant("h/2", step=2),
            Variant("split step", scheme="split"),
            Variant("rest", x0=(0.0,) * 10)]
    return tuple(base + [Variant(f"box {i + 1}", x0=tuple(x))
                         for i, x in enumerate(box_states())])


#: the design: the book's settings first, then one change each
DESIGN = _design()
#: name -> Variant, of the design
BY_NAME = {v.name: v for v in DESIGN}


def variant(name):
    """Returns the :class:`Variant` of a name of the design.

    Parameters
    ----------
    name : str
        A key of :data:`BY_NAME`.

    Returns
    -------
    Variant
    """
    if name not in BY_NAME:
        raise ValueError(f"unknown variant {name!r}; known: {', '.join(BY_NAME)}")
    return BY_NAME[name]


def diagram(case, s, v, omega_ref, lyapunov=True):
    """Returns the :class:`gearmodel.paper.study.Diagram` of ``case`` under the book's
    settings ``s`` changed by the variant ``v`` (cached).

    Parameters
    ----------
    case : str
        A key of :data:`gearmodel.paper.study.CASES`.
    s : gearmodel.paper.cases.Settings
        The book's settings of the sweep kind (``v`` changes them).
    v : Variant
    omega_ref : float
        The scale of the paper's axis.
    lyapunov : bool, optional
        Also compute the exponent curve (default True; False for the noisy diagrams of
        claim R3, whose regimes are judged from the section points alone).

    Returns
    -------
    gearmodel.paper.study.Diagram

    Raises
    ------
    NotRun
        The split scheme on any case but the baseline.
    """
    sv = v.settings(s)
    if v.is_book:
        return study.diagram(case, s, lyapunov=lyapunov, omega_ref=omega_ref)
    p = study.case_params(case)
    h = study.step(case, sv, p) / v.step
    if v.scheme == "split":
        if case != "baseline":
            raise NotRun(f"the split step runs on the baseline only, not {case!r}")
        from .split import split_diagram
        bif, curve = split_diagram(p, sv, h, v.x0)
    elif not lyapunov:
        bif, curve = cache.bifurcation(p, sv.omegas, sv.n_transient, sv.n_points, h_max=h,
                                       seed=sv.seed if p.perturbed else None, x0=v.x0,
                                       engine=study.ENGINE), None
    else:
        bif, curve = cache.bifurcation_and_lyapunov(
            p, sv.omegas, sv.n_transient, sv.n_points, sv.lyap_transient, sv.lyap_periods,
            h_max=h, seed=sv.seed if p.perturbed else None, x0=v.x0, engine=study.ENGINE)
    regimes = bif.regimes(None if curve is None else curve.lam,
                          chaos_threshold=study.CHAOS_THRESHOLD)
    return study.Diagram(case, bif, curve, regimes, omega_ref or p.omega_ref)
