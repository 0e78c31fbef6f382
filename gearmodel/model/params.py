"""The gear model's parameters: one immutable, validated object.

Every field carries its meaning and its source (the paper's section 3 list, or the reading
number in the model notes, ``docs`` on the book's model page). ``GearParams.paper()`` holds
the paper's values with the recommended readings; every reading can be switched with
``.replace(...)``. ``to_dict``/``from_dict`` give plain dicts for papermill and caches, and
``pack(omega)`` the float64 vector the numba kernels read (layout in :mod:`gearmodel.model.layout`).
"""

import dataclasses
import math
from dataclasses import dataclass, field, fields

import numpy as np

from . import layout as L

FRICTION_LAWS = ("none", "coulomb", "smoothed")
KW_MODES = ("amplitude", "phase")
SIGN_READINGS = ("corrected", "literal")
ECCENTRIC_READINGS = ("z2", "literal")
NOISE_MODES = ("held", "per_step", "per_run")
SAMPLING_MODES = ("exact", "nearest")

#: the paper's initial conditions: x_odd = 0, x_even = -0.1 (section 3)
PAPER_X0 = np.array([0.0, -0.1] * 5)


def _f(default, meaning, source, kind="real", lo=None, hi=None, open_lo=False,
       open_hi=False, allowed=None):
    # (lo, hi, open_lo, open_hi): the physical range of a real field, None = unbounded
    return field(default=default, metadata=dict(meaning=meaning, source=source, kind=kind,
                                                minimum=lo, allowed=allowed,
                                                range=(lo, hi, open_lo, open_hi)))


def range_text(rng):
    """Returns a range as text: "[0, 1)", ">= 0", "> 0", or "any real number".

    Parameters
    ----------
    rng : tuple
        ``(lo, hi, open_lo, open_hi)``; None for an unbounded side.

    Returns
    -------
    str
    """
    lo, hi, open_lo, open_hi = rng
    if lo is None and hi is None:
        return "any real number"
    if hi is None:
        return f"{'>' if open_lo else '>='} {lo:g}"
    if lo is None:
        return f"{'<' if open_hi else '<='} {hi:g}"
    return f"{'(' if open_lo else '['}{lo:g}, {hi:g}{')' if open_hi else ']'}"


def in_range(v, rng):
    """Returns True if ``v`` lies in the range ``rng``.

    Parameters
    ----------
    v : float
        The value.
    rng : tuple
        ``(lo, hi, open_lo, open_hi)`` as for :func:`range_text`.

    Returns
    -------
    bool
    """
    lo, hi, open_lo, open_hi = rng
    if lo is not None and (v < lo or (open_lo and v == lo)):
        return False
    return hi is None or not (v > hi or (open_hi and v == hi))


def _range_of(f):
    md = f.metadata
    if md["kind"] == "choice":
        return "one of " + ", ".join(md["allowed"])
    return range_text(md["range"])


class ParamRow(tuple):
    """One row of :meth:`GearParams.describe`: name, value, range, meaning, source."""
    __slots__ = ()
    _fields = ("name", "value", "range", "meaning", "source")

    def __new__(cls, *cells):
        return super().__new__(cls, cells)

    name = property(lambda r: r[0])
    value = property(lambda r: r[1])
    range = property(lambda r: r[2])
    meaning = property(lambda r: r[3])
    source = property(lambda r: r[4])


class ParamTable(list):
    """The rows of :meth:`GearParams.describe`; ``str()`` is a text table."""

    def __str__(self):
        head = ParamRow(*ParamRow._fields)
        cells = [head] + [ParamRow(r.name, f"{r.value:g}" if isinstance(r.value, float)
                                   else str(r.value), *r[2:]) for r in self]
        widths = [max(len(str(c[i])) for c in cells) for i in range(4)]
        return "\n".join("  ".join(str(c[i]).ljust(widths[i]) for i in range(4)) + "  " +
                         str(c[4]) for c in cells)

    __repr__ = __str__


class _class_or_instance:
    """A method bound to the instance when called on one, to the class otherwise."""

    def __init__(self, f):
        self.f = f
        self.__doc__ = f.__doc__

    def __get__(self, obj, cls):
        return self.f.__get__(cls if obj is None else obj)


