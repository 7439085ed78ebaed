"""Matrices of stiffkit, numeric or symbolic: conversion, cancellation, generic rank, inversion.

Every step of the procedure (:mod:`stiffkit.assembly`) works on numpy float arrays *or* sympy
matrices (one code path for both); this module holds what they share about the matrices
themselves: :func:`as_matrix` (a validated square matrix of either kind), :func:`cancel_entries`
(each entry cancelled on its own, never ``simplify`` of a whole matrix), :func:`generic_rank` and
:func:`invert`, which reports a singular matrix instead of returning a meaningless inverse.

Singularity
-----------
* Numerically a matrix is treated as singular when its rank (``numpy``'s SVD
  rank with the default tolerance ``max(n) * eps * sigma_max``) is below its
  size.  Symbolically (:func:`generic_rank`) when its *generic* rank -- its
  rank for almost every value of its symbols -- is below its size: the rank
  is taken at a few pseudo-random rational points (exactly when the entries
  there are rational, to 50 digits otherwise) and, for a matrix of exact
  numbers, a deficient rank is confirmed by the determinant cancelling to 0
  (a full rank at one point already proves the matrix generically
  invertible; nothing is simplified as a whole).  A symbolic matrix with
  floating-point coefficients (a numeric geometry with a symbolic joint
  stiffness, say) cannot be tested exactly: its rank at the points is the
  numeric one, with numpy's tolerance, as on the numeric path.
* A symbolic matrix that is singular only for *special* values of its
  symbols (``det = 0`` on a curve: a singular pose, a stiffness ratio) is
  generically invertible: :func:`invert` returns the generic inverse and says
  nothing; its entries' common denominator vanishes exactly where the matrix
  is singular, and substituting such values there divides by zero.

Examples
--------
>>> import numpy as np, sympy as sp
>>> from stiffkit.matrices import invert
>>> invert(np.diag([2.0, 4.0]))
array([[0.5 , 0.  ],
       [0.  , 0.25]])
>>> k = sp.Symbol("k", positive=True)
>>> invert(sp.Matrix([[k, 0], [0, 2 * k]]))
Matrix([
[1/k,       0],
[  0, 1/(2*k)]])
>>> invert(np.array([[1.0, 2.0], [2.0, 4.0]]), "stiffness of arm 1")
Traceback (most recent call last):
...
stiffkit.errors.SingularStiffnessError: stiffness of arm 1 = a 2x2 matrix: is singular to working precision (rank 1 < 2); null direction (0.8944, -0.4472)
"""
from __future__ import annotations

import random
from typing import Any

import numpy as np

from .checks import _basic, is_sympy_matrix
from .checks import sp  # sympy, imported on first use
from .errors import InvalidParameterError, ShapeError, SingularStiffnessError

__all__ = ["is_symbolic_matrix", "as_matrix", "cancel_entries", "generic_rank", "invert"]

Matrix = Any  # numpy.ndarray of float, or sympy.Matrix


def is_symbolic_matrix(M: Any) -> bool:
    """True when ``M`` is a sympy matrix (or a nested list holding a sympy expression)."""
    if is_sympy_matrix(M):
        return True
    if isinstance(M, np.ndarray):
        return M.dtype == object and any(_basic(v) for v in M.flat)
    if isinstance(M, (list, tuple)):
        return any(is_symbolic_matrix(v) if isinstance(v, (list, tuple, np.ndarray, sp.MatrixBase))
                   else _basic(v) for v in M)
    return _basic(M)


