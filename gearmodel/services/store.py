"""On-disk store of heavy results (bifurcation data, exponent curves, map rows).

Format: one ``<key>.npz`` holding the arrays and one ``<key>.json`` holding what produced
them (kind, parameters, sweep settings, code version) and the SHA-256 of the ``.npz``
bytes. ``.npz`` + JSON was chosen over NetCDF because it needs nothing beyond numpy, loads
in milliseconds and stays readable by any tool (the JSON is plain text).

The key is the SHA-256 of the kind, the parameters, the frequency grid, the settings and
the code version (a hash of the package's computational source files), so changing any
of them recomputes. Writes are atomic (a temporary file in the same folder, then
``os.replace``; the JSON, which marks the entry valid, is written last). An entry whose
checksum, parameters or code version does not match is recomputed with a warning, never
served.

The store is generic: the parameters are any object with a ``to_dict()`` returning a
JSON-able dict (:class:`gearmodel.model.params.GearParams` has one). The cached analyses
built on it are in :mod:`gearmodel.services.cache`.

The folder is ``$GEARMODEL_CACHE`` or ``~/.cache/gearmodel``; :func:`clear` empties it.
"""

import hashlib
import json
import os
import tempfile
import warnings
from pathlib import Path

import numpy as np

_CODE_VERSION = None


def directory():
    """Returns the cache folder (created if missing): $GEARMODEL_CACHE or ~/.cache/gearmodel.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    OSError
        If the folder cannot be created.
    """
    d = Path(os.environ.get("GEARMODEL_CACHE", Path.home() / ".cache" / "gearmodel"))
    d.mkdir(parents=True, exist_ok=True)
    return d


#: the modules whose code determines computed numbers (plots, summaries and the book's
#: helpers are left out, so editing them does not invalidate results)
COMPUTATIONAL = ("api", "model", "dynamics", "services/maps.py")


def code_version():
    """Returns a SHA-256 (16 hex digits) of the computational source files.

    The files are those of :data:`COMPUTATIONAL`. Computed once per process, so an edit made
    after the first call is seen by the next process.

    Returns
    -------
    str
    """
    global _CODE_VERSION
    if _CODE_VERSION is None:
        h = hashlib.sha256()
        root = Path(__file__).resolve().parents[1]      # the gearmodel package
        files = [f for f in root.rglob("*.py")
                 if any(f.relative_to(root).as_posix() == c or
                        f.relative_to(root).as_posix().startswith(c + "/")
                        for c in COMPUTATIONAL)]
        for f in sorted(files):
            h.update(f.relative_to(root).as_posix().encode())
            h.update(f.read_bytes())
        _CODE_VERSION = h.hexdigest()[:16]
    return _CODE_VERSION


_FILES_VERSIONS = {}


def files_version(*names):
    """Returns a SHA-256 (16 hex digits) of some of the package's source files.

    Like :func:`code_version` (computed once per process), for results that depend on
    files outside :data:`COMPUTATIONAL` (the orbit results of
    :mod:`gearmodel.services.cache` key by ``files_version("orbits/shooting.py")``).

    Parameters
    ----------
    *names : str
        Paths relative to the ``gearmodel`` package, e.g. "orbits/shooting.py".

    Returns
    -------
    str
    """
    if names not in _FILES_VERSIONS:
        h = hashlib.sha256()
        root = Path(__file__).resolve().parents[1]
        for name in names:
            h.update(name.encode())
            h.update((root / name).read_bytes())
        _FILES_VERSIONS[names] = h.hexdigest()[:16]
    return _FILES_VERSIONS[names]


def clear():
    """Removes every cache entry; returns the number of files removed.

    Returns
    -------
    int
        The number of ``.npz``, ``.json`` and ``.tmp`` files removed.

    Raises
    ------
    OSError
        If the folder cannot be created or a file cannot be removed.
    """
    n = 0
    for f in directory().glob("*"):
        if f.suffix in (".npz", ".json", ".tmp"):
            f.unlink()
            n += 1
    return n


