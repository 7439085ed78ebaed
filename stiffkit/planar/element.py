"""Link sections and element compliances of the planar procedure (Nagai & Liu §III-B, §III-D).

* :class:`Beam` -- an Euler-Bernoulli link section ``(E, A, I)``.
* :func:`link_compliance` -- the link compliance ``C_L`` of §III-D, expressed
  in the link's own D-H frame (x along the link, from its first joint to its
  second): tip deflection ``(dx, dy, dtheta)`` per tip load ``(fx, fy, mz)``
  of a cantilever clamped at the first joint::

      C_L = [[L/(E A), 0,             0           ],
             [0,       L^3/(3 E I),   L^2/(2 E I) ],
             [0,       L^2/(2 E I),   L/(E I)     ]]

  (``C_La, C_Lb, C_Lc, C_Ld`` in the paper's notation).
* :func:`joint_compliance` -- ``C*_Jij = diag(0, 0, 1/K_Jij)``.
* :func:`element_compliance` -- Nagai & Liu eq. (11): ``C*_ij = C*_Jij +
  R^T C_L R`` with ``R = ^{i(j-1)}R_ij`` the 3x3 rotation from the frame of
  joint ``ij`` to that of joint ``i(j-1)``.

Every function returns a float ndarray when all inputs are numbers and a sympy
Matrix when one is symbolic.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from ..checks import check_positive, check_stiffness, is_infinite, is_symbolic
from ..errors import InvalidParameterError

__all__ = ["Beam", "link_compliance", "joint_compliance", "element_compliance", "rotation",
           "exact"]


def exact(x: Any) -> Any:
    """For symbolic work: an integral float becomes a sympy Integer (``0.0 -> 0``).

    Other values are returned unchanged, so symbolic results read ``L11**2``
    rather than ``1.0*L11**2`` when a coordinate was given as ``0``.
    """
    if isinstance(x, float) and math.isfinite(x) and x.is_integer():
        return sp.Integer(int(x))
    return x


class Beam:
    """An Euler-Bernoulli link section.

    Parameters
    ----------
    E : float or sympy expression
        Young's modulus, Pa (> 0).
    A : float or sympy expression
        Cross-sectional area, m^2 (> 0).
    I : float or sympy expression
        Second moment of area about the out-of-plane axis, m^4 (> 0).

    Attributes
    ----------
    E, A, I
        The validated values (float or sympy).
    height, width
        In-plane and out-of-plane dimensions of a rectangular section made by
        :meth:`rectangular`; ``None`` for a plain ``Beam``.

    Raises
    ------
    InvalidParameterError
        Naming ``E``, ``A`` or ``I`` when one is not a positive number.

    Examples
    --------
    >>> b = Beam.rectangular(2.0e11, 0.016, 0.012)
    >>> round(b.A * 1e6, 6), round(b.I * 1e12, 3)
    (192.0, 4096.0)
    """

    def __init__(self, E: Any, A: Any, I: Any):
        self.E = check_positive("E", E)
        self.A = check_positive("A", A)
        self.I = check_positive("I", I)
        self.height = None
        self.width = None

    @classmethod
    def rectangular(cls, E: Any, height: Any, width: Any) -> "Beam":
        """Rectangular section: ``A = height*width``, ``I = width*height**3/12``.

        ``height`` is the in-plane dimension (perpendicular to the link axis
        in the plane of motion), ``width`` the out-of-plane one, both in m.
        """
        h = check_positive("height", height)
        w = check_positive("width", width)
        beam = cls(E, h * w, w * h**3 / 12)
        beam.height = h
        beam.width = w
        return beam

    @property
    def symbolic(self) -> bool:
        return any(is_symbolic(v) for v in (self.E, self.A, self.I))

    def __repr__(self) -> str:
        if self.height is not None:
            return f"Beam.rectangular(E={self.E!r}, height={self.height!r}, width={self.width!r})"
        return f"Beam(E={self.E!r}, A={self.A!r}, I={self.I!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Beam) and (self.E, self.A, self.I) == (other.E, other.A, other.I)

    __hash__ = None  # mutable-free but compared by value


def _zeros(symbolic: bool):
    return sp.zeros(3, 3) if symbolic else np.zeros((3, 3))


def link_compliance(beam: Beam | None, length: Any) -> Any:
    """Link compliance ``C_L`` of Nagai & Liu §III-D in the link's frame (x along the link).

    Parameters
    ----------
    beam : stiffkit.planar.Beam or None
        The section; ``None`` is a rigid link (compliance 0).
    length : float or sympy expression
        Link length ``L``, m (> 0).

    Returns
    -------
    (3, 3) ndarray or sympy.Matrix
        Order ``(x, y, theta)`` / ``(fx, fy, mz)``; units m/N, 1/N, rad/(N*m).
    """
    L = check_positive("length", length)
    if beam is None:
        return _zeros(is_symbolic(L))
    if not isinstance(beam, Beam):
        raise InvalidParameterError("beam", beam, "must be a Beam or None (rigid)")
    E, A, I = beam.E, beam.A, beam.I
    a = L / (E * A)
    b = L**3 / (3 * E * I)
    c = L**2 / (2 * E * I)
    d = L / (E * I)
    if is_symbolic(L) or beam.symbolic:
        E, A, I, L = (exact(v) for v in (E, A, I, L))
        a, b, c, d = L / (E * A), L**3 / (3 * E * I), L**2 / (2 * E * I), L / (E * I)
        return sp.Matrix([[a, 0, 0], [0, b, c], [0, c, d]])
    return np.array([[a, 0.0, 0.0], [0.0, b, c], [0.0, c, d]])


def joint_compliance(stiffness: Any, name: str = "stiffness") -> Any:
    """``C*_Jij = diag(0, 0, 1/K_Jij)`` of a revolute joint (any frame at the joint).

    A rigid joint (``inf`` / ``oo``) gives 0.  A passive joint (0) has no finite
    compliance: pass a sympy symbol for it (the paper's temporary ``K_JPij``).

    Raises
    ------
    InvalidParameterError
        For a negative stiffness or for 0 (passive).
    """
    k = check_stiffness(name, stiffness)
    sym = is_symbolic(k) and not is_infinite(k)
    if is_infinite(k):
        return _zeros(False)
    if k == 0:
        raise InvalidParameterError(name, stiffness, "is passive (0): its compliance is infinite; "
                                    "give a symbol to keep it as the paper's K_JPij")
    if sym:
        return sp.diag(0, 0, 1 / k)
    return np.diag([0.0, 0.0, 1.0 / k])


def rotation(c: Any, s: Any) -> Any:
    """Planar 3x3 rotation ``blkdiag([[c, -s], [s, c]], 1)`` (Nagai & Liu eqs. (8)-(11), planar)."""
    if is_symbolic(c) or is_symbolic(s):
        return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def element_compliance(joint: Any, link: Any, R: Any) -> Any:
    """Element compliance, Nagai & Liu eq. (11): ``C*_ij = C*_Jij + R^-1 C_L R``.

    Parameters
    ----------
    joint : (3, 3) ndarray or sympy.Matrix
        ``C*_Jij`` (see :func:`joint_compliance`).
    link : (3, 3) ndarray or sympy.Matrix
        ``C_L i(j-1)`` in the frame of joint ``i(j-1)`` (0 for ``j = 1``).
    R : (3, 3) ndarray or sympy.Matrix
        ``^{i(j-1)}R_ij``: maps components in frame ``ij`` to frame ``i(j-1)``.

    Returns
    -------
    (3, 3) ndarray or sympy.Matrix
        ``C*_ij`` in frame ``Sigma_ij``.
    """
    if any(is_sympy_matrix(M) for M in (joint, link, R)):
        J, CL, Rm = sp.Matrix(joint), sp.Matrix(link), sp.Matrix(R)
        return (J + Rm.T * CL * Rm).applyfunc(sp.expand)
    J, CL, Rm = (np.asarray(M, dtype=float) for M in (joint, link, R))
    return J + Rm.T @ CL @ Rm
