"""A scored design and its file: the claims searched (:data:`SECTIONS`), the verdict codes
a result stores (:data:`CODES`), the :class:`SearchResult` of a whole design and its
``.npz`` (:meth:`SearchResult.save`, :func:`load`; scores and readings only, with the code
version and seed that produced them), and the committed result (:data:`COMMITTED`).
"""

import json
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from .. import claims
from .space import NAMES, SPACE, Range

#: the committed search (``make search`` writes it), package data of this package
COMMITTED = resources.files(__package__) / "data" / "search.npz"

#: the claims searched, by section
SECTIONS = claims.SEARCH_SECTIONS
SEARCHED = tuple(c for ids in SECTIONS.values() for c in ids)

#: verdict codes in the result file (-1: not judged for that reading)
CODES = {claims.N: 0, claims.Q: 1, claims.R: 2, claims.U: 3}
VERDICTS = {v: k for k, v in CODES.items()}
NOT_JUDGED = -1


@dataclass
class SearchResult:
    """A scored design: ``readings`` (list of dict, row 0 the default reading),
    ``codes`` (n, 22) over :data:`gearmodel.paper.claims.CLAIMS` (:data:`CODES`, -1 not
    judged), ``omega_ref`` (n,), and what produced it (``meta``: seed, n, n_full, code
    and rules versions, the rules' version ``rules_version``, the axis rule and its
    fallback or profiled scales, the sweeps, the elapsed time); ``fallback`` (n,) bool, the
    readings judged on the grid-cell rule's fallback axis (default None: those whose
    ``axis_source`` is "fallback"; without sources, those whose ``omega_ref`` is the
    recorded ``axis_fallback``, which no fit to a grid point of the search's grid equals);
    ``axis_source`` (n,) str, where each reading's axis came from
    (:data:`gearmodel.paper.readings.axes.SOURCES`; default None: "fallback" where
    ``fallback``, else the file's axis rule)."""
    readings: list
    codes: np.ndarray
    omega_ref: np.ndarray
    meta: dict
    fallback: np.ndarray = field(default=None)
    axis_source: np.ndarray = field(default=None)

    def __post_init__(self):
        if self.fallback is None and self.axis_source is not None:
            self.fallback = np.asarray(self.axis_source) == "fallback"
        if self.fallback is None:
            fb = self.meta.get("axis_fallback")
            self.fallback = (np.zeros(len(self.omega_ref), dtype=bool) if fb is None else
                             np.asarray(self.omega_ref) == float(fb))
        self.fallback = np.asarray(self.fallback, dtype=bool)
        if self.axis_source is None:
            self.axis_source = np.where(self.fallback, "fallback",
                                        self.meta.get("axis_rule", "grid cell"))
        self.axis_source = np.asarray(self.axis_source, dtype="U16")

    def sources(self):
        """Returns how many readings got each axis source, most frequent first (ties in
        alphabetical order).

        Returns
        -------
        list of (str, int)
        """
        u, k = np.unique(self.axis_source, return_counts=True)
        return sorted(((str(a), int(b)) for a, b in zip(u, k)), key=lambda t: (-t[1], t[0]))

    @property
    def rules_version(self):
        """Returns the version of the rules the readings were judged under (None when the
        file does not record it).

        Returns
        -------
        str or None
        """
        return self.meta.get("rules_version")

    @property
    def claim_ids(self):
        """Returns the claim ids of the columns of :attr:`codes`.

        Returns
        -------
        tuple of str
        """
        return tuple(self.meta["claims"])

    def column(self, cid):
        """Returns the verdict codes of one claim over the readings.

        Parameters
        ----------
        cid : str
            A claim id (B1 ... X1).

        Returns
        -------
        numpy.ndarray of int8
        """
        if cid not in self.claim_ids:
            raise ValueError(f"unknown claim {cid!r}; known: {', '.join(self.claim_ids)}")
        return self.codes[:, self.claim_ids.index(cid)]

    def held(self, ids=None):
        """Returns, per reading, the number of claims among ``ids`` that hold
        (reproduced, or reproduced qualitatively).

        Parameters
        ----------
        ids : sequence of str, optional
            Claim ids (default every searched claim, :data:`SEARCHED`).

        Returns
        -------
        numpy.ndarray of int
            -1 for a reading on which some of ``ids`` were not judged.
        """
        ids = SEARCHED if ids is None else ids
        cols = np.stack([self.column(c) for c in ids], axis=1)
        n = np.sum((cols == 1) | (cols == 2), axis=1)
        return np.where(np.any(cols == NOT_JUDGED, axis=1), -1, n)

    def values(self, name):
        """Returns one unknown over the readings.

        Parameters
        ----------
        name : str
            A name of :data:`NAMES`.

        Returns
        -------
        numpy.ndarray
            Floats for a range, level names (str) for a choice.
        """
        if name not in NAMES:
            raise ValueError(f"unknown name {name!r}; known: {', '.join(NAMES)}")
        return np.array([r[name] for r in self.readings])

    def save(self, path):
        """Writes the result as a ``.npz`` (readings, codes, axes, the fallback flags, the axis
        sources and the metadata as JSON; no pickled objects).

        Parameters
        ----------
        path : str or pathlib.Path
            The file to write.

        Returns
        -------
        pathlib.Path
        """
        path = Path(path)
        cols = {}
        for d in SPACE:
            v = self.values(d.name)
            cols["r_" + d.name] = v.astype(float) if isinstance(d, Range) else v.astype("U16")
        np.savez_compressed(path, codes=self.codes, omega_ref=self.omega_ref,
                            fallback=self.fallback, axis_source=self.axis_source,
                            meta=np.array(json.dumps(self.meta, sort_keys=True)), **cols)
        return path


def load(path):
    """Returns the :class:`SearchResult` stored at ``path`` by :meth:`SearchResult.save`.

    Parameters
    ----------
    path : str or pathlib.Path
        A ``.npz`` written by :meth:`SearchResult.save`.

    Returns
    -------
    SearchResult
    """
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        n = z["codes"].shape[0]
        readings = []
        for i in range(n):
            r = {}
            for d in SPACE:
                x = z["r_" + d.name][i]
                r[d.name] = float(x) if isinstance(d, Range) else str(x)
            readings.append(r)
        fallback = z["fallback"].astype(bool) if "fallback" in z.files else None
        source = z["axis_source"].astype(str) if "axis_source" in z.files else None
        return SearchResult(readings, z["codes"].astype(np.int8),
                            z["omega_ref"].astype(float), meta, fallback, source)
