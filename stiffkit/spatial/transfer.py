"""Moving a compliance to the reference point: Nagai & Liu eqs. (13)-(19) and (27).

The element compliance ``C*_ij`` lives at the origin ``O_ij`` of the joint
frame ``Sigma_ij``.  Seen from the top plate ``Sigma_T`` it is (eq. (19))::

    ^B C*_ij = A C*_ij A^T,   A = [[^B R_ij, -^B R_ij [^ij P_T x]],
                                   [0,        ^B R_ij           ]]

where ``^ij P_T`` is the position of ``O_T`` in ``Sigma_ij``.  ``A`` maps a
small twist of ``Sigma_ij`` (in ``Sigma_ij``) to the twist it causes at
``O_T`` (in base axes): the translation picks up ``theta x (O_T - O_ij)``.

The planar transfer, eq. (27), is the same matrix restricted to the
(x, y, theta_z) rows and columns: with ``R`` a rotation about z and ``P``
in the xy-plane, ``-R [P x] e_z = R (e_z x P) = R [P x]^T`` in the paper's
planar notation ``[a x] = [-a_y, a_x]``.  :func:`transfer_matrix`
therefore serves both: give it a 2x2 ``R`` and a 2-vector ``P`` and it
returns the 3x3 matrix of eq. (27).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from ..errors import ShapeError
from . import _backend as bk
from .elements import rotation_block

__all__ = ["transfer_matrix", "transfer_compliance", "jacobian_ijT", "module_compliance_eq18",
           "transfer_stiffness"]


def _prep(R: Any, P: Any):
    sym = is_sympy_matrix(R) or is_sympy_matrix(P) or bk.any_symbolic(
        *np.asarray(R, dtype=object).ravel().tolist(), *np.asarray(P, dtype=object).ravel().tolist())
    Rm = sp.Matrix(R) if sym else np.asarray(R, dtype=float)
    Pv = sp.Matrix(list(np.asarray(P, dtype=object).ravel()) if not is_sympy_matrix(P) else list(P)) \
        if sym else np.asarray(P, dtype=float).ravel()
    n = Rm.shape[0]
    if Rm.shape not in ((2, 2), (3, 3)):
        raise ShapeError("R", np.empty(Rm.shape), "(3, 3) or (2, 2)")
    if len(Pv) != n:
        raise ShapeError("P", np.empty((len(Pv),)), f"({n},)")
    return Rm, Pv, sym, n


def transfer_matrix(R: Any, P: Any):
    """The matrix of eq. (19) (spatial, 6x6) or eq. (27) (planar, 3x3).

    Parameters
    ----------
    R : (3, 3) or (2, 2) array_like
        ``^B R_ij``: rotation from the joint frame to the base frame.
    P : (3,) or (2,) array_like
        ``^ij P_T``: the reference point ``O_T`` in the joint frame, m.

    Returns
    -------
    ndarray (6, 6) / (3, 3) or sympy.Matrix
        ``[[R, -R [P x]], [0, R]]`` (spatial) or ``[[R, R [P x]^T], [0, 1]]``
        (planar).

    Examples
    --------
    >>> A = transfer_matrix(np.eye(2), [1.0, 0.0])     # rotation at O moves O_T = (1, 0) along +y
    >>> A.tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0], [0.0, 0.0, 1.0]]
    """
    Rm, Pv, sym, n = _prep(R, P)
    if n == 3:
        return bk.block(Rm, -(Rm * bk.skew(Pv, sym=True) if sym else Rm @ bk.skew(Pv, sym=False)),
                        bk.zeros(3, sym=sym), Rm, sym=sym)
    # planar: e_z x P = (-P_y, P_x)
    col = sp.Matrix([-Pv[1], Pv[0]]) if sym else np.array([-Pv[1], Pv[0]])
    top = Rm * col if sym else Rm @ col
    A = bk.zeros(3, sym=sym)
    A[:2, :2] = Rm
    A[0, 2], A[1, 2] = top[0], top[1]
    A[2, 2] = 1
    return A


def transfer_compliance(C: Any, R: Any, P: Any):
    """``^B C*_ij = A C*_ij A^T`` (eq. (19) spatial, eq. (27) planar).

    Parameters
    ----------
    C : (6, 6) or (3, 3) array_like
        Compliance at ``O_ij`` in ``Sigma_ij``.
    R, P
        As in :func:`transfer_matrix`.
    """
    A = transfer_matrix(R, P)
    if is_sympy_matrix(A) or is_sympy_matrix(C):
        A, C = sp.Matrix(A), sp.Matrix(C)
        return bk.tidy(A * C * A.T)
    C = np.asarray(C, dtype=float)
    return A @ C @ A.T


def transfer_stiffness(K: Any, R: Any, P: Any):
    """A stiffness moved like :func:`transfer_compliance`: ``A^-T K A^-1``."""
    A = transfer_matrix(R, P)
    if is_sympy_matrix(A) or is_sympy_matrix(K):
        Ai = sp.Matrix(A).inv()
        return bk.tidy(Ai.T * sp.Matrix(K) * Ai)
    Ai = np.linalg.inv(A)
    return Ai.T @ np.asarray(K, float) @ Ai


def jacobian_ijT(R_ijT: Any, P_ijT: Any):
    """``J_ijT`` of eq. (14): ``[[R, [P x] R], [0, R]]`` with ``R = ^ij R_T``, ``P = ^ij P_T``.

    Maps the top plate's twist in ``Sigma_T`` to the twist of ``Sigma_ij``
    rigidly attached to it (eq. (13)).
    """
    Rm, Pv, sym, n = _prep(R_ijT, P_ijT)
    if n != 3:
        raise ShapeError("R_ijT", np.empty(Rm.shape), "(3, 3)")
    S = bk.skew(Pv, sym=sym)
    return bk.block(Rm, S * Rm if sym else S @ Rm, bk.zeros(3, sym=sym), Rm, sym=sym)


def module_compliance_eq18(C: Any, R_BT: Any, R_ijT: Any, P_ijT: Any):
    """``^B C*_ij`` by eq. (18): ``diag(^B R_T) J^-1 C* J^-T diag(^B R_T)^-1``.

    Kept to show numerically that eq. (18) reduces to eq. (19).
    """
    J = jacobian_ijT(R_ijT, P_ijT)
    sym = is_sympy_matrix(J)
    Rb = rotation_block(R_BT, sym=sym)
    if sym:
        Ji = J.inv()
        return bk.tidy(Rb * Ji * sp.Matrix(C) * Ji.T * Rb.inv())
    Ji = np.linalg.inv(J)
    return Rb @ Ji @ np.asarray(C, float) @ Ji.T @ np.linalg.inv(Rb)
