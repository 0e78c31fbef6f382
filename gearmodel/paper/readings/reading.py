"""One reading judged: the diagrams the claims read, computed with the reading's
parameters on its own frequency axis (:class:`ReadingInputs`), and its :class:`Score`.

:func:`score` judges a reading with the scorecard's own judges under the rules the search
is judged under (:data:`RULES`, the version :data:`gearmodel.paper.claims.V1` the
committed file was judged under): it builds the diagrams the claims read (the baseline,
k_w, Coulomb and smoothed-Coulomb cases of :mod:`gearmodel.paper.cases`, each with the
reading's parameters), fits the reading's own frequency axis by the grid-cell rule (its
first period-4 grid point onto 163.3, :func:`gearmodel.paper.study.grid_cell_omega_ref`;
without one the named fallback :data:`AXIS_FALLBACK`, counted per reading) and calls every
claim's judge of :data:`gearmodel.paper.claims.CLAIMS`, the same functions the scorecard
calls.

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
from .. import cases, claims, study
from .result import CODES, NOT_JUDGED, SECTIONS
from .space import _complete, params

#: the sweeps of a search reading: 300 frequencies over the book's range, 32 section
#: points (periods up to 13 seen twice), exponents over 300 mesh periods after 200; the
#: transient is the reading's own. Passage-time cases: a fifth of the frequencies.
GRID = cases.Settings(n_omega=300, n_transient=2000, n_points=32, lyap_transient=200,
                      lyap_periods=300)
TPASS = cases.Settings(n_omega=61, n_transient=600, n_points=32, lyap_transient=100,
                       lyap_periods=200)


#: the rules the search is judged under (the committed file records their version)
RULES = claims.V1
#: the axis rule of the search and its fallback without a period-4 grid point (the value
#: GearParams.omega_ref had when the committed file was judged)
AXIS_RULE = study.GRID_CELL
AXIS_FALLBACK = study.GRID_CELL_FALLBACK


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
        The axis without a period-4 grid point (default :data:`AXIS_FALLBACK`);
        ``axis_source`` says which the reading got.
    """

    def __init__(self, reading, grid=None, tpass=None, fallback=AXIS_FALLBACK):
        self.reading = _complete(reading)
        self.quick = False
        self.p = params(self.reading)
        ntr = int(self.reading["n_transient"])
        g = grid or GRID
        t = tpass or TPASS
        self._settings = {"main": dataclasses.replace(g, n_transient=ntr),
                          "tpass": dataclasses.replace(t, n_transient=min(ntr, t.n_transient))}
        self.x0 = None if self.reading["x0"] == "paper" else np.zeros_like(PAPER_X0)
        self._diagrams = {}
        self.ref = 1.0
        base = self._compute("baseline", "main")
        self.ref, self.w4, self.axis_source = study.grid_cell_omega_ref(base, fallback)
        self._diagrams[("baseline", "main")] = dataclasses.replace(base, omega_ref=self.ref)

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
    (:data:`CODES`, -1 not judged), the fitted ``omega_ref``, the reading and whether the
    axis is the fallback (no period-4 grid point)."""
    reading: dict
    codes: np.ndarray
    omega_ref: float
    fallback: bool = False

    @property
    def held(self):
        """Returns the number of judged claims that hold (reproduced, or qualitatively).

        Returns
        -------
        int
        """
        return int(np.sum((self.codes == 1) | (self.codes == 2)))


def score(reading, sections=("3.1", "3.2", "3.3"), grid=None, tpass=None, inputs=None,
          rules=RULES):
    """Returns the :class:`Score` of one reading: every claim of ``sections`` judged by
    its scorecard judge on the reading's diagrams, under ``rules``.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES` (missing names take their default).
    sections : sequence of str, optional
        Keys of :data:`SECTIONS` (default all three).
    grid, tpass : gearmodel.paper.cases.Settings, optional
        The sweeps (default :data:`GRID`, :data:`TPASS`).
    inputs : ReadingInputs, optional
        Diagrams already computed for this reading (the book reuses them for figures).
    rules : Rules, optional
        Default :data:`RULES` (the search's, whose version the file records).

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
    inputs = inputs or ReadingInputs(reading, grid, tpass)
    ids = [c for s in sections for c in SECTIONS[s]]
    codes = np.full(len(claims.CLAIMS), NOT_JUDGED, dtype=np.int8)
    with warnings.catch_warnings():
        # a reading that diverges at every frequency leaves all-NaN amplitudes: the
        # judges then say "not reproduced", numpy's warning adds nothing
        warnings.simplefilter("ignore", RuntimeWarning)
        for j, (cid, claim) in enumerate(claims.CLAIMS.items()):
            if cid in ids:
                codes[j] = CODES[claims.judge(claim, inputs, rules).verdict]
    return Score(inputs.reading, codes, float(inputs.ref),
                 getattr(inputs, "axis_source", study.GRID_CELL) == study.FALLBACK)
