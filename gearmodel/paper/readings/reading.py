"""One reading judged: the diagrams the claims read, computed with the reading's
parameters on its own frequency axis (:class:`ReadingInputs`), and its :class:`Score`.

:func:`score` judges a reading with the scorecard's own judges under given rules (default
:data:`RULES`, the book's V2; a search file records its version and is judged again under
it): it builds the diagrams the claims read (the baseline, k_w, Coulomb and
smoothed-Coulomb cases of :mod:`gearmodel.paper.cases`, each with the reading's
parameters), fits the reading's own frequency axis by the axis rule of the rules' version
(:mod:`.axes`: V1 the grid-cell rule with its named fallback :data:`AXIS_FALLBACK`; V2 the
located fold of the reading's own period-4 orbit, else its most favourable scale of the
band, "profiled"; the source stored per reading) and calls every claim's judge of
:data:`gearmodel.paper.claims.CLAIMS`, the same functions the scorecard calls.

The claims of section 3.1 (B1-B8, X1) need one diagram; those of 3.2 and 3.3 (K1-K3,
C1-C4, S1-S3) need seven more, three of them with a passage-time friction that needs a ten
times smaller step (the sweeps :data:`GRID` and :data:`TPASS`). The claims of section 3.4
(R1-R3: the effect of noise on a period-1 orbit) are not searched: they hold under the
default reading already (the scorecard), and no reading here is about noise.
"""

import dataclasses
import warnings
from dataclasses import dataclass

import numpy as np

from ... import api
from ...model.params import PAPER_X0, GearParams
from .. import axis, cases, claims, study
from . import axes
from .result import CODES, NOT_JUDGED, SECTIONS
from .space import _complete, params

#: the sweeps of a search reading: 300 frequencies over the book's range, 32 section
#: points (periods up to 13 seen twice), exponents over 300 mesh periods after 200; the
#: transient is the reading's own. Passage-time cases: a fifth of the frequencies.
GRID = cases.Settings(n_omega=300, n_transient=2000, n_points=32, lyap_transient=200,
                      lyap_periods=300)
TPASS = cases.Settings(n_omega=61, n_transient=600, n_points=32, lyap_transient=100,
                       lyap_periods=200)


#: the rules a new search is judged under (a file records its own version)
RULES = claims.V2
#: the axis rule of those rules (:data:`.axes.RULE_OF`)
AXIS_RULE = axes.RULE_OF[RULES.version]
#: the grid-cell rule's fallback without a period-4 grid point (the value
#: GearParams.omega_ref had when the V1 file was judged)
AXIS_FALLBACK = study.GRID_CELL_FALLBACK
#: the basin grid per side of a reading's axis locator: the book's locator
#: (:func:`gearmodel.paper.axis.located`) on a coarser basin picture than its 80 x 80
BASINS = 8


def _case_changes(case):
    """Returns the fields in which ``case`` differs from the paper's parameters (k_w,
    friction, t_pass), to apply on top of a reading."""
    base, cp = GearParams.paper(), cases.lookup(case).params
    return {f.name: getattr(cp, f.name) for f in dataclasses.fields(GearParams)
            if getattr(cp, f.name) != getattr(base, f.name)}


