"""Dimension-generic assembly steps of Nagai & Liu's procedure.

These functions are shared by the planar engine (3x3 matrices, order
``(x, y, theta)``) and the spatial engine (6x6, twist/wrench order).  They
never look at the matrix size, and each accepts numpy arrays *or* sympy
matrices: the result is a numpy float array when every input is numeric and a
sympy ``Matrix`` as soon as one input is symbolic (one code path for both).

Steps (Nagai & Liu, section III-C):

* :func:`arm_sum` -- eq. (20), the compliance of a serial sub-arm is the sum of
  its module compliances ``^B C*_ij``.
* :func:`parallel_sum` -- eq. (21), the stiffness of the parallel mechanism is
  the sum of the sub-arm stiffnesses ``(^B C*_i)^-1``.
* :func:`passive_limit_substitute` -- eq. (22) the paper's way: the passive
  joint stiffnesses ``K_JPij`` are symbols, each entry is cancelled and then
  the symbol is set to 0.
* :func:`passive_limit` -- the same limit, exactly and without symbols: an arm
  whose compliance is ``C0 + sum_p (1/k_p) u_p u_p^T`` has, as every
  ``k_p -> 0``, the stiffness ``N (N^T C0 N)^-1 N^T``, where the columns of
  ``N`` span the orthogonal complement of the passive directions ``u_p``.

Conventions
-----------
* A joint of stiffness ``k`` along the unit-load direction ``u`` (for a planar
  revolute joint ``u = (-d_y, d_x, 1)`` with ``d`` the vector from the joint to
  the reference point) contributes the compliance ``(1/k) u u^T``
  (:func:`joint_compliance`).  A rigid joint (``math.inf`` / ``sympy.oo``)
  contributes 0, a passive joint (``k = 0``) contributes an *infinite*
  compliance along ``u``: it is never written as a matrix, it is passed to
  :func:`passive_limit` as a direction.  A rigid link contributes 0.
  No 1e-12 / 1e12 stand-ins anywhere.
* Singular arm compliance.  An arm whose compliance (after the passive limit)
  is singular is *rigid* along the null directions: its stiffness is infinite
  there, so it has no finite stiffness matrix.  :func:`parallel_sum` and
  :func:`passive_limit` then raise
  :class:`~stiffkit.errors.SingularStiffnessError` naming the arm (the
  ``name`` argument) and the rigid direction; they never return an
  ill-conditioned inverse.  Give that arm a flexible link (a ``Beam``) or a
  finite joint stiffness.  A mechanism compliance that is singular
  (a direction of zero stiffness, e.g. a mechanism with too many passive
  joints) is reported the same way by :func:`invert`.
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
>>> import numpy as np
>>> from stiffkit.assembly import arm_sum, parallel_sum, passive_limit
>>> C = arm_sum([np.diag([1.0, 2.0]), np.diag([1.0, 0.0])])
>>> C
array([[2., 0.],
       [0., 2.]])
>>> parallel_sum([C, C])
array([[1., 0.],
       [0., 1.]])
>>> passive_limit(np.eye(2), [np.array([1.0, 0.0])])   # free along x
array([[0., 0.],
       [0., 1.]])
"""
from __future__ import annotations

import random
from typing import Any, Sequence

import numpy as np

from .checks import _basic, check_stiffness, is_infinite, is_symbolic, is_sympy_matrix
from .checks import sp  # sympy, imported on first use
from .errors import InvalidParameterError, ShapeError, SingularStiffnessError

__all__ = [
    "is_symbolic_matrix",
    "as_matrix",
    "cancel_entries",
    "invert",
    "generic_rank",
    "joint_compliance",
    "arm_sum",
    "stiffness_sum",
    "parallel_sum",
    "passive_limit",
    "passive_limit_substitute",
]

Matrix = Any  # numpy.ndarray of float, or sympy.Matrix


# --------------------------------------------------------------------------- helpers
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


