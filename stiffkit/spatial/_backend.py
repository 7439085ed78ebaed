"""Small helpers that let one code path serve numpy and sympy (private).

Every function takes ``sym``: ``False`` gives ``numpy`` float arrays, ``True``
gives ``sympy.Matrix`` objects.  Vectors are ``(3,)`` arrays or ``3x1``
matrices.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..checks import _basic, is_sympy_matrix, sp  # sympy, imported on first use

from ..checks import check_real, is_symbolic
from ..errors import InvalidParameterError, ShapeError


def any_symbolic(*values: Any) -> bool:
    """True if any value (or any entry of a sequence / array) is symbolic."""
    for v in values:
        if isinstance(v, (list, tuple)):
            if any_symbolic(*v):
                return True
        elif isinstance(v, np.ndarray) and v.dtype == object:
            if any_symbolic(*v.ravel().tolist()):
                return True
        elif is_symbolic(v):
            return True
    return False


def as_vector(name: str, value: Any, n: int = 3) -> np.ndarray | sp.Matrix:
    """A numeric ``(n,)`` float array or a symbolic ``n x 1`` sympy Matrix."""
    if is_sympy_matrix(value):
        entries = list(value)
        shape = value.shape
    else:
        try:
            arr = np.asarray(value, dtype=object)
        except (TypeError, ValueError):
            raise InvalidParameterError(name, value, "must be a vector of 3 real numbers") from None
        shape = arr.shape
        entries = arr.ravel().tolist()
    if len(entries) != n or (len(shape) > 1 and sorted(shape) != [1, n]):
        raise ShapeError(name, np.empty(shape), f"({n},)")
    checked = [check_real(f"{name}[{i}]", e) for i, e in enumerate(entries)]
    if any_symbolic(*checked):
        return sp.Matrix([sp.sympify(c) for c in checked])
    return np.array(checked, dtype=float)


def to_sym(v: Any) -> sp.Matrix | sp.Expr:
    """Convert a numeric vector/matrix/scalar to sympy (floats stay floats)."""
    if is_sympy_matrix(v):
        return v
    if isinstance(v, np.ndarray):
        if v.ndim == 1:
            return sp.Matrix([sp.sympify(float(x)) for x in v])
        return sp.Matrix(v.tolist())
    return sp.sympify(v)


def zeros(n: int, m: int | None = None, *, sym: bool):
    m = n if m is None else m
    return sp.zeros(n, m) if sym else np.zeros((n, m))


def eye(n: int, *, sym: bool):
    return sp.eye(n) if sym else np.eye(n)


def skew(v, *, sym: bool):
    """The matrix ``[v x]`` of Nagai & Liu (below eq. (14)): ``[v x] u = v x u``."""
    x, y, z = (v[0], v[1], v[2])
    rows = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
    return sp.Matrix(rows) if sym else np.array(rows, dtype=float)


def outer(u, v, *, sym: bool):
    if sym:
        return sp.Matrix(u) * sp.Matrix(v).T
    return np.outer(u, v)


def dot(u, v, *, sym: bool):
    if sym:
        return sum((u[i] * v[i] for i in range(len(u))), sp.S.Zero)
    return float(np.dot(u, v))


def cross(u, v, *, sym: bool):
    if sym:
        return sp.Matrix(u).cross(sp.Matrix(v))
    return np.cross(u, v)


def block(a, b, c, d, *, sym: bool):
    """``[[a, b], [c, d]]`` from four square blocks."""
    if sym:
        return sp.Matrix(sp.BlockMatrix([[sp.Matrix(a), sp.Matrix(b)], [sp.Matrix(c), sp.Matrix(d)]]))
    return np.block([[a, b], [c, d]])


def blockdiag(a, b, *, sym: bool):
    n, m = a.shape[0], b.shape[0]
    return block(a, zeros(n, m, sym=sym), zeros(m, n, sym=sym), b, sym=sym)


def tidy(M):
    """Cancel a sympy matrix entry by entry (never a whole-matrix simplify)."""
    if is_sympy_matrix(M):
        return M.applyfunc(lambda e: sp.cancel(sp.together(e)) if e.free_symbols else e)
    return M


def is_zero(expr) -> bool | None:
    """True/False when decidable, None when sympy cannot tell."""
    if _basic(expr):
        z = sp.simplify(expr)
        if z == 0:
            return True
        if z.is_zero is False or (z.is_number and z != 0):
            return False
        return None
    return expr == 0


def norm2(v, *, sym: bool):
    return dot(v, v, sym=sym)


def sequence(name: str, value: Any) -> Sequence:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise InvalidParameterError(name, value, "must be a sequence")
    return list(value)
