"""The rules' thresholds as one value: :class:`Rules` (frozen, validated), the book's
:data:`BOOK`, the four verdicts and the rules in words (:data:`RULES`).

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
#: the pairs (a, b) with a <= b: "reproduced" asks more than "reproduced qualitatively"
_ORDERED = (("qualitative", "reproduced"), ("qualitative_interval", "reproduced"),
            ("limit_reproduced", "limit_qualitative"),
            ("spread_reproduced", "spread_qualitative"), ("band_qualitative", "band_reproduced"))


@dataclass(frozen=True)
class Rules:
    """The thresholds of the claims' rules (defaults: the book's).

    Parameters
    ----------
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
        Naming the field: a share outside (0, 1], a threshold or margin not positive (the
        margin of a nearby band may be 0), a count not an integer at least its least value,
        or the "qualitatively" threshold stricter than the "reproduced" one.
    """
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
        for f in dataclasses.fields(self):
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
        """Returns the rules in words, by kind of claim (what the scorecard prints).

        Returns
        -------
        dict
            "interval", "exponent", "divergence", "structure" -> the rule's sentence.
        """
        return {
            "interval": "the fraction f of grid frequencies in the paper's interval that "
                        f"show the claimed regime: f >= {self.reproduced:g} reproduced; "
                        f"{self.qualitative_interval:g} <= f < {self.reproduced:g}, or the "
                        f"regime filling >= {self.nearby_run} consecutive grid points "
                        f"within {self.nearby_margin:g} axis units of the interval, "
                        "reproduced qualitatively; otherwise not reproduced",
            "exponent": "the fraction of frequencies with lambda <= threshold below the "
                        "paper's boundary (f_below) and with lambda > threshold above it "
                        f"(f_above): both >= {self.reproduced:g} reproduced; both >= "
                        f"{self.qualitative:g} reproduced qualitatively; otherwise not",
            "divergence": "divergence = a trajectory leaving |x_i| <= bound or turning "
                          f"non-finite; the claim is reproduced if >= "
                          f"{100 * self.reproduced:g}% of the interval diverges",
            "structure": "the width of the 95% noise band (4 sd of x10 at the section, over "
                         "the frequencies where the clean diagram is period-1) relative to "
                         f"the 5-95% range of the clean diagram: >= {self.band_reproduced:g} "
                         "reproduced (nothing of the structure stands out), >= "
                         f"{self.band_qualitative:g} reproduced qualitatively, otherwise not "
                         "reproduced",
        }


#: the book's rules
BOOK = Rules()

#: the book's rules in words, by kind of claim
RULES = BOOK.describe()
