"""The registry of kernel templates: plain Python functions that call the global names
``rhs`` and ``jac`` and are compiled once per right-hand side by
:func:`gearmodel.dynamics.kernels` (``_specialise``). Kept apart from ``_specialise`` so
that the template modules (``_rk4``, ``_lyapunov``, ``_sweep``) import the decorator
without importing the compiler that imports them (no import cycle)."""

#: template name -> (function, numba options)
TEMPLATES = {}


def template(**options):
    """Returns a decorator that registers a kernel template with its numba ``options``.

    Parameters
    ----------
    **options
        numba ``njit`` options of the compiled copies (``nogil``, ``cache`` and
        ``error_model`` are set by the compiler).

    Returns
    -------
    callable
        The decorator; it returns the function unchanged (it is never compiled itself).
    """
    def register(f):
        if f.__name__ in TEMPLATES:
            raise RuntimeError(f"two kernel templates are named {f.__name__}")
        TEMPLATES[f.__name__] = (f, options)
        return f
    return register
