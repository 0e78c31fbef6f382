"""The rules as one value: :class:`Rules` (frozen, validated: thresholds, margins and the
rule choices, under a version string), the versions :data:`V1` (the rules the committed
search was judged under) and :data:`V2` (mended; the book's, :data:`BOOK`), the four
verdicts and the rules in words (:data:`RULES`).

Every judge takes a :class:`Rules`; nothing rewrites a module global to judge under other
thresholds (the robustness study, :mod:`gearmodel.paper.claims.robustness`, builds other
:class:`Rules` values). The chaos threshold's default is
:data:`gearmodel.paper.study.CHAOS_THRESHOLD`, the one the study's regimes are labelled at.
"""

import dataclasses
import math
from dataclasses import dataclass

from ..study import CHAOS_THRESHOLD

R, Q, N, U = ("reproduced", "reproduced qualitatively", "not reproduced", "not checkable")

#: the fields that are shares of a claim's frequencies, in (0, 1]
_SHARES = ("reproduced", "qualitative", "qualitative_interval")
#: the fields that are counts of grid points or of parts, and their least value
_COUNTS = {"nearby_run": 1, "sequence_misses": 0}
#: the rule choices and the values each may take (the first is :data:`V1`'s)
CHOICES = {
    # B3: what a "point count" is: any regime's number of distinct section points, or only
    # a settled periodic orbit's (period <= 32, Regime.period > 0)
    "count": ("any regime", "settled periodic"),
    # the nearby band: anywhere near the interval, or only for a box whose own grid shows
    # the claimed regime at least once
    "nearby": ("anywhere", "in the box"),
    # B6's "limit cycle (quasi-periodic)": the torus reading alone, or both readings judged
    # (a period-1 orbit of the flow, a torus) with the paper's gloss as the headline
    "limit_cycle": ("torus", "both readings"),
    # R2: one half holding is enough for "qualitatively", or the conjunction of its halves
    "halves": ("either half", "both halves"),
    # "quasi-periodic": as labelled (aperiodic, lambda <= chaos), or confirmed a torus
    "tori": ("labelled", "confirmed"),
}

#: the pairs (a, b) with a <= b: "reproduced" asks more than "reproduced qualitatively"
_ORDERED = (("qualitative", "reproduced"), ("qualitative_interval", "reproduced"),
            ("limit_reproduced", "limit_qualitative"),
            ("spread_reproduced", "spread_qualitative"), ("band_qualitative", "band_reproduced"))


