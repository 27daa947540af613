"""Input validation for the public API: the checks that only Python can make, before anything is copied into
C++ (argument types, array shapes and dtypes, index ranges: an index out of range must not reach a C++ array).
Each raises ValueError naming the argument, the offending element and what is wrong. What the C++ library
checks itself (bounds, tolerances, solver preconditions) it reports, as ValueError with its message."""

import numbers
import os

import numpy as np

from . import _homap

_INT32_MAX = np.iinfo(np.int32).max

# Barycentric weights farther than this outside [0, 1] are errors; closer ones are clamped (the C++ readers' bound).
BARYCENTRIC_TOLERANCE = _homap.BARYCENTRIC_TOLERANCE
# |w0 + w1 + w2 - 1| allowed for barycentric rows given as arrays (only arrays carry all three weights).
BARYCENTRIC_SUM_TOLERANCE = 1e-6


def is_path(x):
    return isinstance(x, (str, os.PathLike))


def path(x, name):
    if not is_path(x):
        raise ValueError(f"{name}: expected a file path (str or os.PathLike), got {type(x).__name__}")
    p = os.fspath(x)
    if isinstance(p, bytes):
        p = os.fsdecode(p)
    return p


def existing_file(x, name):
    p = path(x, name)
    if not os.path.exists(p):
        raise ValueError(f"{name}: no such file: {p!r}")
    if not os.path.isfile(p):  # a directory, device or FIFO (/dev/zero would be read without end)
        raise ValueError(f"{name}: not a regular file: {p!r}")
    return p


def _array(x, name):
    if is_path(x):
        raise ValueError(f"{name}: expected an array, got the path {os.fspath(x)!r}")
    try:
        return np.asarray(x)
    except Exception as e:  # ragged lists and the like
        raise ValueError(f"{name}: cannot be read as an array ({e})") from None


def _first_bad_row(mask):
    return int(np.flatnonzero(mask.reshape(mask.shape[0], -1).any(axis=1))[0])


def real_array(x, name, shape):
    """float64 array of the given shape (None = any size along that axis); rejects non-real dtypes and
    non-finite values."""
    a = _array(x, name)
    if a.dtype.kind not in "fiu":
        raise ValueError(f"{name}: expected a real numeric array, got dtype {a.dtype}")
    check_shape(a, name, shape)
    a = np.ascontiguousarray(a, dtype=np.float64)
    bad = ~np.isfinite(a)
    if bad.any():
        where = f"row {_first_bad_row(bad)}" if a.ndim >= 1 else "value"
        raise ValueError(f"{name}: {where} is not finite")
    return a


def index_array(x, name, shape, low, high, what="index"):
    """int32 array of the given shape with every value in [low, high)."""
    a = _array(x, name)
    if a.size == 0 and a.dtype.kind == "f":  # [] reads as float64
        a = a.astype(np.int32)
    if a.dtype.kind not in "iu":
        raise ValueError(f"{name}: expected an integer array, got dtype {a.dtype}")
    check_shape(a, name, shape)
    if a.size:
        flat = a.reshape(-1)
        lo, hi = int(flat.min()), int(flat.max())
        if lo < low:
            i = int(np.argmax(flat < low))
            raise ValueError(f"{name}: {_position(a, i)} is {int(flat[i])}, below the smallest allowed {what} {low}")
        if hi >= high:
            i = int(np.argmax(flat >= high))
            raise ValueError(f"{name}: {_position(a, i)} is {int(flat[i])}, but the {what} must be < {high}")
    return np.ascontiguousarray(a, dtype=np.int32)


def _position(a, flat_index):
    if a.ndim <= 1:
        return f"entry {flat_index}"
    row, col = np.unravel_index(flat_index, a.shape)
    return f"row {row}, column {col}"


def check_shape(a, name, shape):
    if shape is None:
        return
    wanted = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
    if a.ndim != len(shape) or any(s is not None and s != t for s, t in zip(shape, a.shape)):
        raise ValueError(f"{name}: expected shape {wanted}, got {a.shape}")


def vertices(V, name="V"):
    V = real_array(V, name, (None, 3))
    if V.shape[0] == 0:
        raise ValueError(f"{name}: no vertices")
    return V


def faces(F, num_vertices, name="F"):
    F = index_array(F, name, (None, 3), 0, num_vertices, "vertex index")
    if F.shape[0] == 0:
        raise ValueError(f"{name}: no faces")
    return F


def mesh(V, F, name):
    V = vertices(V, f"V{name}")
    return V, faces(F, V.shape[0], f"F{name}")


def barycentric(bary, n, name):
    """(n, 3) weights (w0, w1, w2) of a face's corners -> (n, 2) (u, v) = (w1, w2), unclamped."""
    b = real_array(bary, name, (n, 3))
    if b.shape[0]:
        off = np.abs(b.sum(axis=1) - 1) > BARYCENTRIC_SUM_TOLERANCE
        if off.any():
            i = int(np.argmax(off))
            raise ValueError(f"{name}: row {i} sums to {b[i].sum():.17g}, not 1 (barycentric weights w0 + w1 + w2)")
        out = (b < -BARYCENTRIC_TOLERANCE) | (b > 1 + BARYCENTRIC_TOLERANCE)
        if out.any():
            i = _first_bad_row(out)
            raise ValueError(f"{name}: row {i} = {b[i].tolist()} is outside the triangle by more than "
                             f"{BARYCENTRIC_TOLERANCE}")
    return np.ascontiguousarray(b[:, 1:3])


def integer_matrix(x, name, shape):
    """Integer-valued matrix (any real dtype whose values are integers), as int32."""
    a = real_array(x, name, shape)
    if (a != np.round(a)).any():
        raise ValueError(f"{name}: row {_first_bad_row(a != np.round(a))} has non-integer entries")
    if np.abs(a).max(initial=0) > _INT32_MAX:
        raise ValueError(f"{name}: entries beyond 2^31 - 1")
    return a.astype(np.int32)


def integer(x, name, low=None, high=None):
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Integral):
        raise ValueError(f"{name}: expected an integer, got {x!r}")
    x = int(x)
    if low is not None and x < low:
        raise ValueError(f"{name}: {x} is below the smallest allowed value {low}")
    if high is not None and x >= high:
        raise ValueError(f"{name}: {x} is out of range, must be < {high}")
    return x


def real(x, name, low=None):
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real) or not np.isfinite(x):
        raise ValueError(f"{name}: expected a finite number, got {x!r}")
    if low is not None and x < low:
        raise ValueError(f"{name}: {x} is below {low}")
    return float(x)


def vertex_loops(loops, num_vertices, name):
    """List of closed vertex sequences (each a 1-D integer array), indices in range."""
    if is_path(loops) or isinstance(loops, np.ndarray) and loops.ndim != 2:
        raise ValueError(f"{name}: expected a list of integer vertex arrays")
    try:
        items = list(loops)
    except TypeError:
        raise ValueError(f"{name}: expected a list of integer vertex arrays, got {type(loops).__name__}") from None
    out = []
    for i, loop in enumerate(items):
        loop = index_array(loop, f"{name}[{i}]", (None,), 0, num_vertices, "vertex index")
        if loop.size == 0:
            raise ValueError(f"{name}[{i}]: empty loop")
        out.append(loop.tolist())
    return out
