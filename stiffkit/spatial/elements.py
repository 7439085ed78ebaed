"""Mechanical elements of the spatial engine: links (`Beam`) and joints (`Joint`).

Nagai & Liu (§III-B) describe an element by the compliance of a joint,
``C*_Jij``, and of the link before it, ``C_Li(j-1)``, each 6x6 in its own
frame, and add them in the joint frame (eq. (10)).  This module gives

- :class:`Beam`: a straight 3-D Euler-Bernoulli link with torsion, whose
  compliance is the tip compliance of a cantilever clamped at the link's
  start and loaded at its end (the ``C_Li(j-1)`` of eq. (7));
- :class:`Joint`: a revolute ('R') or prismatic ('P') joint with a spring
  about / along its axis (``C*_Jij``);
- :func:`element_compliance`: eq. (10).

Twists are (translation, rotation), wrenches (force, moment), SI units.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..checks import _basic, is_sympy_matrix, sp  # sympy, imported on first use

from ..checks import check_positive, check_stiffness, is_infinite
from ..errors import InvalidParameterError
from . import _backend as bk

__all__ = ["Beam", "Joint", "rotation_block", "element_compliance", "beam_local_compliance"]


def _sym_pi(*values):
    return sp.pi if bk.any_symbolic(*values) else math.pi


class Beam:
    """A straight, uniform 3-D Euler-Bernoulli link with Saint-Venant torsion.

    Parameters
    ----------
    E, G : float or sympy expression
        Young's and shear moduli in Pa (> 0).
    A : float or sympy expression
        Cross-section area in m^2 (> 0).
    Iy, Iz : float or sympy expression
        Second moments of area in m^4 (> 0) about the section's principal
        axes y and z (z = x cross y, x along the link from its start to its
        end).
    J : float or sympy expression
        Torsion constant in m^4 (> 0); the polar moment for a round section.
    y_axis : array_like (3,), optional
        The section's principal y direction in the base frame.  Required when
        ``Iy != Iz``; it must be perpendicular to the link (checked when the
        beam is placed in an :class:`~stiffkit.spatial.Arm`).  Ignored (but
        still validated) when ``Iy == Iz``.

    Raises
    ------
    InvalidParameterError
        A non-positive or non-real modulus or section constant, a zero
        ``y_axis``, or ``Iy != Iz`` without ``y_axis``.

    Examples
    --------
    >>> b = Beam.circular(210e9, 81e9, 0.01)
    >>> round(b.Iy * 1e12, 3), b.J == 2 * b.Iy
    (490.874, True)
    """

    def __init__(self, E: Any, G: Any, A: Any, Iy: Any, Iz: Any, J: Any, y_axis: Any = None):
        self.E = check_positive("E", E)
        self.G = check_positive("G", G)
        self.A = check_positive("A", A)
        self.Iy = check_positive("Iy", Iy)
        self.Iz = check_positive("Iz", Iz)
        self.J = check_positive("J", J)
        if y_axis is not None:
            y = bk.as_vector("y_axis", y_axis)
            sym = is_sympy_matrix(y)
            if bk.is_zero(bk.norm2(y, sym=sym)) is True:
                raise InvalidParameterError("y_axis", y_axis, "must not be the zero vector")
            y_axis = y if sym else y / np.linalg.norm(y)
        self.y_axis = y_axis
        equal = bk.is_zero(sp.sympify(self.Iy) - sp.sympify(self.Iz)) if bk.any_symbolic(self.Iy, self.Iz) \
            else math.isclose(self.Iy, self.Iz, rel_tol=1e-12)
        self.symmetric = bool(equal)
        if not self.symmetric and y_axis is None:
            raise InvalidParameterError(
                "y_axis", None,
                f"is required when Iy != Iz (Iy = {self.Iy!r}, Iz = {self.Iz!r}): "
                "give the section's principal y direction in the base frame")

    @classmethod
    def circular(cls, E: Any, G: Any, diameter: Any) -> "Beam":
        """A solid round section of the given diameter (m).

        ``A = pi d^2/4``, ``Iy = Iz = pi d^4/64``, ``J = pi d^4/32``.
        """
        d = check_positive("diameter", diameter)
        pi = _sym_pi(d, E, G)
        return cls(E, G, pi * d**2 / 4, pi * d**4 / 64, pi * d**4 / 64, pi * d**4 / 32)

    @property
    def symbolic(self) -> bool:
        return bk.any_symbolic(self.E, self.G, self.A, self.Iy, self.Iz, self.J,
                               *( [] if self.y_axis is None else list(self.y_axis)))

    def __repr__(self) -> str:
        extra = "" if self.y_axis is None else f", y_axis={list(self.y_axis)}"
        return f"Beam(E={self.E!r}, G={self.G!r}, A={self.A!r}, Iy={self.Iy!r}, Iz={self.Iz!r}, J={self.J!r}{extra})"

    def local_compliance(self, length: Any, *, sym: bool | None = None):
        """Cantilever tip compliance in the link frame (x along the link), 6x6.

        See :func:`beam_local_compliance`.
        """
        return beam_local_compliance(self, length, sym=sym)

    def compliance(self, start: Any, end: Any, *, sym: bool | None = None):
        """Tip compliance at ``end`` in base-frame axes, clamped at ``start``, 6x6.

        Twist (translation, rotation) of the free end per wrench (force,
        moment) applied at the free end, both along base axes.  This is
        ``C_Li(j-1)`` of Nagai & Liu eq. (7) rotated to the base axes
        (eqs. (8)-(9)); with ``x = (end - start)/L`` and the principal axes
        ``y``, ``z = x cross y``::

            C_ff = L/(EA) x x^T + L^3/(3 E Iz) y y^T + L^3/(3 E Iy) z z^T
            C_fm = L^2/(2 E Iz) y z^T - L^2/(2 E Iy) z y^T   (translation per moment)
            C_mm = L/(GJ) x x^T + L/(E Iy) y y^T + L/(E Iz) z z^T

        For ``Iy == Iz`` this needs no y direction:
        ``y y^T + z z^T = I - x x^T`` and ``C_fm = -L^2/(2EI) [x x]``.

        Parameters
        ----------
        start, end : array_like (3,)
            End points of the link in m, base frame.

        Returns
        -------
        ndarray (6, 6) or sympy.Matrix
            Compliance in m/N, 1/N, rad/(N m).
        """
        p0 = bk.as_vector("start", start)
        p1 = bk.as_vector("end", end)
        if sym is None:
            sym = bk.any_symbolic(*list(p0), *list(p1)) or self.symbolic
        if sym:
            p0, p1 = bk.to_sym(p0), bk.to_sym(p1)
        d = p1 - p0
        L2 = bk.norm2(d, sym=sym)
        if bk.is_zero(L2) is True:
            raise InvalidParameterError("end", end, "coincides with start: a flexible link needs a length")
        L = sp.sqrt(L2) if sym else math.sqrt(L2)
        E, G, A, Iy, Iz, J = (sp.sympify(v) if sym else v for v in
                              (self.E, self.G, self.A, self.Iy, self.Iz, self.J))
        xx = bk.outer(d, d, sym=sym) / L2
        I3 = bk.eye(3, sym=sym)
        if self.symmetric:
            Ib = Iy
            Cff = L / (E * A) * xx + L**3 / (3 * E * Ib) * (I3 - xx)
            Cfm = -L**2 / (2 * E * Ib) * bk.skew(d, sym=sym) / L
            Cmm = L / (G * J) * xx + L / (E * Ib) * (I3 - xx)
        else:
            y = self.principal_axes(p0, p1, sym=sym)
            z = bk.cross(d, y, sym=sym) / L
            yy, zz = bk.outer(y, y, sym=sym), bk.outer(z, z, sym=sym)
            Cff = L / (E * A) * xx + L**3 / (3 * E * Iz) * yy + L**3 / (3 * E * Iy) * zz
            Cfm = L**2 / (2 * E * Iz) * bk.outer(y, z, sym=sym) - L**2 / (2 * E * Iy) * bk.outer(z, y, sym=sym)
            Cmm = L / (G * J) * xx + L / (E * Iy) * yy + L / (E * Iz) * zz
        C = bk.block(Cff, Cfm, Cfm.T, Cmm, sym=sym)
        return bk.tidy(C) if sym else C

    def principal_axes(self, start, end, *, sym: bool):
        """The unit principal y axis of the section for a link from start to end.

        Raises
        ------
        InvalidParameterError
            ``y_axis`` missing, or not perpendicular to the link.
        """
        if self.y_axis is None:
            raise InvalidParameterError("y_axis", None, "is required when Iy != Iz")
        y = bk.to_sym(self.y_axis) if sym else np.asarray(self.y_axis, dtype=float)
        d = (bk.to_sym(end) - bk.to_sym(start)) if sym else np.asarray(end, float) - np.asarray(start, float)
        c = bk.dot(y, d, sym=sym)
        if sym:
            if bk.is_zero(c) is not True:
                raise InvalidParameterError("y_axis", self.y_axis,
                                            f"must be perpendicular to the link {list(d)} (y.d = {c})")
            n2 = bk.norm2(y, sym=True)
            return y / sp.sqrt(n2) if bk.is_zero(n2 - 1) is not True else y
        if abs(c) > 1e-9 * np.linalg.norm(d) * np.linalg.norm(y):
            raise InvalidParameterError("y_axis", list(self.y_axis),
                                        f"must be perpendicular to the link {d.tolist()} (cosine {c / np.linalg.norm(d) / np.linalg.norm(y):.3g})")
        y = y - c / float(np.dot(d, d)) * d    # remove round-off only
        return y / np.linalg.norm(y)


def beam_local_compliance(beam: Beam, length: Any, *, sym: bool | None = None):
    """Cantilever tip compliance ``C_L`` in the link's own frame, 6x6.

    Frame: x along the link, y and z the section's principal axes; twist
    and wrench at the free end.  This is the matrix Nagai & Liu call
    ``C_Li(j-1)`` before the rotation of eqs. (8)-(10); its planar (x, y,
    theta_z) part is their ``[[a, 0, 0], [0, b, c], [0, c, d]]`` (§III-D).

    Parameters
    ----------
    beam : Beam
    length : float or sympy expression
        Link length L in m (> 0).
    """
    L = check_positive("length", length)
    if sym is None:
        sym = bk.any_symbolic(L) or beam.symbolic
    E, G, A, Iy, Iz, J = (sp.sympify(v) if sym else v for v in
                          (beam.E, beam.G, beam.A, beam.Iy, beam.Iz, beam.J))
    C = bk.zeros(6, sym=sym)
    C[0, 0] = L / (E * A)
    C[1, 1] = L**3 / (3 * E * Iz)
    C[2, 2] = L**3 / (3 * E * Iy)
    C[1, 5] = C[5, 1] = L**2 / (2 * E * Iz)
    C[2, 4] = C[4, 2] = -L**2 / (2 * E * Iy)
    C[3, 3] = L / (G * J)
    C[4, 4] = L / (E * Iy)
    C[5, 5] = L / (E * Iz)
    return C


class Joint:
    """A revolute ('R') or prismatic ('P') joint with a spring on its axis.

    Parameters
    ----------
    kind : {'R', 'P'}
        Revolute (rotation about ``axis``) or prismatic (translation along it).
    axis : array_like (3,)
        Joint axis in the base frame.  A numeric axis is normalised.  A
        symbolic axis must be a unit vector that sympy can prove to be one
        (``sympy.simplify(a.a - 1) == 0``, e.g. ``(cos(q), sin(q), 0)``):
        normalising it would put ``sqrt(a.a)`` into every entry and, for a
        prismatic joint, silently change what the stiffness per metre means,
        so stiffkit refuses it instead.
    stiffness : float or sympy expression
        Spring stiffness in N m/rad ('R') or N/m ('P'); 0 is a passive joint,
        ``math.inf`` / ``sympy.oo`` a rigid one.

    Raises
    ------
    InvalidParameterError
        Unknown kind, zero axis, a symbolic axis not provably of unit length,
        or a negative / non-real stiffness.

    Examples
    --------
    >>> j = Joint('R', (0, 0, 2), 1e3)
    >>> j.axis.tolist(), j.passive, j.rigid
    ([0.0, 0.0, 1.0], False, False)
    """

    def __init__(self, kind: str, axis: Any, stiffness: Any):
        if kind not in ("R", "P"):
            raise InvalidParameterError("kind", kind, "must be 'R' (revolute) or 'P' (prismatic)")
        self.kind = kind
        a = bk.as_vector("axis", axis)
        if is_sympy_matrix(a):
            n2 = bk.norm2(a, sym=True)
            if bk.is_zero(n2) is True:
                raise InvalidParameterError("axis", axis, "must not be the zero vector")
            if bk.is_zero(n2 - 1) is not True:
                raise InvalidParameterError(
                    "axis", axis,
                    f"a symbolic {'prismatic' if kind == 'P' else 'revolute'} joint axis must be a unit vector "
                    f"(sympy cannot show |axis|^2 = {sp.simplify(n2)} equals 1); normalise it yourself, "
                    "e.g. (cos(q), sin(q), 0), or give numbers")
        else:
            n = float(np.linalg.norm(a))
            if n == 0.0 or not math.isfinite(n):
                raise InvalidParameterError("axis", axis, "must not be the zero vector")
            a = a / n
        self.axis = a
        self.stiffness = check_stiffness("stiffness", stiffness)

    @property
    def passive(self) -> bool:
        """True for a zero stiffness (a free joint)."""
        k = self.stiffness
        return bool(k == 0) if not _basic(k) else bool(k.is_zero)

    @property
    def rigid(self) -> bool:
        return is_infinite(self.stiffness)

    @property
    def symbolic(self) -> bool:
        return bk.any_symbolic(self.stiffness, *list(self.axis))

    def __repr__(self) -> str:
        return f"Joint({self.kind!r}, {list(self.axis)}, {self.stiffness!r})"

    def unit_twist(self, *, sym: bool):
        """The joint's unit twist at its own position, base axes, 6-vector.

        ``(axis, 0)`` for 'P', ``(0, axis)`` for 'R'.
        """
        a = bk.to_sym(self.axis) if sym else np.asarray(self.axis, float)
        z = bk.zeros(3, 1, sym=sym) if sym else np.zeros(3)
        if sym:
            return sp.Matrix.vstack(a, z) if self.kind == "P" else sp.Matrix.vstack(z, a)
        return np.concatenate([a, z]) if self.kind == "P" else np.concatenate([z, a])

    def compliance(self, *, sym: bool, frame=None):
        """Joint compliance ``C*_Jij`` (6x6) at the joint, in base axes or in ``frame``.

        ``(1/k) t t^T`` with ``t`` the unit twist; zero for a rigid joint.
        A passive joint has no finite compliance: it raises, and the
        engine treats it by projection instead (eq. (22)).

        Parameters
        ----------
        frame : (3, 3) array_like, optional
            Rotation ``^B R_ij`` of the joint frame; the result is then
            expressed in that frame (as the paper's ``C*_Jij``).
        """
        if self.passive:
            raise InvalidParameterError("stiffness", self.stiffness,
                                        "a passive joint has no finite compliance (handled by the passive limit)")
        if self.rigid:
            return bk.zeros(6, sym=sym)
        t = self.unit_twist(sym=sym)
        if frame is not None:
            Rb = rotation_block(frame, sym=sym)
            t = Rb.T @ t if not sym else Rb.T * t
        k = sp.sympify(self.stiffness) if sym else self.stiffness
        return bk.outer(t, t, sym=sym) / k


def rotation_block(R: Any, *, sym: bool | None = None):
    """``diag(R, R)`` (6x6), the rotation of a twist or wrench (eqs. (8)-(9), (16)-(17))."""
    if sym is None:
        sym = is_sympy_matrix(R) or bk.any_symbolic(*np.asarray(R, dtype=object).ravel().tolist())
    R = sp.Matrix(R) if sym else np.asarray(R, dtype=float)
    return bk.blockdiag(R, R, sym=sym)


def element_compliance(C_joint: Any, C_link: Any, R: Any):
    """Compliance of the ij-th mechanical element, Nagai & Liu eq. (10).

    ``C*_ij = C*_Jij + diag(R, R)^-1 C_Li(j-1) diag(R, R)`` with
    ``R = ^{i(j-1)}R_ij``, the rotation from the joint frame ``Sigma_ij``
    to the previous frame ``Sigma_i(j-1)`` in which the link compliance is
    written.

    .. note:: As printed, eq. (10) multiplies by ``diag(R, R)^-1`` on the
       left and ``diag(R, R)`` on the right: that is the congruence
       ``Rb^T C_L Rb`` only because ``R^-1 = R^T``; both twist and wrench
       rotate the same way (eqs. (8), (9)).

    Parameters
    ----------
    C_joint : (6, 6) array_like or None
        ``C*_Jij`` in ``Sigma_ij``; None for a rigid joint.
    C_link : (6, 6) array_like or None
        ``C_Li(j-1)`` in ``Sigma_i(j-1)``; None for a rigid link (or ``j = 1``).
    R : (3, 3) array_like
        ``^{i(j-1)}R_ij``.

    Returns
    -------
    ndarray (6, 6) or sympy.Matrix
    """
    sym = any(is_sympy_matrix(M) for M in (C_joint, C_link, R))
    Rb = rotation_block(R, sym=sym)
    out = bk.zeros(6, sym=sym)
    if C_joint is not None:
        out = out + (sp.Matrix(C_joint) if sym else np.asarray(C_joint, float))
    if C_link is not None:
        CL = sp.Matrix(C_link) if sym else np.asarray(C_link, float)
        out = out + (Rb.T * CL * Rb if sym else Rb.T @ CL @ Rb)
    return out
