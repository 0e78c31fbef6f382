"""What lane kernels need from the code generator: wide vectors and aligned buffers.

Lane kernels (structure-of-arrays blocks of trajectories advanced in lock-step, such as
:mod:`gearmodel.model.ensemble`) run their lane loops as SIMD code. Two things decide how
well LLVM does that, and neither can be asked for through numba's options:

* the vector width. LLVM's tuning for many AVX-512 processors (Skylake-X to Rocket Lake,
  Ice Lake and later servers) prefers 256-bit vectors, to avoid the clock drop some of
  them take on 512-bit instructions. :func:`prefer_wide_vectors` sets the function
  attribute ``"prefer-vector-width"="512"`` on the numba function that calls it (the
  attribute Clang sets for ``-mprefer-vector-width=512``), so its lane loops use 512-bit
  registers where the processor has them. It changes nothing elsewhere: not other
  functions, not numba's settings, not the user's environment; on a processor without
  AVX-512 the attribute is an upper bound and LLVM uses the widest vectors it has.
* the alignment of the lane buffers: a 64-byte vector load that crosses a cache line
  costs two. :func:`aligned_zeros` returns buffers that start on a 64-byte boundary.

Neither changes a result: IEEE arithmetic per lane is the same whatever the vector width
(the kernels use no fast-math and no contraction), which the ensemble's tests check bitwise.
"""

import re

import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic

#: the vector width asked for, in bits
VECTOR_BITS = 512
_ATTRIBUTE = f'"prefer-vector-width"="{VECTOR_BITS}"'
#: the name numba gives the data pointer of a top-level array argument
_DATA = re.compile(r"^arg\.[^.]+\.4$")


@intrinsic
def prefer_wide_vectors(typingctx):
    """Returns nothing; marks the calling numba function for 512-bit vectors.

    Call it once, anywhere in the kernel (it compiles to no instruction). The attribute
    goes on the LLVM function being lowered, which holds the kernel's loops and the
    helpers inlined into it (``inline="always"``).

    Parameters
    ----------
    typingctx : numba typing context
        Supplied by numba (the call takes no argument).

    Returns
    -------
    tuple
        The intrinsic's signature (``none()``) and code generator.
    """
    def codegen(context, builder, signature, args):
        # llvmlite's FunctionAttributes accepts only its list of keyword attributes; a
        # string attribute is rendered as written, so it is added to the set directly
        set.add(builder.function.attributes, _ATTRIBUTE)
        return context.get_dummy_value()
    return types.none(), codegen


@intrinsic
def restrict_arrays(typingctx):
    """Returns nothing; declares the calling function's array arguments free of aliasing.

    The data pointer of every array argument of the numba function being lowered gets
    LLVM's ``noalias`` attribute (what C99's ``restrict`` on a pointer parameter gives):
    memory written through one array is not reached through another argument during the
    call. LLVM then vectorises the lane loops without run-time overlap checks. The
    caller's promise: no array the kernel writes shares memory with another array
    argument (read-only arrays may overlap each other).

    Parameters
    ----------
    typingctx : numba typing context
        Supplied by numba (the call takes no argument).

    Returns
    -------
    tuple
        The intrinsic's signature (``none()``) and code generator.
    """
    def codegen(context, builder, signature, args):
        # numba passes an array argument flattened into its members, named
        # arg.<name>.<k>; member 4 is the data pointer (numba.core.datamodel ArrayModel)
        for a in builder.function.args:
            if _DATA.match(a.name) and isinstance(a.type, ir.PointerType):
                a.add_attribute("noalias")
        return context.get_dummy_value()
    return types.none(), codegen


def aligned_zeros(n, dtype=np.float64, align=64, pad=512):
    """Returns a zero-filled 1-D array of ``n`` items starting on an ``align``-byte boundary.

    The array is a view into a larger allocation with at least ``pad`` bytes on either
    side, so that buffers of different threads never share a cache line.

    Parameters
    ----------
    n : int
        Number of items, >= 0 (0 gives an empty array, whose address means nothing).
    dtype : numpy dtype, optional
        Item type (default float64).
    align : int, optional
        Alignment in bytes, a positive multiple of the item size (default 64: a cache
        line, one AVX-512 register).
    pad : int, optional
        Bytes kept free before and after the array, >= 0 (default 512).

    Returns
    -------
    numpy.ndarray, shape (n,)
        C-contiguous, writeable, ``ctypes.data % align == 0``.

    Raises
    ------
    ValueError
        If ``n`` or ``pad`` is negative or ``align`` is not a positive multiple of the
        item size.
    """
    dtype = np.dtype(dtype)
    if n < 0 or pad < 0:
        raise ValueError(f"n and pad must be >= 0, got n={n}, pad={pad}")
    if align <= 0 or align % dtype.itemsize:
        raise ValueError(f"align must be a positive multiple of {dtype.itemsize} bytes, "
                         f"got {align}")
    step = align // dtype.itemsize
    lead = -(-pad // align) * step                 # whole alignment units before
    raw = np.zeros(n + 2 * lead + step, dtype=dtype)
    start = lead + (-(raw.ctypes.data // dtype.itemsize) % step)
    return raw[start:start + n]
