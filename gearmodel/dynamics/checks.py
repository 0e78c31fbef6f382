"""Input checks shared by the public wrappers: each raises a ValueError or TypeError that
names the argument, the value received and what is allowed."""

import math
import numbers

import numpy as np


def finite_real(name, value):
    """Returns ``value`` as a float, or raises if it is not a finite real number.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : numbers.Real
        The value to check (a bool is refused).

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``value`` is a bool or not a real number.
    ValueError
        If ``value`` is NaN or infinite.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def positive(name, value):
    """Returns ``value`` as a float, or raises unless it is finite and > 0.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : numbers.Real
        The value to check.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``value`` is a bool or not a real number.
    ValueError
        If ``value`` is not finite or is <= 0.
    """
    v = finite_real(name, value)
    if v <= 0.0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return v


def integer(name, value, minimum=0):
    """Returns ``value`` as an int, or raises unless it is an integer >= ``minimum``.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : numbers.Integral
        The value to check (a bool or a float such as 3.0 is refused).
    minimum : int, optional
        Smallest allowed value (default 0).

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``value`` is a bool or not an integer.
    ValueError
        If ``value < minimum``.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= {minimum}, got "
                        f"{type(value).__name__} {value!r}")
    v = int(value)
    if v < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return v


def choice(name, value, allowed):
    """Returns ``value`` or raises unless it is one of ``allowed``.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : object
        The value to check.
    allowed : sequence
        The allowed values (e.g. ``("exact", "nearest")``).

    Returns
    -------
    object
        ``value`` itself.

    Raises
    ------
    ValueError
        If ``value`` is not in ``allowed``.
    """
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, allowed))}; got {value!r}")
    return value


def state(name, value, n):
    """Returns a fresh float64 copy of a finite state vector of length ``n``.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : array_like, shape (n,)
        The state.
    n : int
        The required length (the system's dimension).

    Returns
    -------
    numpy.ndarray, shape (n,), float64

    Raises
    ------
    TypeError
        If ``value`` cannot be converted to float64.
    ValueError
        If its shape is not (n,) or it is not finite.
    """
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a sequence of {n} real numbers") from exc
    if a.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def grid(name, values):
    """Returns a float64 1-D copy of a non-empty, finite, strictly increasing grid.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    values : array_like, shape (m,)
        The grid, ``m >= 1``.

    Returns
    -------
    numpy.ndarray, shape (m,), float64

    Raises
    ------
    TypeError
        If ``values`` cannot be converted to float64.
    ValueError
        If it is not a non-empty 1-D array, is not finite or is not strictly increasing.
    """
    try:
        a = np.array(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a 1-D sequence of real numbers") from exc
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D grid, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must contain only finite values")
    if a.size > 1 and not np.all(np.diff(a) > 0):
        raise ValueError(f"{name} must be strictly increasing")
    return a


def seed(name, value):
    """Returns ``value`` unchanged if it is None, a non-negative int or a SeedSequence.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : None, int or numpy.random.SeedSequence
        A seed: None (fresh entropy), an integer >= 0 or a ``SeedSequence``.

    Returns
    -------
    None, int or numpy.random.SeedSequence
        ``value``, an integer converted to ``int``.

    Raises
    ------
    TypeError
        If ``value`` is a bool or of another type.
    ValueError
        If ``value`` is a negative integer.
    """
    if value is None or isinstance(value, np.random.SeedSequence):
        return value
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be None, a non-negative integer or a "
                        f"numpy.random.SeedSequence, got {type(value).__name__} {value!r}")
    if value < 0:
        raise ValueError(f"{name} must be a non-negative integer, got {value!r}")
    return int(value)


def vector(name, value, n=None):
    """Returns a fresh float64 copy of a finite, non-empty 1-D state vector.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message.
    value : array_like, shape (n,)
        The state, ``n >= 1``.
    n : int, optional
        The required length (any length when None).

    Returns
    -------
    numpy.ndarray, shape (n,), float64

    Raises
    ------
    TypeError
        If ``value`` cannot be converted to float64.
    ValueError
        If it is not a non-empty 1-D array (of length ``n``) or is not finite.
    """
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a 1-D sequence of real numbers") from exc
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {a.shape}")
    if n is not None and a.size != n:
        raise ValueError(f"{name} must have length {n}, got {a.size}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a