class ReadingInputs:
    """What the claims are judged on for one reading: the diagrams of the scorecard's
    cases with the reading's parameters, on the reading's own fitted axis (the interface
    of :class:`gearmodel.paper.claims.Inputs`, so the scorecard's judges run unchanged).

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES`.
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps of the mesh-synchronous and the passage-time cases (default
        :data:`GRID`, :data:`TPASS`); the transient is the reading's ``n_transient``
        (at most ``tpass.n_transient`` for the passage-time cases).
    fallback : float, optional
        The grid-cell rule's axis without a period-4 grid point (default
        :data:`AXIS_FALLBACK`).
    axis_rule : {"located fold", "grid cell"}, optional
        How the axis is fitted (:mod:`.axes`; default :data:`AXIS_RULE`). "located fold"
        sets ``axis_fit`` (the book's locator, :func:`gearmodel.paper.axis.located`, on
        a :data:`BASINS` x :data:`BASINS` basin picture, then the baseline diagram's
        period-4 cells); without a fold ``axis_source`` is "none" and ``ref`` NaN until
        :meth:`set_axis` (:func:`score` profiles it). "grid cell" sets no ``axis_fit``
        (claim B1 then reads the grid-cell fit, as when the V1 file was judged).
        ``axis_source`` says which axis the reading got.
    """

    def __init__(self, reading, grid=None, tpass=None, fallback=AXIS_FALLBACK,
                 axis_rule=AXIS_RULE):
        if axis_rule not in axes.SOURCES:
            raise ValueError(f"axis_rule must be one of {', '.join(axes.SOURCES)}, got "
                             f"{axis_rule!r}")
        self.reading = _complete(reading)
        self.quick = False
        self.p = params(self.reading)
        ntr = int(self.reading["n_transient"])
        g = grid or GRID
        t = tpass or TPASS
        self._settings = {"main": dataclasses.replace(g, n_transient=ntr),
                          "tpass": dataclasses.replace(t, n_transient=min(ntr, t.n_transient))}
        self.x0 = None if self.reading["x0"] == "paper" else np.zeros_like(PAPER_X0)
        self._diagrams, self._tori = {}, {}
        self.axis_rule = axis_rule
        self.ref = 1.0
        base = self._compute("baseline", "main")
        if axis_rule == axes.GRID_CELL:
            self.ref, self.w4, self.axis_source = study.grid_cell_omega_ref(base, fallback)
            self._diagrams[("baseline", "main")] = dataclasses.replace(base,
                                                                       omega_ref=self.ref)
        else:
            self._diagrams[("baseline", "main")] = base
            fit = axis.located(self.case_params("baseline"), False, base, grid=BASINS)
            self.set_axis(fit)

    def set_axis(self, fit):
        """Sets the reading's axis to ``fit`` (its value, its source; the diagrams already
        computed moved onto it).

        Parameters
        ----------
        fit : gearmodel.paper.axis.AxisFit
            Source "located fold", "profiled" or "none" (then ``ref`` is NaN).

        Returns
        -------
        None
        """
        self.axis_fit, self.ref, self.w4 = fit, float(fit.value), float(fit.w_event)
        self.axis_source = fit.source
        self._diagrams = {k: dataclasses.replace(d, omega_ref=self.ref)
                          for k, d in self._diagrams.items()}

    def torus_check(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.tori.TorusCheck` of the reading's diagram of
        ``case`` (the second check of its "quasi-periodic" frequencies, on the diagram's
        own transient, step and initial state; computed once, its runs in the results
        cache).

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.cases.CASES`.
        kind : {"main", "tpass"}

        Returns
        -------
        gearmodel.paper.tori.TorusCheck
        """
        from .. import tori
        key = (case, kind)
        if key not in self._tori:
            d, s, p = self.diagram(case, kind), self._settings[kind], self.case_params(case)
            self._tori[key] = tori.check(d, p, s, study.step(case, s, p), x0=self.x0)
        return self._tori[key]

    def case_params(self, case):
        """Returns the GearParams of ``case`` under this reading.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.cases.CASES`.

        Returns
        -------
        GearParams
            The reading's parameters with the case's own changes (k_w, friction, t_pass).
        """
        return self.p.replace(**_case_changes(case))

    def _compute(self, case, kind):
        p = self.case_params(case)
        s = self._settings[kind]
        h = study.step(case, s, p)
        # one run of the lanes for both (the exponent's fiducial is the diagram's)
        bif, curve = api.bifurcation_and_lyapunov(p, s.omegas, s.n_transient, s.n_points,
                                                  s.lyap_transient, s.lyap_periods, h_max=h,
                                                  x0=self.x0)
        regimes = bif.regimes(curve.lam, chaos_threshold=study.CHAOS_THRESHOLD)
        return study.Diagram(case, bif, curve, regimes, self.ref)

    def diagram(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.study.Diagram` of ``case`` on the reading's
        axis, computed on first use.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.cases.CASES`.
        kind : {"main", "tpass"}
            The sweep: :data:`GRID` or :data:`TPASS`.

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            self._diagrams[key] = self._compute(case, kind)
        return self._diagrams[key]


class CachedReadingInputs(ReadingInputs):
    """:class:`ReadingInputs` whose sweeps come from the on-disk results cache
    (:mod:`gearmodel.services.cache`, keyed by parameters, settings and code version): the
    book recomputes its best readings once per code version, not at every build. The
    search itself does not cache the diagrams (a thousand readings would fill the disk);
    it caches each reading's verdicts."""

    def _compute(self, case, kind):
        from ...services import cache
        p = self.case_params(case)
        s = self._settings[kind]
        h = study.step(case, s, p)
        bif, curve = cache.bifurcation_and_lyapunov(p, s.omegas, s.n_transient, s.n_points,
                                                    s.lyap_transient, s.lyap_periods,
                                                    h_max=h, x0=self.x0)
        regimes = bif.regimes(curve.lam, chaos_threshold=study.CHAOS_THRESHOLD)
        return study.Diagram(case, bif, curve, regimes, self.ref)


@dataclass(frozen=True)
class Score:
    """One reading's verdicts: ``codes`` over :data:`gearmodel.paper.claims.CLAIMS`
    (:data:`CODES`, -1 not judged), the axis scale ``omega_ref``, the reading and where
    its axis came from (``axis_source``, :data:`.axes.SOURCES`)."""
    reading: dict
    codes: np.ndarray
    omega_ref: float
    axis_source: str = axes.GRID_CELL

    @property
    def fallback(self):
        """Returns whether the axis is the grid-cell rule's fallback.

        Returns
        -------
        bool
        """
        return self.axis_source == axes.FALLBACK

    @property
    def held(self):
        """Returns the number of judged claims that hold (reproduced, or qualitatively).

        Returns
        -------
        int
        """
        return int(np.sum((self.codes == 1) | (self.codes == 2)))


def score(reading, sections=("3.1", "3.2", "3.3"), grid=None, tpass=None, inputs=None,
          rules=RULES, profile=None):
    """Returns the :class:`Score` of one reading: every claim of ``sections`` judged by
    its scorecard judge on the reading's diagrams, under ``rules``, on the axis of the
    rules' axis rule (:data:`.axes.RULE_OF`): without a located fold (rule "located
    fold") at the most favourable scale of ``profile`` for these claims
    (:func:`.axes.profile`).

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES` (missing names take their default).
    sections : sequence of str, optional
        Keys of :data:`SECTIONS` (default all three).
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).
    inputs : ReadingInputs, optional
        Diagrams already computed for this reading (the book reuses them for figures),
        with the axis rule of ``rules``.
    rules : Rules or str, optional
        Rules or a version name (default :data:`RULES`; a file records its version).
    profile : Profile, optional
        The scales profiled (default :func:`.axes.book_profile`).

    Returns
    -------
    Score

    Raises
    ------
    ValueError
        If a section is unknown, or as :func:`params`.
    """
    for s in sections:
        if s not in SECTIONS:
            raise ValueError(f"sections must be among {', '.join(SECTIONS)}; got {s!r}")
    rules = claims.rules_of(rules) if isinstance(rules, str) else rules
    rule = axes.RULE_OF.get(rules.version, AXIS_RULE)
    inputs = inputs or ReadingInputs(reading, grid, tpass, axis_rule=rule)
    ids = [c for s in sections for c in SECTIONS[s]]
    codes = np.full(len(claims.CLAIMS), NOT_JUDGED, dtype=np.int8)
    with warnings.catch_warnings():
        # a reading that diverges at every frequency leaves all-NaN amplitudes: the
        # judges then say "not reproduced", numpy's warning adds nothing
        warnings.simplefilter("ignore", RuntimeWarning)
        if getattr(inputs, "axis_source", None) == "none":
            prof = axes.book_profile() if profile is None else profile
            inputs.set_axis(axes.profiled_fit(axes.profile(inputs, ids, rules, prof)))
        for j, (cid, claim) in enumerate(claims.CLAIMS.items()):
            if cid in ids:
                codes[j] = CODES[claims.judge(claim, inputs, rules).verdict]
    return Score(inputs.reading, codes, float(inputs.ref),
                 getattr(inputs, "axis_source", axes.GRID_CELL))
