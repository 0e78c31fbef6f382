"""The plan of a sweep on the tabulated lanes: the frequency grid partitioned into blocks
of :data:`LANES` lanes, costly blocks first, with the forcing tables of every distinct N.
"""

import numpy as np

from ...dynamics import step_sizes
from .forcing import _coarse, _tables
from .lanes import LANES
from .step import constants


class Plan:
    """Frequencies in blocks of LANES, sorted by their number of steps per period N.

    So a block's lanes need about the same number of steps; with one forcing table per
    distinct N, all in one array (``rows``; frequency j starts at row ``offs[j]``).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`~gearmodel.model.ensemble.supported` accepts.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``; the step rule of
        :func:`gearmodel.dynamics.step_sizes`, so both engines take the same steps.
    lanes : int, optional
        Frequencies per block, ``1 <= lanes <= LANES`` (default :data:`LANES`); fewer
        leave blocks padded (results do not depend on it).

    Attributes
    ----------
    H : numpy.ndarray, shape (n,)
        RK4 step of each frequency.
    N : numpy.ndarray, shape (n,), int64
        Steps per mesh period.
    blocks : numpy.ndarray, shape (n_blocks, LANES), int64
        Frequency indices, costly blocks first (a padded block repeats its last index).
    rows : numpy.ndarray, shape (sum of 2 N over distinct N, 7)
        The forcing tables.
    """

    def __init__(self, p, omegas, h_max, lanes=LANES):
        T = 2.0 * np.pi / omegas
        # the direct path's step rule, so both engines take the same steps
        self.H, n = step_sizes(T, h_max)
        self.N = n.astype(np.int64)
        self.W2 = omegas * omegas
        # costly frequencies first (threads take strided blocks), ties in grid order
        order = np.lexsort((np.arange(omegas.size), -self.N))
        # the full blocks of each N first, then the rest of every N: a block of one N
        # evaluates its forcing once for all its lanes (_distinct)
        uniform, rest = [], []
        for n in np.unique(self.N)[::-1]:
            group = order[self.N[order] == n]
            cut = group.size - group.size % lanes
            uniform += [group[a:a + lanes] for a in range(0, cut, lanes)]
            rest.append(group[cut:])
        rest = np.concatenate(rest)
        parts = uniform + [rest[a:a + lanes] for a in range(0, rest.size, lanes)]
        # a block not filled repeats its last frequency (computed, not written)
        blocks = np.array([np.concatenate([q, np.full(LANES - q.size, q[-1])])
                           for q in parts], dtype=np.int64)
        cost = self.N[blocks].max(axis=1)
        keep = np.argsort(-cost, kind="stable")     # costly blocks first
        self.blocks = blocks[keep]
        self.block_n = cost[keep]
        uniq = sorted(set(self.N.tolist()))
        start = np.cumsum([0] + [2 * n for n in uniq])
        where = dict(zip(uniq, start[:-1]))
        self.offs = np.array([where[n] for n in self.N.tolist()], dtype=np.int64)
        self.rows = np.empty((int(start[-1]), 7))
        pk = p.pack(1.0)
        z1, z2 = int(round(p.z1)), int(round(p.z2))
        for n in uniq:
            _tables(pk, n, z1, z2, self.rows[where[n]:where[n] + 2 * n])
        self.g1, self.g2 = _coarse(z1), _coarse(z2)
        self.z1, self.z2 = z1, z2
        self.pk = pk
        self.tpass = bool(p.friction != "none" and p.t_pass > 0)
        self.c = constants(p)
        self.c_p = np.array([p.rho_p, p.rho_g, p.z1, p.z2, p.e_v])
        self.literal = p.eccentric == "literal"

    def args(self):
        """Returns the plan's arguments of the block kernels, in their order.

        Returns
        -------
        tuple
            ``(blocks, N, offs, rows, g1, g2, W2, H, c, c_p, literal, z1, z2, tpass, pk)``.
        """
        return (self.blocks, self.N, self.offs, self.rows, self.g1, self.g2, self.W2,
                self.H, self.c, self.c_p, self.literal, self.z1, self.z2, self.tpass,
                self.pk)