def _sha(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _atomic_write(path, write):
    d = path.parent
    fd, tmp = tempfile.mkstemp(dir=d, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _key(meta):
    return hashlib.sha256(json.dumps(meta, sort_keys=True).encode()).hexdigest()[:24]


def _load(key, meta):
    try:
        npz = directory() / f"{key}.npz"
        js = directory() / f"{key}.json"
    except OSError:
        return None          # no usable folder: a miss (the store will say why)
    if not js.exists():
        return None
    try:
        stored = json.loads(js.read_text())
        if stored.get("meta") != meta:
            raise ValueError("parameters or code version differ")
        if not npz.exists() or _sha(npz) != stored.get("sha256"):
            raise ValueError("checksum mismatch")
        with np.load(npz, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except Exception as exc:  # any unreadable entry is recomputed, never served
        warnings.warn(f"gearmodel cache entry {key} is invalid ({exc}); recomputing",
                      RuntimeWarning, stacklevel=3)
        return None


def _store(key, meta, arrays):
    try:
        npz = directory() / f"{key}.npz"
        js = directory() / f"{key}.json"
        _atomic_write(npz, lambda fh: np.savez(fh, **arrays))
        body = json.dumps({"meta": meta, "sha256": _sha(npz)}, indent=1, sort_keys=True)
        _atomic_write(js, lambda fh: fh.write(body.encode()))
    except OSError as exc:
        where = os.environ.get("GEARMODEL_CACHE", "~/.cache/gearmodel")
        warnings.warn(f"could not write the gearmodel cache in {where} ({exc}); "
                      "the result is returned uncached", RuntimeWarning, stacklevel=3)


def _meta(kind, p, omegas, settings):
    if not callable(getattr(p, "to_dict", None)):
        raise TypeError(f"p must have a to_dict() method (a GearParams), got "
                        f"{type(p).__name__}")
    om = np.asarray(omegas, dtype=np.float64)
    return dict(kind=kind, params=p.to_dict(), settings=settings, code=code_version(),
                omegas=hashlib.sha256(om.tobytes()).hexdigest(), n_omegas=int(om.size))


def lookup(kind, p, omegas, settings):
    """Returns the stored arrays of the ``kind`` computation of ``p``, or None.

    The entry of ``p`` on the grid ``omegas`` with ``settings`` at this code version; None
    when there is no valid entry (an invalid one is reported with a warning).

    Parameters
    ----------
    kind : str
        The computation's name (e.g. "bifurcation", "lyapunov_curve").
    p : object
        The parameters: any object with a ``to_dict()`` returning a JSON-able dict (a
        :class:`GearParams`).
    omegas : array_like of float
        The frequency grid (its float64 bytes are hashed).
    settings : dict
        The sweep settings, JSON-able.

    Returns
    -------
    dict of str to numpy.ndarray, or None
        The arrays, or None on a miss (an invalid entry also counts as one).

    Raises
    ------
    TypeError
        If ``p`` has no ``to_dict()`` method or ``settings`` is not JSON-able.

    Warns
    -----
    RuntimeWarning
        If an entry exists but its checksum, parameters or code version do not match.
    """
    meta = _meta(kind, p, omegas, settings)
    return _load(_key(meta), meta)


def store(kind, p, omegas, settings, arrays):
    """Stores ``arrays`` as the ``kind`` computation of ``p`` on ``omegas`` with ``settings``.

    Atomic, so concurrent writers of one entry are safe.

    Parameters
    ----------
    kind : str
        The computation's name (e.g. "bifurcation", "lyapunov_curve").
    p : object
        The parameters: any object with a ``to_dict()`` returning a JSON-able dict (a
        :class:`GearParams`).
    omegas : array_like of float
        The frequency grid (its float64 bytes are hashed).
    settings : dict
        The sweep settings, JSON-able.
    arrays : dict of str to numpy.ndarray
        The arrays to store (no object arrays: entries are loaded without pickle).

    Raises
    ------
    TypeError
        If ``p`` has no ``to_dict()`` method or ``settings`` is not JSON-able.

    Warns
    -----
    RuntimeWarning
        If the entry cannot be written (the caller's result is then simply not cached).
    """
    meta = _meta(kind, p, omegas, settings)
    _store(_key(meta), meta, arrays)