@dataclass(frozen=True)
class Rules:
    """The thresholds of the claims' rules (defaults: the book's).

    Parameters
    ----------
    version : str
        The name of these rules (printed on the scorecard), non-empty.
    count : {"any regime", "settled periodic"}
        B3: "settled periodic" counts only settled periodic orbits' points (period <= 32,
        ``Regime.period > 0``), so an aperiodic cloud is not a point count.
    nearby : {"anywhere", "in the box"}
        "in the box": the nearby band earns "reproduced qualitatively" only for a box whose
        own grid shows the claimed regime at least once.
    limit_cycle : {"torus", "both readings"}
        B6: "both readings" judges the paper's "limit cycle (quasi-periodic)" as a
        period-1 orbit and as a torus, the torus (the paper's gloss) the headline.
    halves : {"either half", "both halves"}
        R2: "both halves" judges each half on its own and the claim as their conjunction.
    tori : {"labelled", "confirmed"}
        "confirmed": a regime is quasi-periodic only where a second check confirms a torus
        (:mod:`gearmodel.paper.tori`), else "aperiodic (unresolved)".
    reproduced : float
        Share of a claim's frequencies on which it holds for "reproduced" (every kind).
    qualitative : float
        Share for "reproduced qualitatively" of an exponent or chaos claim.
    qualitative_interval : float
        Share for "reproduced qualitatively" of a regime interval (which may also hold by
        a nearby band).
    chaos : float
        The exponent (per unit time) above which a frequency counts as chaotic.
    nearby_margin : float
        How far (axis units) from the interval a nearby band may lie.
    nearby_run : int
        How many consecutive grid points a nearby band fills.
    sequence_misses : int
        How many parts of a sequence may be "not reproduced" for "qualitatively".
    onset_within : float
        K1: how near (axis units) to w = 200 the onset of chaos is for "reproduced".
    limit_reproduced, limit_qualitative : float
        X1: the relative distance of the onset of chaos from 213 below which the claim is
        reproduced, reproduced qualitatively.
    spread_reproduced, spread_qualitative : float
        R1: the spread of the perturbed section (relative to the attractor) below which
        the claim is reproduced, reproduced qualitatively.
    band_reproduced, band_qualitative : float
        R3: the noise band's width relative to the structure at or above which the claim
        is reproduced, reproduced qualitatively.

    Raises
    ------
    ValueError
        Naming the field: an empty version, a rule choice not among :data:`CHOICES`, a
        share outside (0, 1], a threshold or margin not positive (the
        margin of a nearby band may be 0), a count not an integer at least its least value,
        or the "qualitatively" threshold stricter than the "reproduced" one.
    """
    version: str = "V2"
    count: str = "settled periodic"
    nearby: str = "in the box"
    limit_cycle: str = "both readings"
    halves: str = "both halves"
    tori: str = "confirmed"
    reproduced: float = 0.7
    qualitative: float = 0.4
    qualitative_interval: float = 0.25
    chaos: float = CHAOS_THRESHOLD
    nearby_margin: float = 25.0
    nearby_run: int = 5
    sequence_misses: int = 2
    onset_within: float = 10.0
    limit_reproduced: float = 0.05
    limit_qualitative: float = 0.15
    spread_reproduced: float = 0.1
    spread_qualitative: float = 0.3
    band_reproduced: float = 1.0
    band_qualitative: float = 0.5

    def __post_init__(self):
        if not isinstance(self.version, str) or not self.version:
            raise ValueError(f"version must be a non-empty str, got {self.version!r}")
        for name, allowed in CHOICES.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {', '.join(map(repr, allowed))}, "
                                 f"got {getattr(self, name)!r}")
        for f in dataclasses.fields(self):
            if f.name == "version" or f.name in CHOICES:
                continue
            x = getattr(self, f.name)
            if f.name in _COUNTS:
                least = _COUNTS[f.name]
                if isinstance(x, bool) or not isinstance(x, int) or x < least:
                    raise ValueError(f"{f.name} must be an integer >= {least}, got {x!r}")
                continue
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ValueError(f"{f.name} must be a finite number, got {x!r}")
            if f.name in _SHARES and not 0 < x <= 1:
                raise ValueError(f"{f.name} must be in (0, 1], got {x!r}")
            if f.name == "nearby_margin" and x < 0:
                raise ValueError(f"{f.name} must be >= 0, got {x!r}")
            if f.name not in _SHARES and f.name != "nearby_margin" and not x > 0:
                raise ValueError(f"{f.name} must be > 0, got {x!r}")
        for a, b in _ORDERED:
            if not getattr(self, a) <= getattr(self, b):
                raise ValueError(f"{a} must be <= {b}, got {getattr(self, a)!r} > "
                                 f"{getattr(self, b)!r}")

    def replace(self, **changes):
        """Returns these rules with ``changes`` (validated again).

        Parameters
        ----------
        **changes
            Field name -> value.

        Returns
        -------
        Rules
        """
        return dataclasses.replace(self, **changes)

    def describe(self):
        """Returns the rules in words, by kind of claim (what the scorecard prints); the
        words follow the rule choices.

        Returns
        -------
        dict
            "interval", "exponent", "divergence", "chaos everywhere", "sequence",
            "point count", "spread", "two halves", "limit cycle", "quasi-periodic",
            "structure" -> the rule's sentence.
        """
        box = (" (only for a box whose own grid shows the claimed regime at least once)"
               if self.nearby == "in the box" else "")
        count = ("the number of distinct section points of each settled periodic orbit "
                 "(period <= 32) at the grid frequencies in the interval; an aperiodic "
                 "cloud is not a point count: reproduced if >= 2 different counts occur, "
                 "not reproduced with one, not checkable with fewer than two settled "
                 "periodic orbits there"
                 if self.count == "settled periodic" else
                 "the number of distinct section points of the regime at each grid "
                 "frequency in the interval (any regime): reproduced if more than one "
                 "count occurs, not checkable without a grid frequency there")
        halves = ("each half judged on its own (the top spectral peaks the same: same "
                  "trend; the perturbed log-PSD fluctuating more: more fluctuation), each "
                  "reproduced or not; the claim is their conjunction: reproduced if both "
                  "halves are, otherwise not reproduced"
                  if self.halves == "both halves" else
                  "reproduced if the top peaks agree and the perturbed log-PSD fluctuates "
                  "more, reproduced qualitatively if one of the two holds")
        lc = ("B6's \"limit cycle (quasi-periodic)\" read both ways, each by the interval "
              "rule: (i) a period-1 orbit (a limit cycle of the flow), (ii) a torus "
              "(quasi-periodic); the headline verdict is reading (ii), the paper's own gloss"
              if self.limit_cycle == "both readings" else
              "B6's \"limit cycle (quasi-periodic)\" read as quasi-periodic, by the "
              "interval rule")
        qp = ("quasi-periodic: aperiodic with lambda <= threshold and a torus confirmed by "
              "a second check (the rotation number converging as the run doubles); "
              "otherwise \"aperiodic (unresolved)\", counted as such"
              if self.tori == "confirmed" else
              f"quasi-periodic: aperiodic with lambda <= {self.chaos:g} (not confirmed)")
        return {
            "interval": "the fraction f of grid frequencies in the paper's interval that "
                        f"show the claimed regime: f >= {self.reproduced:g} reproduced; "
                        f"{self.qualitative_interval:g} <= f < {self.reproduced:g}, or the "
                        f"regime filling >= {self.nearby_run} consecutive grid points "
                        f"within {self.nearby_margin:g} axis units of the interval{box}, "
                        "reproduced qualitatively; otherwise not reproduced",
            "exponent": "the fraction of frequencies with lambda <= threshold below the "
                        "paper's boundary (f_below) and with lambda > threshold above it "
                        f"(f_above): both >= {self.reproduced:g} reproduced; both >= "
                        f"{self.qualitative:g} reproduced qualitatively; otherwise not",
            "divergence": "divergence = a trajectory leaving |x_i| <= bound or turning "
                          f"non-finite; the claim is reproduced if >= "
                          f"{100 * self.reproduced:g}% of the interval diverges",
            "chaos everywhere": f"the fraction f of the grid with lambda > {self.chaos:g} "
                                "(diverged frequencies left out): f >= "
                                f"{self.reproduced:g} reproduced, >= {self.qualitative:g} "
                                "reproduced qualitatively, otherwise not reproduced",
            "sequence": "each part by the interval rule, the last by the divergence rule: "
                        "reproduced if every part is, reproduced qualitatively if at most "
                        f"{self.sequence_misses} parts are not reproduced, otherwise not",
            "point count": count,
            "spread": "the largest spread of the perturbed section relative to the "
                      f"attractor: < {self.spread_reproduced:g} reproduced, < "
                      f"{self.spread_qualitative:g} reproduced qualitatively, otherwise not",
            "two halves": halves,
            "limit cycle": lc,
            "quasi-periodic": qp,
            "structure": "the width of the 95% noise band (4 sd of x10 at the section, over "
                         "the frequencies where the clean diagram is period-1) relative to "
                         f"the 5-95% range of the clean diagram: >= {self.band_reproduced:g} "
                         "reproduced (nothing of the structure stands out), >= "
                         f"{self.band_qualitative:g} reproduced qualitatively, otherwise not "
                         "reproduced (restated after figure 48 was seen; the rule first "
                         f"stated, 1 sd >= {FIRST_BAND_REPRODUCED:g} reproduced, >= "
                         f"{FIRST_BAND_QUALITATIVE:g} qualitatively, is shown beside it)",
        }

    def mends(self, other):
        """Returns the rule choices in which ``other`` differs from these rules.

        Parameters
        ----------
        other : Rules

        Returns
        -------
        tuple of str
            Field names of :data:`CHOICES`, in its order.
        """
        return tuple(n for n in CHOICES if getattr(self, n) != getattr(other, n))


