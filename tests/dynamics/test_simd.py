"""Code-generation hints of the lane kernels: the vector-width attribute, the no-aliasing
declaration and aligned buffers."""

import re

import numpy as np
import pytest
from numba import njit

from gearmodel.dynamics import aligned_zeros, prefer_wide_vectors, restrict_arrays


def test_the_attribute_lands_on_the_calling_function_only():
    @njit(cache=False)
    def wide(x):
        prefer_wide_vectors()
        return x + 1.0

    @njit(cache=False)
    def plain(x):
        return x + 1.0

    assert wide(1.0) == 2.0 and plain(1.0) == 2.0
    ir_wide = next(iter(wide.inspect_llvm().values()))
    ir_plain = next(iter(plain.inspect_llvm().values()))
    assert '"prefer-vector-width"="512"' in ir_wide
    assert "prefer-vector-width" not in ir_plain


def test_restricted_arrays_are_noalias_and_their_loop_needs_no_overlap_check():
    @njit(cache=False)
    def axpy(a, x, y):
        restrict_arrays()
        for i in range(x.shape[0]):
            y[i] += a * x[i]

    @njit(cache=False)
    def axpy_plain(a, x, y):
        for i in range(x.shape[0]):
            y[i] += a * x[i]

    x, y, z = np.arange(100.0), np.ones(100), np.ones(100)
    axpy(2.0, x, y)
    axpy_plain(2.0, x, z)
    assert np.array_equal(y, 1.0 + 2.0 * x) and np.array_equal(y, z)
    ir = next(iter(axpy.inspect_llvm().values()))
    ir_plain = next(iter(axpy_plain.inspect_llvm().values()))
    # the data pointers (member 4 of numba's array) of both arrays, and nothing else
    noalias = set(re.findall(r"ptr noalias[a-z() ]* %(arg\.[a-z]+\.\d+)", ir))
    assert noalias == {"arg.x.4", "arg.y.4"}
    assert not re.findall(r"ptr noalias[a-z() ]* %arg", ir_plain)
    # without the declaration LLVM vectorises y += a x behind a run-time overlap test
    assert "vector.memcheck" in ir_plain and "vector.memcheck" not in ir
    assert "vector.body" in ir


@pytest.mark.parametrize("dtype", [np.float64, np.int64])
@pytest.mark.parametrize("n", [1, 7, 80, 1000])
def test_aligned_zeros_are_aligned_padded_and_zero(n, dtype):
    for _ in range(20):             # allocations land at different addresses
        a = aligned_zeros(n, dtype)
        assert a.shape == (n,) and a.dtype == dtype and a.flags.c_contiguous
        assert a.ctypes.data % 64 == 0 and not a.any()
        base = a.base
        lead = (a.ctypes.data - base.ctypes.data) // a.itemsize
        assert lead * a.itemsize >= 512 and (base.size - lead - n) * a.itemsize >= 512


def test_aligned_zeros_of_nothing_is_empty():
    assert aligned_zeros(0).shape == (0,)


def test_aligned_zeros_refuses_bad_arguments():
    with pytest.raises(ValueError, match="n and pad must be >= 0"):
        aligned_zeros(-1)
    with pytest.raises(ValueError, match="align must be a positive multiple of 8"):
        aligned_zeros(4, align=12)
    with pytest.raises(ValueError, match="align must be"):
        aligned_zeros(4, align=0)
