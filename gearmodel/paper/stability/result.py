"""The committed stability study read back: :func:`load` (the ``.npz`` written by
:func:`gearmodel.paper.stability.compute.write`), :func:`check_current` (the file's rules
and code against the current ones) and :func:`table`, each claim's agreement over the
design (:class:`ClaimStability`).
"""

import json
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

#: the committed study (``make stability``)
COMMITTED = resources.files(__package__) / "data" / "stability.npz"
#: a verdict is settled where at least this share of the variants run give it
SETTLED = 0.9
#: the verdict of a (claim, variant) not run (:data:`.compute.NOT_RUN`)
NOT_RUN = "not run"


@dataclass(frozen=True)
class ClaimStability:
    """One claim over the design: how many of the variants run give the book's verdict
    (``agree`` of ``total``), the variants that give another (``flips``), whether it is
    settled, the verdict of every variant (``verdicts``, "not run" included) and how many
    were not run."""
    book: str
    agree: int
    total: int
    flips: tuple
    settled: bool
    verdicts: dict = field(default_factory=dict)
    not_run: int = 0

    def text(self):
        """Returns the stability in words, e.g. "14/15 settings, settled".

        Returns
        -------
        str
        """
        word = "settled" if self.settled else "unsettled"
        run = f"{self.agree}/{self.total} settings, {word}"
        return run + (f" ({self.not_run} not run)" if self.not_run else "")


@dataclass(frozen=True)
class Study:
    """The file's arrays: variant names, claim ids, verdicts (variants x claims), the
    rules' shares, the judged quantities of the baseline, the axes and the meta."""
    names: tuple
    claims: tuple
    verdicts: np.ndarray
    shares: np.ndarray
    quantities: np.ndarray
    omega_ref: np.ndarray
    meta: dict

    def row(self, name):
        """Returns the index of variant ``name``.

        Parameters
        ----------
        name : str
            One of :attr:`names`.

        Returns
        -------
        int
        """
        if name not in self.names:
            raise ValueError(f"unknown variant {name!r}; known: {', '.join(self.names)}")
        return self.names.index(name)


def load(path=None):
    """Returns the :class:`Study` of a file (default the committed one).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A file written by :func:`gearmodel.paper.stability.compute.write`.

    Returns
    -------
    Study
    """
    with resources.as_file(COMMITTED if path is None else Path(path)) as f, \
            np.load(f, allow_pickle=False) as z:
        return Study(tuple(str(a) for a in z["names"]), tuple(str(a) for a in z["claims"]),
                     z["verdicts"].astype(str), z["shares"], z["quantities"],
                     z["omega_ref"], json.loads(str(z["meta"])))


def check_current(study, rules=None):
    """Returns None when ``study`` was computed under the current rules version and code
    version; raises otherwise (a stale file is never read silently).

    Parameters
    ----------
    study : Study
    rules : gearmodel.paper.claims.Rules, optional
        Default :data:`gearmodel.paper.claims.BOOK`.

    Returns
    -------
    None

    Raises
    ------
    ValueError
        Naming the version that differs and ``make stability``.
    """
    from ...services import store
    from .compute import rules_version
    now = dict(rules=rules_version(rules), code=store.code_version())
    for k, v in now.items():
        if study.meta.get(k) != v:
            raise ValueError(f"the stability study was computed under {k} version "
                             f"{study.meta.get(k)!r}, the current one is {v!r}: run "
                             f"`make stability`")


def stabilities(verdicts, names, design, settled=SETTLED):
    """Returns each claim's :class:`ClaimStability` from a verdict table.

    Parameters
    ----------
    verdicts : dict
        Claim id -> sequence of verdicts, one per entry of ``names``.
    names : sequence of str
        The variants, the book's (the reference) first.
    design : sequence of str
        The variants counted (others, e.g. a control, are shown in ``verdicts`` only).
    settled : float
        The share of agreeing variants that settles a verdict, in (0, 1].

    Returns
    -------
    dict
        Claim id -> ClaimStability. A claim is settled when at least two variants ran
        and at least ``settled`` of them give the book's verdict.
    """
    if not 0 < settled <= 1:
        raise ValueError(f"settled must be in (0, 1], got {settled!r}")
    out = {}
    for cid, vs in verdicts.items():
        by = dict(zip(names, (str(v) for v in vs)))
        book = by[names[0]]
        ran = [n for n in design if by[n] != NOT_RUN]
        agree = sum(by[n] == book for n in ran)
        flips = tuple(n for n in ran if by[n] != book)
        out[cid] = ClaimStability(book, agree, len(ran), flips,
                                  len(ran) >= 2 and agree >= settled * len(ran), by,
                                  len(design) - len(ran))
    return out


def table(path=None, check=True):
    """Returns claim id -> :class:`ClaimStability` over the design of the committed study
    (or of ``path``): the share of the variants run that give the book's verdict,
    "settled" where at least :data:`SETTLED` do, and the variants that flip it.

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A study file (default the committed one).
    check : bool
        Refuse a file computed under other rules or code (:func:`check_current`).

    Returns
    -------
    dict
    """
    s = load(path)
    if check:
        check_current(s)
    return study_stabilities(s)


def study_stabilities(s, ids=None):
    """Returns claim id -> :class:`ClaimStability` of a loaded study (:func:`stabilities`
    of its verdicts over its design).

    Parameters
    ----------
    s : Study
        A study, as :func:`load` returns it.
    ids : sequence of str, optional
        The claims wanted, in this order (default every claim of the study).

    Returns
    -------
    dict
    """
    ids = s.claims if ids is None else ids
    verdicts = {cid: s.verdicts[:, s.claims.index(cid)] for cid in ids}
    return stabilities(verdicts, s.names, s.meta["design"])