# --------------------------------------------------------------------------- steps
def joint_compliance(u: Any, k: Any, name: str = "k") -> Matrix:
    """Compliance ``(1/k) u u^T`` of a joint of stiffness ``k`` along direction ``u``.

    Parameters
    ----------
    u : (n,) array_like or sympy.Matrix
        Unit-load direction of the joint (for a planar revolute joint at ``O``
        and reference point ``T``: ``(-(T-O)_y, (T-O)_x, 1)``).
    k : float or sympy expression
        Joint stiffness (N*m/rad for a revolute joint), ``> 0`` or infinite.
    name : str
        Parameter name for error messages.

    Returns
    -------
    (n, n) ndarray or sympy.Matrix
        Zero for a rigid joint (``inf`` / ``oo``).

    Raises
    ------
    InvalidParameterError
        If ``k`` is negative, or 0 (a passive joint has infinite compliance:
        pass its ``u`` to :func:`passive_limit` instead).
    """
    k = check_stiffness(name, k)
    symbolic = is_symbolic(k) or is_symbolic_matrix(u)
    if symbolic:
        v = sp.Matrix(u)
        if is_infinite(k):
            return sp.zeros(v.rows, v.rows)
        if k == 0:
            raise InvalidParameterError(name, k, "is a passive joint (infinite compliance): "
                                        "use passive_limit with its direction")
        return (v * v.T) / k
    v = np.asarray(u, dtype=float).reshape(-1)
    if is_infinite(k):
        return np.zeros((v.size, v.size))
    if k == 0:
        raise InvalidParameterError(name, k, "is a passive joint (infinite compliance): "
                                    "use passive_limit with its direction")
    return np.outer(v, v) / k


def arm_sum(modules: Sequence[Matrix], name: str = "modules") -> Matrix:
    """Compliance of a serial sub-arm, Nagai & Liu eq. (20): ``^B C*_i = sum_j ^B C*_ij``.

    Parameters
    ----------
    modules : sequence of (n, n) ndarray or sympy.Matrix
        The module compliances ``^B C*_ij`` of one arm, all about the same
        reference point and in the same (base) axes.  A rigid element is a
        zero matrix.
    name : str
        Parameter name for error messages.

    Returns
    -------
    (n, n) ndarray or sympy.Matrix
        Sum of the modules; sympy if any module is symbolic.

    Raises
    ------
    InvalidParameterError, ShapeError
        On an empty sequence or matrices of different sizes.
    """
    modules = list(modules)
    if not modules:
        raise InvalidParameterError(name, modules, "must hold at least one matrix")
    symbolic = any(is_symbolic_matrix(M) for M in modules)
    first = as_matrix(f"{name}[0]", modules[0], symbolic)
    n = first.shape[0]
    total = first.copy() if not symbolic else sp.Matrix(first)
    for j, M in enumerate(modules[1:], start=1):
        total = total + as_matrix(f"{name}[{j}]", M, symbolic, n)
    return total


def stiffness_sum(stiffnesses: Sequence[Matrix]) -> Matrix:
    """Stiffness of arms in parallel from their stiffnesses, eq. (21) after eq. (22).

    The form both engines use once each arm's passive joints are removed
    (:func:`passive_limit`): ``^B K_r = sum_i K_i``.

    Parameters
    ----------
    stiffnesses : sequence of (n, n) ndarray or sympy.Matrix
        The arm stiffnesses, all numeric or any symbolic.

    Returns
    -------
    (n, n) ndarray or sympy.Matrix
        Entries cancelled one by one when symbolic; symmetrised (its round-off
        asymmetry removed) when numeric.
    """
    stiffnesses = list(stiffnesses)
    if not stiffnesses:
        raise InvalidParameterError("stiffnesses", stiffnesses, "must hold at least one matrix")
    total = stiffnesses[0]
    for K in stiffnesses[1:]:
        total = total + K
    if is_sympy_matrix(total):
        return cancel_entries(total)
    return 0.5 * (total + total.T)


