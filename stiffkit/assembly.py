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
  joints) is reported the same way by :func:`~stiffkit.matrices.invert`.
* Matrices are numpy arrays or sympy matrices throughout; converting them, cancelling entry by entry,
  the generic rank of a symbolic matrix and the inverse with its singularity report live in
  :mod:`stiffkit.matrices` (:func:`~stiffkit.matrices.invert`, :func:`~stiffkit.matrices.generic_rank`),
  importable from here as well.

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

from typing import Any, Sequence

import numpy as np

from .checks import check_stiffness, is_infinite, is_symbolic, is_sympy_matrix
from .checks import sp  # sympy, imported on first use
from .errors import InvalidParameterError, ShapeError, SingularStiffnessError
# the matrix helpers every step uses (and that the engines call as assembly.invert, ...)
from .matrices import (_once, _symmetrize, _vec_text, as_matrix, cancel_entries,  # noqa: F401
                       generic_rank, invert, is_symbolic_matrix)

__all__ = [
    "joint_compliance",
    "arm_sum",
    "stiffness_sum",
    "parallel_sum",
    "passive_limit",
    "passive_limit_substitute",
]

Matrix = Any  # numpy.ndarray of float, or sympy.Matrix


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