@dataclass(frozen=True)
class GearParams:
    """Parameters of the dimensionless 6-DOF gear model, eqs. (10)-(19) of the paper.

    Build with ``GearParams.paper()`` (or ``GearParams()``, the same), change with
    ``.replace(name=value, ...)``. Invalid values raise ``ValueError`` at construction.
    ``GearParams.describe()`` lists every field with its value, physical range, meaning
    and source; a value outside its range raises ``ValueError`` naming the field and range.
    """

    # --- tooth numbers and damping ratios ---------------------------------------------
    z1: float = _f(30.0, "tooth number of the driving gear p", "sect. 3: z1 = 30", lo=1)
    z2: float = _f(30.0, "tooth number of the driven gear g", "sect. 3: z2 = 30", lo=1)
    gamma_px: float = _f(0.01, "damping ratio, bearing of p, x", "sect. 3", lo=0)
    gamma_py: float = _f(0.01, "damping ratio, bearing of p, y", "sect. 3", lo=0)
    gamma_gx: float = _f(0.01, "damping ratio, bearing of g, x", "sect. 3", lo=0)
    gamma_gy: float = _f(0.01, "damping ratio, bearing of g, y", "sect. 3", lo=0)
    gamma_h1: float = _f(0.01, "mesh damping ratio seen by y_p, eq. (11)",
                         "sect. 3: gamma_pg = 0.01 (read as the mesh damping; note 25)",
                         lo=0)
    gamma_h2: float = _f(0.01, "mesh damping ratio seen by y_g, eq. (15)",
                         "sect. 3: gamma_pg = 0.01 (note 25)", lo=0)
    gamma_h3: float = _f(0.01, "mesh damping ratio of the relative motion, eq. (19)",
                         "sect. 3: gamma_pg = 0.01 (note 25)", lo=0)
    # --- stiffness ----------------------------------------------------------------------
    eta_px: float = _f(1.1, "bearing stiffness ratio k_px/(m_p w_n^2)",
                       "not given in the paper: assumption (note 4)", lo=0)
    eta_py: float = _f(1.1, "bearing stiffness ratio k_py/(m_p w_n^2)", "assumption (note 4)",
                       lo=0)
    eta_gx: float = _f(1.1, "bearing stiffness ratio k_gx/(m_g w_n^2)", "assumption (note 4)",
                       lo=0)
    eta_gy: float = _f(1.1, "bearing stiffness ratio k_gy/(m_g w_n^2)", "assumption (note 4)",
                       lo=0)
    eta_h: float = _f(1.1, "mean mesh stiffness ratio (eta_11 = eta_22 = eta_33 mean)",
                      "sect. 3: eta_11 = 1.1, read as the mean of the time-varying ratio "
                      "(note 3); alternative 1.0", lo=0, open_lo=True)
    eps: float = _f(1.12e7 / 2.23e8, "stiffness variation ratio k_v/k_0, eq. (5e)",
                    "sect. 3: k_v/k_0 = 1.12e7/2.23e8 (note 6)", lo=0, hi=1, open_hi=True)
    k_w: float = _f(0.0, "temperature term of the mesh stiffness",
                    "sect. 3.2: 0, 0.248, 0.32 (note 7)", lo=0)
    kw_mode: str = _f("amplitude", "how k_w enters: 'amplitude' (eps + k_w) or 'phase' "
                      "(inside the cosine, the literal formula)", "note 7", kind="choice",
                      allowed=KW_MODES)
    # --- excitation and loads -------------------------------------------------------------
    e_v: float = _f(0.05, "static transmission error amplitude e_v*", "sect. 3: e_v* = 0.05; "
                    "e_v/b_c = 0.5 is the alternative (note 10)", lo=0)
    F_px: float = _f(0.02, "constant bearing load F_px*", "sect. 3")
    F_py: float = _f(0.2, "constant bearing load F_py*", "sect. 3")
    F_gx: float = _f(0.02, "constant bearing load F_gx*", "missing in the paper: symmetric "
                     "with F_px* (note 9)")
    F_gy: float = _f(0.2, "constant bearing load F_gy*", "sect. 3 lists 0.2 and -0.2: "
                     "0.2 with the sign of (15) (note 9)")
    F0: float = _f(0.15, "mean load of the relative motion F_0*", "sect. 3")
    rho_p: float = _f(0.1, "eccentricity rho_p*", "sect. 3", lo=0)
    rho_g: float = _f(0.1, "eccentricity rho_g*", "sect. 3", lo=0)
    eccentric: str = _f("z2", "eccentric terms: 'z2' = rho (w/z)^2 everywhere, 'literal' = "
                        "w^2/z1 in (11)", "note 8", kind="choice", allowed=ECCENTRIC_READINGS)
    mesh_sign: str = _f("corrected", "sign of the mesh stiffness force in (11): 'corrected' "
                        "(-, Newton's law) or 'literal' (+, as printed)", "note 2",
                        kind="choice", allowed=SIGN_READINGS)
    # --- tooth friction -------------------------------------------------------------------
    friction: str = _f("none", "tooth friction law: 'none', 'coulomb' (eq. 6), 'smoothed' "
                       "(eq. 7)", "sect. 2.3", kind="choice", allowed=FRICTION_LAWS)
    mu0: float = _f(0.05, "friction coefficient S_avg", "paper: S_avg = 0.991 'um', a "
                    "roughness; 0.05 a typical lubricated value (note 13)", lo=0, hi=1)
    kappa: float = _f(50.0, "smoothness of the smoothed Coulomb law", "text: 20-100 (note 14)",
                      lo=0, open_lo=True)
    sigma_c: float = _f(1.6, "contact (overlap) ratio in eq. (7)", "note 14", lo=0,
                        open_lo=True)
    R_p: float = _f(0.06, "base radius R_p in x_i(t) of eq. (7)", "sect. 3: 0.06 m (used as "
                    "printed)", lo=0, open_lo=True)
    alpha_A: float = _f(0.324, "spread angle alpha_A (rad)", "sect. 2.3.1",
                       lo=0, hi=math.pi / 2, open_lo=True, open_hi=True)
    alpha_C: float = _f(0.413, "spread angle alpha_C, the pitch point (rad)", "sect. 2.3.1",
                       lo=0, hi=math.pi / 2, open_lo=True, open_hi=True)
    alpha_D: float = _f(0.717, "spread angle alpha_D (rad)", "sect. 2.3.1",
                       lo=0, hi=math.pi / 2, open_lo=True, open_hi=True)
    t_pass: float = _f(0.0, "base-pitch passage time t of eq. (6); 0 = synchronous with the "
                       "mesh, Omega_p = (alpha_D - alpha_A) w_h / 2 pi", "notes 15, 16",
                       lo=0)
    # --- random perturbations (section 3.4); standard deviations ------------------------
    sigma_px: float = _f(0.0, "sd of delta_px (added to gamma_px)", "sect. 3.4: value not "
                         "given; paper_perturbed() uses 0.001 (note 17)", lo=0)
    sigma_py: float = _f(0.0, "sd of delta_py (added to gamma_py)", "note 17", lo=0)
    sigma_gx: float = _f(0.0, "sd of delta_gx (added to gamma_gx)", "note 17", lo=0)
    sigma_gy: float = _f(0.0, "sd of delta_gy (added to gamma_gy)", "note 17", lo=0)
    sigma_ch1: float = _f(0.0, "sd of delta_ch1 (added to gamma_h1)", "note 17", lo=0)
    sigma_ch2: float = _f(0.0, "sd of delta_ch2 (added to gamma_h2)", "note 17", lo=0)
    sigma_ch3: float = _f(0.0, "sd of delta_ch3 (added to gamma_h3)", "note 17", lo=0)
    sigma_eps: float = _f(0.0, "sd of delta_eps (added to eps)", "note 17", lo=0)
    sigma_F: float = _f(0.0, "sd of delta_F* (added to the load of (19))",
                        "sect. 3.4: N(0, 0.001^2); figs 47/48: 0.01, 0.12", lo=0)
    sigma_omega: float = _f(0.0, "sd of delta_omega_h* (added to w_h*)",
                            "sect. 3.4: N(0, 0.00005^2)", lo=0)
    noise_mode: str = _f("held", "'held': one draw per window of length tau = T / "
                         "ceil(T / noise_hold), held over it (a correlation time that does "
                         "not depend on the RK4 step); 'per_step': drawn every RK4 step, "
                         "held over it; 'per_run': one draw per trajectory", "note 17",
                         kind="choice", allowed=NOISE_MODES)
    noise_hold: float = _f(0.05, "longest hold of a 'held' draw (dimensionless time); the "
                           "window T / ceil(T / noise_hold) is the book's RK4 step, so at "
                           "h_max = noise_hold 'held' and 'per_step' draw the same numbers",
                           "note 17", lo=0, open_lo=True)
    # --- numerics and presentation -------------------------------------------------------
    sampling: str = _f("exact", "Poincare sampling: 'exact' (h = T/ceil(T/h_max)) or "
                       "'nearest' (fixed h, nearest step to kT, the paper's literal scheme)",
                       "note 18", kind="choice", allowed=SAMPLING_MODES)
    bound: float = _f(1e6, "divergence bound on |x_i| (in backlash units)", "note 24",
                      lo=0, open_lo=True)
    omega_ref: float = _f(97.7341, "paper axis / w_h*: w_paper = omega_ref * w_h*",
                          "note 23: the located fold where the baseline's period-4 orbit is "
                          "born, mapped onto the paper's 163.3 (a test ties the two); see "
                          "gearmodel.model.axis", lo=0, open_lo=True)

    # ------------------------------------------------------------------------------------
    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            md = f.metadata
            if md["kind"] == "choice":
                if value not in md["allowed"]:
                    raise ValueError(f"{f.name} must be one of "
                                     f"{', '.join(map(repr, md['allowed']))}; got {value!r}")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating,
                                                                   np.integer)):
                raise ValueError(f"{f.name} must be a real number, got {value!r}")
            v = float(value)
            if not math.isfinite(v):
                raise ValueError(f"{f.name} must be finite, got {value!r}")
            if not in_range(v, md["range"]):
                rng = range_text(md["range"])
                rng = rng if rng[0] in "<>" else "in " + rng
                raise ValueError(f"{f.name} must be {rng} ({md['meaning']}), got {value!r}")
            object.__setattr__(self, f.name, v)
        if self.kw_mode == "amplitude" and not self.eps + self.k_w < 1.0:
            raise ValueError(f"eps + k_w must be < 1 with kw_mode 'amplitude' (the mesh "
                             f"stiffness eta_h [1 - (eps + k_w) cos theta] stays positive), "
                             f"got eps = {self.eps!r}, k_w = {self.k_w!r}")
        if not self.alpha_A < self.alpha_C < self.alpha_D:
            raise ValueError("spread angles must satisfy alpha_A < alpha_C < alpha_D, got "
                             f"{self.alpha_A}, {self.alpha_C}, {self.alpha_D}")

    # ------------------------------------------------------------------------------------
    @classmethod
    def paper(cls, **changes):
        """Returns the paper's section-3 values with the recommended readings, then
        ``changes`` applied as by :meth:`replace`.

        Parameters
        ----------
        **changes
            Field values to change, ``name=value`` (validated as by :meth:`replace`;
            ``bearing=r`` sets all four bearing stiffness ratios).

        Returns
        -------
        GearParams

        Raises
        ------
        ValueError
            As :meth:`replace`.
        """
        return cls().replace(**changes)

    @classmethod
    def paper_perturbed(cls, **changes):
        """Returns the section-3.4 setting: the paper's values plus random perturbations
        (sd 0.001 for every unlisted delta, 0.001 for delta_F*, 5e-5 for delta_omega).

        Parameters
        ----------
        **changes
            Field values to change, ``name=value`` (validated as by :meth:`replace`;
            ``bearing=r`` sets all four bearing stiffness ratios); they override the
            standard deviations above.

        Returns
        -------
        GearParams
            A perturbed model (``perturbed`` is True unless ``changes`` zero every
            ``sigma_*``).

        Raises
        ------
        ValueError
            As :meth:`replace`.
        """
        base = dict(sigma_px=1e-3, sigma_py=1e-3, sigma_gx=1e-3, sigma_gy=1e-3,
                    sigma_ch1=1e-3, sigma_ch2=1e-3, sigma_ch3=1e-3, sigma_eps=1e-3,
                    sigma_F=1e-3, sigma_omega=5e-5)
        base.update(changes)
        return cls().replace(**base)

    def replace(self, **changes):
        """Returns a copy with ``changes`` applied (validated). ``bearing=r`` sets all four
        bearing stiffness ratios.

        Parameters
        ----------
        **changes
            ``name=value`` for fields of :class:`GearParams` (see :meth:`describe` for
            names, ranges and meanings), and ``bearing``, which sets ``eta_px``,
            ``eta_py``, ``eta_gx`` and ``eta_gy``.

        Returns
        -------
        GearParams
            A new, validated object (this one is unchanged).

        Raises
        ------
        ValueError
            If a name is not a field, or a value is outside its field's range or not one
            of its allowed choices.
        """
        if "bearing" in changes:
            r = changes.pop("bearing")
            changes.update(eta_px=r, eta_py=r, eta_gx=r, eta_gy=r)
        unknown = set(changes) - {f.name for f in fields(self)}
        if unknown:
            raise ValueError(f"unknown parameter(s) {sorted(unknown)}; see "
                             "GearParams.describe() for the list")
        return dataclasses.replace(self, **changes)

    def to_dict(self):
        """Returns the parameters as a plain dict (floats and strings).

        Returns
        -------
        dict of str to float or str
            One entry per field, in field order; :meth:`from_dict` inverts it.
        """
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @classmethod
    def from_dict(cls, d):
        """Returns GearParams from a dict as made by ``to_dict`` (unknown keys rejected).

        Parameters
        ----------
        d : dict of str to float or str
            Field values by name; missing fields take their defaults (the paper's).

        Returns
        -------
        GearParams

        Raises
        ------
        ValueError
            If a key is not a field, or a value is out of range.
        """
        names = {f.name for f in fields(cls)}
        unknown = set(d) - names
        if unknown:
            raise ValueError(f"unknown parameter(s) {sorted(unknown)}")
        return cls(**d)

    @_class_or_instance
    def describe(self_or_cls):
        """Returns a :class:`ParamTable`, one row (name, value, range, meaning, source)
        per field; ``print()`` it for a text table. On the class the values are the
        defaults (the paper's), on an instance its own values.

        Parameters
        ----------
        self_or_cls : GearParams or type
            Bound automatically: the instance, or the class when called as
            ``GearParams.describe()``.

        Returns
        -------
        ParamTable
            A list of :class:`ParamRow` ``(name, value, range, meaning, source)``.
        """
        return ParamTable(ParamRow(f.name, getattr(self_or_cls, f.name), _range_of(f),
                                   f.metadata["meaning"], f.metadata["source"])
                          for f in fields(GearParams))

    @property
    def perturbed(self):
        """True if any random perturbation has a non-zero standard deviation.

        Returns
        -------
        bool
            True when any ``sigma_*`` field is > 0.
        """
        return any(getattr(self, n) > 0 for n in L.SIGMA_FIELDS)

    def pack(self, omega):
        """Returns the float64 parameter vector of the kernels for mesh frequency ``omega``.

        Parameters
        ----------
        omega : float
            Mesh frequency w_h* (dimensionless), > 0 (not checked here: the analyses of
            :mod:`gearmodel.api` check it).

        Returns
        -------
        numpy.ndarray, shape (layout.NP,), float64
            ``omega`` at ``layout.OMEGA``, every real field at its index of
            :data:`gearmodel.model.layout.FIELD_INDEX`, the choices as their indices, and
            zeros in the noise slots.
        """
        p = np.zeros(L.NP)
        p[L.OMEGA] = omega
        for name, idx in L.FIELD_INDEX.items():
            p[idx] = getattr(self, name)
        p[L.KW_MODE] = KW_MODES.index(self.kw_mode)
        p[L.ECC_MODE] = ECCENTRIC_READINGS.index(self.eccentric)
        p[L.MESH_SIGN] = SIGN_READINGS.index(self.mesh_sign)
        p[L.FRICTION] = FRICTION_LAWS.index(self.friction)
        return p