def parallel_sum(compliances: Sequence[Matrix], name: str = "compliances") -> Matrix:
    """Stiffness of arms in parallel, Nagai & Liu eq. (21): ``K*_r = sum_i (^B C*_i)^-1``.

    Parameters
    ----------
    compliances : sequence of (n, n) ndarray or sympy.Matrix
        The sub-arm compliances ``^B C*_i`` (all finite: passive joints given
        as symbols, see :func:`passive_limit_substitute`).  For arms that have
        passive joints numerically, compute each arm stiffness with
        :func:`passive_limit` and add the stiffnesses.
    name : str
        Used in the error message (``compliances[1]``).

    Returns
    -------
    (n, n) ndarray or sympy.Matrix

    Raises
    ------
    SingularStiffnessError
        If an arm compliance is singular: that arm is rigid along some
        direction and the mechanism stiffness is infinite there.
    """
    compliances = list(compliances)
    if not compliances:
        raise InvalidParameterError(name, compliances, "must hold at least one matrix")
    symbolic = any(is_symbolic_matrix(C) for C in compliances)
    total = None
    for i, C in enumerate(compliances):
        M = as_matrix(f"{name}[{i}]", C, symbolic, None if total is None else total.shape[0])
        try:
            K = invert(M, f"{name}[{i}]")
        except SingularStiffnessError as exc:
            raise SingularStiffnessError(
                exc.name, exc.value,
                "is singular: this arm is rigid along some direction, so the stiffness of "
                "the mechanism is infinite there (" + exc.reason + ")") from None
        total = K if total is None else total + K
    return cancel_entries(total) if symbolic else total


def _nullspace_of_rows(U: Matrix, n: int, symbolic: bool) -> Matrix:
    """Columns spanning ``{x : u^T x = 0 for every column u of U}``."""
    if symbolic:
        if U.cols == 0:
            return sp.eye(n)
        basis = (U.T).nullspace()
        if not basis:
            return sp.zeros(n, 0)
        return sp.Matrix.hstack(*[cancel_entries(b) for b in basis])
    if U.shape[1] == 0:
        return np.eye(n)
    import scipy.linalg      # here, not at the top: a numeric mechanism without passive joints never needs it
    return scipy.linalg.null_space(U.T)


