"""The lane sine and cosine: accuracy against the C library, special values, vectorisation."""

import math
import platform
import re

import numpy as np
import pytest
from numba import njit

from gearmodel.dynamics.vmath import MAX_ARG, sincos


@njit(cache=False, error_model="numpy")
def _lanes(x, s, c):
    for i in range(x.size):
        a, b = sincos(x[i])
        s[i] = a
        c[i] = b


def _ulps(got, want):
    # the error in units of the last place of the reference (its spacing at |want|)
    return np.abs(got - want) / np.spacing(np.maximum(np.abs(want), 2.0 ** -1022))


@pytest.mark.parametrize("half_width", [1.0, 10.0, 3e4, 1e5])
def test_within_two_ulp_of_libm(half_width):
    x = np.random.default_rng(7).uniform(-half_width, half_width, 100_000)
    s, c = np.empty_like(x), np.empty_like(x)
    _lanes(x, s, c)
    s0 = np.array([math.sin(v) for v in x])
    c0 = np.array([math.cos(v) for v in x])
    # at most 2 ulp of the result, or 2 ulp of 1 where a value is near 0 (there the
    # reduction's absolute error, not the polynomial, decides)
    assert np.all((_ulps(s, s0) <= 2.0) | (np.abs(s - s0) <= 2 * np.spacing(1.0)))
    assert np.all((_ulps(c, c0) <= 2.0) | (np.abs(c - c0) <= 2 * np.spacing(1.0)))


def test_exact_values_and_the_pythagorean_identity():
    x = np.array([0.0, 1e-300, 1e-8, math.pi / 6, 1.0, -2.5, 100.0, MAX_ARG * 0.999])
    s, c = np.empty_like(x), np.empty_like(x)
    _lanes(x, s, c)
    assert s[0] == 0.0 and c[0] == 1.0
    assert s[1] == 1e-300 and c[1] == 1.0          # sin x = x below 2^-26
    assert abs(s[3] - 0.5) <= np.spacing(0.5)
    assert np.all(np.abs(s * s + c * c - 1.0) <= 4 * np.spacing(1.0))


def test_non_finite_arguments_give_nan():
    x = np.array([np.nan, np.inf, -np.inf])
    s, c = np.empty_like(x), np.empty_like(x)
    _lanes(x, s, c)
    assert np.all(np.isnan(s)) and np.all(np.isnan(c))


def test_the_python_function_gives_the_same_bits():
    # the same IEEE operations interpreted (numpy scalars) and compiled
    x = np.array([0.3, -7.0, 12345.678, 2.0 ** 19])
    s, c = np.empty_like(x), np.empty_like(x)
    _lanes(x, s, c)
    for v, a, b in zip(x, s, c):
        assert sincos.py_func(np.float64(v)) == (a, b)


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="the packed-instruction check reads x86 assembly")
def test_a_loop_calling_it_is_vectorised():
    _lanes(np.zeros(4), np.zeros(4), np.zeros(4))
    asm = next(iter(_lanes.inspect_asm().values()))
    # packed double multiplies (mulpd / vmulpd on xmm, ymm or zmm): the loop runs on
    # vectors; libm's sin would leave only scalar mulsd and calls
    assert re.search(r"\bv?mulpd\b", asm)
    assert not re.search(r"call\w*\s+\S*(sin|cos)", asm)
