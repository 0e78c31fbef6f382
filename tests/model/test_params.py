"""GearParams: defaults, readings, round trips and validation."""

import dataclasses
import math

import numpy as np
import pytest

import gearmodel as gm
from gearmodel.model import layout as L


def test_paper_values():
    p = gm.GearParams.paper()
    assert p.z1 == p.z2 == 30
    assert p.eps == pytest.approx(1.12e7 / 2.23e8)
    assert (p.F_px, p.F_py, p.F_gx, p.F_gy, p.F0) == (0.02, 0.2, 0.02, 0.2, 0.15)
    assert (p.e_v, p.rho_p, p.rho_g, p.eta_h) == (0.05, 0.1, 0.1, 1.1)
    assert p.friction == "none" and not p.perturbed
    assert np.array_equal(gm.PAPER_X0, [0, -0.1] * 5)


def test_replace_is_validated_and_leaves_the_original_alone():
    p = gm.GearParams.paper()
    q = p.replace(k_w=0.248, friction="coulomb", bearing=1.5)
    assert (q.k_w, q.friction, q.eta_px, q.eta_gy) == (0.248, "coulomb", 1.5, 1.5)
    assert p.k_w == 0.0 and p.friction == "none"
    with pytest.raises(AttributeError):
        p.k_w = 1.0


def test_dict_round_trip():
    p = gm.GearParams.paper_perturbed(k_w=0.32, kw_mode="phase")
    d = p.to_dict()
    assert all(isinstance(v, (float, str)) for v in d.values())
    assert gm.GearParams.from_dict(d) == p
    assert p.perturbed


def test_pack_layout():
    p = gm.GearParams.paper(friction="smoothed", kw_mode="phase", k_w=0.2)
    v = p.pack(1.7)
    assert v.shape == (L.NP,)
    assert v[L.OMEGA] == 1.7 and v[L.FRICTION] == 2 and v[L.KW_MODE] == 1
    assert v[L.K_W] == 0.2 and np.all(v[L.NOISE0:] == 0)


BAD = [
    (dict(k_w=math.nan), "k_w must be finite"),
    (dict(eps=math.inf), "eps must be finite"),
    (dict(gamma_px=-0.01), "gamma_px must be >= 0"),
    (dict(eta_py=-1.0), "eta_py must be >= 0"),
    (dict(z1=0.5), "z1 must be >= 1"),
    (dict(friction="stribeck"), "friction must be one of"),
    (dict(kw_mode="exponent"), "kw_mode must be one of"),
    (dict(mesh_sign="minus"), "mesh_sign must be one of"),
    (dict(eccentric="z3"), "eccentric must be one of"),
    (dict(sampling="linear"), "sampling must be one of"),
    (dict(noise_mode="often"), "noise_mode must be one of"),
    (dict(sigma_F=-0.1), "sigma_F must be >= 0"),
    (dict(mu0="0.05"), "mu0 must be a real number"),
    (dict(bound=0.0), "bound must be > 0"),
    (dict(omega_ref=-3.0), "omega_ref must be > 0"),
    (dict(eps=2.0), r"eps must be in \[0, 1\)"),
    (dict(eps=1.0), r"eps must be in \[0, 1\)"),
    (dict(k_w=-0.5), "k_w must be >= 0"),
    (dict(eps=0.8, k_w=0.3), "eps \\+ k_w must be < 1"),
    (dict(mu0=1.5), r"mu0 must be in \[0, 1\]"),
    (dict(eta_h=0.0), "eta_h must be > 0"),
    (dict(z1=0.5), "z1 must be >= 1"),
    (dict(kappa=0.0), "kappa must be > 0"),
    (dict(R_p=0.0), "R_p must be > 0"),
    (dict(alpha_D=2.0), r"alpha_D must be in \(0, 1.5708\)"),
    (dict(alpha_C=0.9), "alpha_A < alpha_C < alpha_D"),
    (dict(k_w=True), "k_w must be a real number"),
]


@pytest.mark.parametrize("changes,message", BAD)
def test_invalid_values_raise_naming_the_parameter(changes, message):
    with pytest.raises(ValueError, match=message):
        gm.GearParams.paper(**changes)


def test_unknown_names_are_rejected():
    with pytest.raises(ValueError, match="unknown parameter"):
        gm.GearParams.paper().replace(kw=0.3)
    with pytest.raises(ValueError, match="unknown parameter"):
        gm.GearParams.from_dict({"omega": 1.0})


def test_the_physical_ranges_admit_the_book_values_and_their_edges():
    gm.GearParams.paper(eps=0.0, k_w=0.0, mu0=1.0, eta_px=0.0)
    gm.GearParams.paper(k_w=0.4)                       # the book's k_w map reaches 0.4
    gm.GearParams.paper(eps=0.9, k_w=0.3, kw_mode="phase")   # a phase: no sum to bound


def test_describe_is_a_table_with_the_range_of_every_field():
    rows = gm.GearParams.describe()
    assert [r.name for r in rows] == [f.name for f in dataclasses.fields(gm.GearParams)]
    by = {r.name: r for r in rows}
    assert by["eps"].range == "[0, 1)" and by["k_w"].range == ">= 0"
    assert by["F0"].range == "any real number"
    assert by["friction"].range == "one of none, coulomb, smoothed"
    assert by["k_w"].value == 0.0                      # the class gives the defaults
    assert gm.GearParams.paper(k_w=0.3).describe()[15].value == 0.3   # an instance its own
    text = str(rows).splitlines()
    assert text[0].split()[:4] == ["name", "value", "range", "meaning"]
    assert len(text) == len(rows) + 1 and "[0, 1)" in text[15]