def passive_limit(compliance: Matrix, directions: Sequence[Any],
                  name: str = "arm compliance") -> Matrix:
    """Exact stiffness of an arm whose passive joints have stiffness -> 0.

    The arm compliance is ``C(k) = C0 + sum_p (1/k_p) u_p u_p^T`` where ``C0``
    holds every finite term (links, active joints) and ``u_p`` are the
    unit-load directions of the passive joints.  As every ``k_p -> 0``::

        lim C(k)^-1 = N (N^T C0 N)^-1 N^T,

    with the columns of ``N`` spanning the orthogonal complement of
    ``span{u_p}`` (any basis: the expression does not depend on it).  This is
    the numeric (and symbolic) counterpart of Nagai & Liu eq. (22).  With no
    passive joint it is simply ``C0^-1``; when the ``u_p`` span the whole
    space it is the zero matrix (a free arm, e.g. eq. (34)).

    Parameters
    ----------
    compliance : (n, n) ndarray or sympy.Matrix
        ``C0``, the finite part of the arm compliance.
    directions : sequence of (n,) array_like or sympy.Matrix
        ``u_p`` of the passive joints (may be empty).
    name : str
        What the arm is, for error messages.

    Returns
    -------
    (n, n) ndarray or sympy.Matrix
        The arm stiffness ``^B K_i`` (sympy when any input is symbolic).

    Raises
    ------
    SingularStiffnessError
        If ``N^T C0 N`` is singular: the arm is rigid along a direction the
        passive joints do not free, its stiffness is infinite there.

    Examples
    --------
    >>> import sympy as sp
    >>> c, k = sp.symbols("c k", positive=True)
    >>> passive_limit(sp.diag(c, c), [sp.Matrix([1, 1])])
    Matrix([
    [ 1/(2*c), -1/(2*c)],
    [-1/(2*c),  1/(2*c)]])
    """
    directions = list(directions)
    symbolic = is_symbolic_matrix(compliance) or any(is_symbolic_matrix(u) for u in directions)
    C0 = as_matrix(name, compliance, symbolic)
    n = C0.shape[0]
    if symbolic:
        cols = []
        for p, u in enumerate(directions):
            v = sp.Matrix(u)
            if v.shape != (n, 1):
                v = v.reshape(n, 1) if len(v) == n else None
            if v is None:
                raise ShapeError(f"directions[{p}]", np.empty(sp.Matrix(u).shape), f"({n},)")
            cols.append(v)
        U = sp.Matrix.hstack(*cols) if cols else sp.zeros(n, 0)
    else:
        cols = []
        for p, u in enumerate(directions):
            v = np.asarray(u, dtype=float).reshape(-1)
            if v.size != n:
                raise ShapeError(f"directions[{p}]", np.asarray(u), f"({n},)")
            cols.append(v)
        U = np.column_stack(cols) if cols else np.zeros((n, 0))
    N = _nullspace_of_rows(U, n, symbolic)
    m = N.shape[1]
    if m == 0:
        return sp.zeros(n, n) if symbolic else np.zeros((n, n))
    if not directions:
        reduced, N = C0, None
    else:
        reduced = (N.T * C0 * N) if symbolic else N.T @ C0 @ N
    try:
        Kred = invert(reduced, name)
    except SingularStiffnessError:
        where = ""
        if not symbolic:
            _, _, vt = np.linalg.svd(reduced)
            v = vt[-1] if N is None else N @ vt[-1]
            where = f" {_vec_text(v / np.max(np.abs(v)))}"
        raise SingularStiffnessError(
            name, C0, f"is rigid along a direction{where} that no passive joint frees, so its "
            "stiffness is infinite there (give a link a Beam or a joint a finite "
            "stiffness; numerically, 'rigid' means a compliance below double precision of the "
            "largest one, as next to a near-zero stand-in joint stiffness)") from None
    if N is None:
        return Kred
    if symbolic:
        return cancel_entries(N * Kred * N.T)
    return _symmetrize(N @ Kred @ N.T)


def passive_limit_substitute(stiffness: sp.MatrixBase, passive_symbols: Sequence[sp.Symbol]
                             ) -> sp.Matrix:
    """Nagai & Liu eq. (22), the paper's way: ``^B K_r = ^B K*_r |_{K_JPij = 0}``.

    Each entry is cancelled to a reduced fraction, then the passive symbols are
    set to 0 one at a time (cancelling again after each); an entry that would
    read 0/0 at the substitution is evaluated with ``sympy.limit`` instead.

    Parameters
    ----------
    stiffness : (n, n) sympy.Matrix
        ``^B K*_r`` with the passive joint stiffnesses as symbols.
    passive_symbols : sequence of sympy.Symbol
        The symbols ``K_JPij`` to send to 0.

    Returns
    -------
    (n, n) sympy.Matrix
    """
    K = sp.Matrix(stiffness)
    for s in passive_symbols:
        if not isinstance(s, sp.Symbol):
            raise InvalidParameterError("passive_symbols", s, "must be sympy Symbols")

        def sub(e, s=s):
            e = sp.cancel(sp.together(e))
            num, den = sp.fraction(e)
            d0 = den.subs(s, 0)
            if d0 == 0 or sp.cancel(d0) == 0:
                return sp.cancel(sp.limit(e, s, 0, "+"))
            return sp.cancel(num.subs(s, 0) / d0)

        K = K.applyfunc(_once(sub))
    return K