#: R3's rule as first stated, before figure 48 was seen: the noise sd (not the 95% band)
#: over the structure size, >= 0.5 reproduced, >= 0.2 qualitatively
FIRST_BAND_REPRODUCED, FIRST_BAND_QUALITATIVE = 0.5, 0.2

#: what each mend of :data:`V2` changes, in words (the scorecard's reason for a changed
#: verdict)
MENDS = {
    "count": "B3 counts only settled periodic orbits (an aperiodic cloud is not a point "
             "count)",
    "nearby": "the nearby band no longer earns \"qualitatively\" for a box that shows the "
              "claimed regime nowhere",
    "limit_cycle": "B6 read both ways, the torus (the paper's gloss) the headline",
    "halves": "R2 judged as the conjunction of its two halves",
    "tori": "quasi-periodic only where a torus is confirmed",
}

#: the rules the committed search was judged under (every choice the first of CHOICES)
V1 = Rules(version="V1", **{n: allowed[0] for n, allowed in CHOICES.items()})
#: the mended rules
V2 = Rules()
#: the book's rules
BOOK = V2
#: every version, by name
VERSIONS = {V1.version: V1, V2.version: V2}


def rules_of(version):
    """Returns the rules of a version name (what a search file records).

    Parameters
    ----------
    version : str
        A key of :data:`VERSIONS`.

    Returns
    -------
    Rules

    Raises
    ------
    ValueError
        If the version is unknown.
    """
    if version not in VERSIONS:
        raise ValueError(f"version must be one of {', '.join(VERSIONS)}, got {version!r}")
    return VERSIONS[version]

#: the book's rules in words, by kind of claim
RULES = BOOK.describe()
