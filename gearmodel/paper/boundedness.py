"""Whether the model stays bounded, as an observation over the book's runs (chapter 6):
the mesh stiffness varies with time, which admits parametric (Mathieu-type) instability,
so no theorem makes this damped, piecewise-linear model bounded; what the book has is the
count of its runs that diverge. :class:`Divergences` counts them from chapter 6's
divergence table, :func:`bounded_text` states the count, one template of
:data:`TEMPLATES` per fact.
"""

from dataclasses import dataclass

#: the diagrams of chapter 6's table with the literal friction coefficient mu0 = 0.991 or
#: the printed signs (the others keep the paper's mu0 and the book's signs)
OTHER_READINGS = ("coulomb_mu0.991", "literal_signs")

#: the sentences, one per fact and outcome
TEMPLATES = {
    "caveat": "No theorem keeps this model bounded: it is damped and its restoring forces "
              "are piecewise linear, but its mesh stiffness varies with time, which admits "
              "parametric (Mathieu-type) instability. Boundedness is an observation over "
              "the runs of the table above.",
    "book.bounded": " With the paper's friction coefficient and the book's signs none of "
                    "the {n} runs of {d} diagrams ({cases}) leaves the bound",
    "book.diverged": " With the paper's friction coefficient and the book's signs {k} of "
                     "the {n} runs of {d} diagrams diverge ({which})",
    "chaos": ", so what the paper calls \"divergent and uncontrollable\" alongside a "
             "positive exponent is, at these frequencies, chaos.",
    "diverged.end": ".",
    "others.none": " The literal friction coefficient and signs ({cases}) diverge at none "
                   "of their {n} runs.",
    "others": " Of the {n} runs with the literal friction coefficient or signs, {k} "
              "diverge ({which}).",
}


@dataclass(frozen=True)
class Divergences:
    """The runs of chapter 6's table, split into the book's readings (``book``: case ->
    (runs, diverged)) and the ``others`` (:data:`OTHER_READINGS`)."""
    book: dict
    others: dict

    @staticmethod
    def _sum(part):
        return sum(n for n, _ in part.values()), sum(k for _, k in part.values())


def divergences(rows, other_readings=OTHER_READINGS):
    """Returns the :class:`Divergences` of chapter 6's divergence table.

    Parameters
    ----------
    rows : sequence of (str, int, int, str)
        :func:`gearmodel.paper.summaries.divergence_rows` (case, frequencies, diverged,
        largest state).
    other_readings : sequence of str
        The cases that are not the book's readings.

    Returns
    -------
    Divergences
    """
    book = {c: (int(n), int(k)) for c, n, k, _ in rows if c not in other_readings}
    others = {c: (int(n), int(k)) for c, n, k, _ in rows if c in other_readings}
    return Divergences(book, others)


def _which(part):
    return ", ".join(f"{c}: {k} of {n}" for c, (n, k) in part.items() if k)


def bounded_text(dv):
    """Returns the paragraph on boundedness: the caveat, then the counts of diverged runs
    under the book's readings and under the others.

    Parameters
    ----------
    dv : Divergences

    Returns
    -------
    str
    """
    out = TEMPLATES["caveat"]
    if dv.book:
        n, k = Divergences._sum(dv.book)
        fields = dict(n=n, k=k, d=len(dv.book), cases=", ".join(dv.book), which=_which(dv.book))
        out += TEMPLATES["book.bounded" if k == 0 else "book.diverged"].format(**fields)
        out += TEMPLATES["chaos"] if k == 0 else TEMPLATES["diverged.end"]
    if dv.others:
        n, k = Divergences._sum(dv.others)
        out += TEMPLATES["others.none" if k == 0 else "others"].format(
            n=n, k=k, cases=", ".join(dv.others), which=_which(dv.others))
    return out