def as_matrix(name: str, M: Any, symbolic: bool, size: int | None = None) -> Matrix:
    """``M`` as a square sympy Matrix (``symbolic``) or a float ndarray.

    Raises
    ------
    ShapeError
        If ``M`` is not square (or not ``size`` x ``size``).
    InvalidParameterError
        If a numeric entry is not a finite real number.
    """
    if symbolic:
        try:
            S = sp.Matrix(M)
        except (TypeError, ValueError, sp.SympifyError):
            raise InvalidParameterError(name, M, "must be a square matrix") from None
        if S.rows != S.cols or (size is not None and S.rows != size):
            raise ShapeError(name, np.empty(S.shape), f"({size or 'n'}, {size or 'n'})")
        if S.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
            raise InvalidParameterError(name, M, "entries must be finite")
        return S
    try:
        A = np.asarray(M, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(name, M, "must be a matrix of real numbers") from None
    if A.ndim != 2 or A.shape[0] != A.shape[1] or (size is not None and A.shape[0] != size):
        raise ShapeError(name, A, f"({size or 'n'}, {size or 'n'})")
    if not np.all(np.isfinite(A)):
        raise InvalidParameterError(name, M, "entries must be finite")
    return A


def cancel_entries(M: sp.MatrixBase) -> sp.Matrix:
    """Cancel every entry of a sympy matrix on its own (never ``simplify`` the whole)."""
    return M.applyfunc(lambda e: sp.cancel(sp.together(e)))


def _symmetrize(A: np.ndarray) -> np.ndarray:
    return 0.5 * (A + A.T)


def _vec_text(v: Any) -> str:
    """A vector on one line, ``(0.7682, 0, 0.6402)``, largest entry positive."""
    v = np.asarray(v, dtype=float)
    if v.size and v[np.argmax(np.abs(v))] < 0:
        v = -v
    return "(" + ", ".join("0" if abs(x) < 5e-13 * max(np.abs(v).max(), 1e-300) else f"{x:.4g}" for x in v) + ")"


def _sample_value(s: sp.Symbol, rng: random.Random, scale: int) -> sp.Rational:
    x = sp.Rational(rng.randint(11, 97), rng.randint(3, 13)) * sp.Integer(10) ** scale
    if s.is_positive or s.is_nonnegative:
        return x
    if s.is_negative or s.is_nonpositive:
        return -x
    return x if rng.random() < 0.5 else -x


def _rank_at(S: sp.Matrix, point: dict, floats: bool) -> tuple[int, np.ndarray] | None:
    """Rank of S at ``point`` and a basis of its null space (columns); None at a pole."""
    A = S.xreplace(point)
    if A.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or A.free_symbols:
        return None
    n = A.rows
    if not floats and all(e.is_Rational for e in A):
        r = A.rank()
        null = A.nullspace() if r < n else []
        N = np.array([[float(x) for x in v] for v in null]).T if null else np.zeros((n, 0))
        return r, N
    if floats:
        X = np.array([[complex(sp.N(e)) for e in A.row(i)] for i in range(n)])
        if np.abs(X.imag).max() > 0:
            return None
        X = X.real
        if not np.all(np.isfinite(X)):
            return None
        r = int(np.linalg.matrix_rank(X))
        _, _, vt = np.linalg.svd(X)
        return r, vt[r:].T
    import mpmath
    with mpmath.workdps(50):
        X = mpmath.matrix([[sp.N(e, 50) for e in A.row(i)] for i in range(n)])
        if any(not mpmath.isfinite(x) or mpmath.im(x) != 0 for x in X):
            return None
        X = mpmath.matrix([[mpmath.re(X[i, j]) for j in range(n)] for i in range(n)])
        U, sv, V = mpmath.svd_r(X)
        big = max(abs(x) for x in sv)
        r = sum(1 for x in sv if abs(x) > mpmath.mpf(10) ** -30 * big)
        order = sorted(range(n), key=lambda i: -abs(sv[i]))
        N = np.array([[float(V[i, j]) for j in range(n)] for i in order[r:]]).T if r < n else np.zeros((n, 0))
    return r, N


def generic_rank(M: Any, points: int = 3) -> tuple[int, np.ndarray, dict | None]:
    """Rank of a symbolic matrix for almost every value of its symbols, and its null space there.

    The rank is taken at up to ``points`` pseudo-random rational points
    (fixed seed: the answer is reproducible), exactly where the entries
    evaluate to rationals; the largest rank found is the generic rank (a full
    rank at one point proves it).  For a matrix with float coefficients the
    rank at each point is numpy's numeric rank (see the module notes).

    Parameters
    ----------
    M : (n, n) sympy.Matrix or array_like of sympy expressions

    Returns
    -------
    rank : int
    null : (n, n - rank) ndarray
        A basis of the null space at the point that gave the rank (floats;
        for a stiffness: the free motions there).
    point : dict or None
        That point (symbol -> value), None for a matrix of numbers.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k", positive=True)
    >>> generic_rank(sp.Matrix([[k, k], [k, k]]))[0]
    1
    >>> generic_rank(sp.Matrix([[k, 1], [1, k]]))[0]        # singular only at k = 1
    2
    """
    S = sp.Matrix(M)
    n = S.rows
    syms = sorted(S.free_symbols, key=lambda x: x.name)
    floats = bool(S.atoms(sp.Float))
    rng = random.Random(1571)
    best = None
    tried = 0
    while tried < 4 * points and (best is None or tried < points):
        scale = (0, 3, 6)[tried % 3] if floats else 0
        pt = {x: _sample_value(x, rng, scale) for x in syms}
        tried += 1
        got = _rank_at(S, pt, floats)
        if got is None:
            continue
        if best is None or got[0] > best[0]:
            N = got[1]
            if N.shape[1]:
                N = np.linalg.qr(N)[0]          # orthonormal columns (an exact basis is not normalised)
            best = (got[0], N, pt or None)
        if best[0] == n:
            break
    if best is None:
        raise InvalidParameterError("M", M, "cannot be evaluated at any sample point (a pole everywhere tried)")
    return best


def _singular_message(S: sp.Matrix, rank: int, null: np.ndarray, point: dict | None) -> str:
    n = S.rows
    dirs = "; ".join(_vec_text(null[:, j]) for j in range(null.shape[1]))
    word = "direction" if null.shape[1] == 1 else "directions"
    at = ""
    if point and null.shape[1]:
        # is the null space the same at a second point? then it does not depend on the symbols
        other = generic_rank(S.xreplace({s: v * 2 + 1 for s, v in point.items()}), points=1) \
            if not S.atoms(sp.Float) else None
        if other is not None and other[0] == rank:
            P1 = null @ np.linalg.pinv(null)
            P2 = other[1] @ np.linalg.pinv(other[1])
            if not np.allclose(P1, P2, atol=1e-9):
                at = " at " + ", ".join(f"{s} = {v}" for s, v in point.items()) + " (it depends on the symbols)"
    return (f"is singular for every value of its symbols (generic rank {rank} < {n}); null {word}{at} {dirs} "
            "(for a stiffness: the free motions)")


def _once(f):
    """``f`` computed once per distinct expression: the equal entries of a symmetric matrix cost one.

    Exact: an entry equal (structurally, ``==``) to an earlier one is given that entry's result.
    """
    done: dict = {}

    def g(e):
        if e not in done:
            done[e] = f(e)
        return done[e]

    return g


def invert(M: Matrix, name: str = "matrix") -> Matrix:
    """Inverse of a square compliance or stiffness matrix, numeric or symbolic.

    Parameters
    ----------
    M : (n, n) ndarray or sympy.Matrix
    name : str
        What ``M`` is, for the error message (``"compliance of arm 1"``).

    Returns
    -------
    (n, n) ndarray (symmetrised) or sympy.Matrix (entries cancelled one by one)
        A symbolic matrix singular only for special values of its symbols
        gets its generic inverse (see the module notes).

    Raises
    ------
    SingularStiffnessError
        If ``M`` is singular (numerically: SVD rank below ``n``; symbolically:
        generic rank below ``n``, :func:`generic_rank`), naming the null
        directions (the free motions of a stiffness).
    """
    if is_symbolic_matrix(M):
        S = sp.Matrix(M)
        n = S.rows
        if n == 0:
            return S
        rank, null, point = generic_rank(S)
        floats = bool(S.atoms(sp.Float))
        if rank < n and floats:
            raise SingularStiffnessError(name, S, _singular_message(S, rank, null, point))
        det = sp.cancel(S.det(method="berkowitz"))
        if det == 0:
            raise SingularStiffnessError(name, S, _singular_message(S, rank, null, point) if rank < n
                                         else "is singular (its determinant is identically 0)")
        if n <= 3:
            entry = _once(lambda e: sp.cancel(sp.together(e) / det))
            if S == S.T:  # a symmetric matrix has a symmetric inverse: the upper triangle, mirrored
                out = sp.zeros(n, n)
                for i in range(n):
                    for j in range(i, n):
                        out[i, j] = out[j, i] = entry(S.cofactor(j, i))
                return out
            return S.adjugate().applyfunc(entry)
        return cancel_entries(S.inv(method="LU"))
    A = np.asarray(M, dtype=float)
    if A.shape[0] == 0:
        return A.copy()
    rank = np.linalg.matrix_rank(A)
    if rank < A.shape[0]:
        _, _, vt = np.linalg.svd(A)
        raise SingularStiffnessError(
            name, A, f"is singular to working precision (rank {rank} < {A.shape[0]}); null direction "
            f"{_vec_text(vt[-1])}")
    return _symmetrize(np.linalg.inv(A))
