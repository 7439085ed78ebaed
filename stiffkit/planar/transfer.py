"""Transfer of an element compliance to the top-plate point, Nagai & Liu eqs. (23)-(27).

The module compliance of element ``ij`` expressed in the base frame and about
the origin ``O_T`` of the top-plate frame is (eq. (27))::

    ^B C*_ij = G_ij C*_ij G_ij^T,
    G_ij = [[^B R_ij, ^B R_ij [^ij P_T x]^T],
            [0,       1                    ]],

with ``[a x] = [-a_y, a_x]`` (a row) and ``^ij P_T`` the position of ``O_T``
in frame ``Sigma_ij``.  Because ``^B R_ij [^ij P_T x]^T = [(^B R_ij ^ij P_T) x]^T``
(a rotation commutes with the planar cross product), the top-right column is
``(-d_y, d_x)`` with ``d = O_T - O_ij`` in base axes.  The last column of
``G_ij`` is the unit-load direction ``u_ij = (-d_y, d_x, 1)`` of joint ``ij``:
the joint's compliance ``diag(0, 0, 1/K)`` becomes ``(1/K) u u^T``.

Mechanically: a twist ``(dx, dy, dtheta)`` of frame ``ij`` moves the plate
point by ``(dx - d_y dtheta, dy + d_x dtheta, dtheta)`` and a plate load
``(fx, fy, mz)`` is the load ``(fx, fy, mz + d_x fy - d_y fx)`` at ``O_ij``.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from ..checks import is_symbolic

__all__ = ["transfer_matrix", "module_compliance", "load_direction"]


def transfer_matrix(c: Any, s: Any, d: Any, symbolic: bool | None = None) -> Any:
    """``G_ij`` of eq. (27).

    Parameters
    ----------
    c, s : float or sympy expression
        Cosine and sine of the angle of ``Sigma_ij`` in the base frame.
    d : (2,) sequence
        ``O_T - O_ij`` in base axes, m.
    symbolic : bool, optional
        Force a sympy (True) or float (False) result; default: sympy when an
        input is symbolic.

    Returns
    -------
    (3, 3) ndarray or sympy.Matrix
    """
    dx, dy = d
    if symbolic is None:
        symbolic = any(is_symbolic(v) for v in (c, s, dx, dy))
    if symbolic:
        return sp.Matrix([[c, -s, -dy], [s, c, dx], [0, 0, 1]])
    return np.array([[c, -s, -dy], [s, c, dx], [0.0, 0.0, 1.0]], dtype=float)


def load_direction(d: Any, symbolic: bool | None = None) -> Any:
    """Unit-load direction ``u = (-d_y, d_x, 1)`` of a revolute joint at ``O_T - d``."""
    dx, dy = d
    if symbolic is None:
        symbolic = is_symbolic(dx) or is_symbolic(dy)
    if symbolic:
        return sp.Matrix([-dy, dx, 1])
    return np.array([-dy, dx, 1.0], dtype=float)


def module_compliance(element: Any, G: Any) -> Any:
    """``^B C*_ij = G C*_ij G^T``, Nagai & Liu eq. (27).

    Parameters
    ----------
    element : (3, 3) ndarray or sympy.Matrix
        ``C*_ij`` in ``Sigma_ij``.
    G : (3, 3) ndarray or sympy.Matrix
        :func:`transfer_matrix` of element ``ij``.
    """
    if is_sympy_matrix(element) or is_sympy_matrix(G):
        E, Gm = sp.Matrix(element), sp.Matrix(G)
        return (Gm * E * Gm.T).applyfunc(sp.expand)
    G = np.asarray(G, dtype=float)
    return G @ np.asarray(element, dtype=float) @ G.T
