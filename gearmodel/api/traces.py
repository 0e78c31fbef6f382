"""The gear model's forcing laws as functions of time, for plots (figs 21 and 31): the
friction coefficient (:func:`friction_trace`) and the mesh stiffness ratio
(:func:`stiffness_trace`) along the unperturbed mesh phase ``omega * t``.
"""

import numpy as np

from ..model.gear import friction_coefficient, mesh_stiffness
from .arguments import gear_params, mesh_frequency


def friction_trace(p, omega, t):
    """Returns mu(t), the friction coefficient of ``p.friction`` at times ``t`` (figs 21,
    31), for the unperturbed mesh phase omega * t.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    t : array_like of float, any shape
        Times, in dimensionless time.

    Returns
    -------
    numpy.ndarray, float64, shape of ``t``
        The friction coefficient at each time (0 for ``p.friction == "none"``).

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` is not finite and > 0.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    t = np.asarray(t, dtype=np.float64)
    pk = p.pack(omega)
    return np.array([friction_coefficient(ti, omega * ti, pk) for ti in t.ravel()]
                    ).reshape(t.shape)


def stiffness_trace(p, omega, t):
    """Returns the mesh stiffness ratio eta(t) at times ``t`` (unperturbed phase).

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    t : array_like of float, any shape
        Times, in dimensionless time; the mesh phase is ``omega * t``.

    Returns
    -------
    numpy.ndarray, float64, shape of ``t``
        The mesh stiffness ratio at each time.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` is not finite and > 0.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    pk = p.pack(omega)
    t = np.asarray(t, dtype=np.float64)
    return np.array([mesh_stiffness(omega * ti, pk) for ti in t.ravel()]).reshape(t.shape)
