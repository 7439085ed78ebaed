"""A serial sub-arm of a spatial parallel mechanism (Nagai & Liu §III-C-1, steps 1-4).

An arm is ``m`` joints at points ``p_0 .. p_{m-1}`` (base frame) and
``m - 1`` links, link ``j`` from ``p_j`` to ``p_{j+1}``; the base holds
joint 0 and the rigid top plate holds joint ``m - 1``.  Consecutive points
may coincide only with a rigid (``None``) link between them, so that a
universal joint is two revolute joints at one point and a spherical joint
three.

Step 1 (frames).  The engine writes every element compliance in base-frame
axes at the joint origin ``O_ij`` -- a legitimate choice of ``Sigma_ij``
because eqs. (10) and (19) hold for any orientation of the joint frame; the
D-H frames of the paper are available for an arm built with
:meth:`Arm.from_dh` (``Arm.frames``), and the chapter shows that both
choices give the same ``^B C*_ij``.

Step 2 (eq. (10)): ``C*_ij = C*_Jij + C_Li(j-1)`` at ``O_ij``.
Step 3 (eq. (19)): moved to the reference point (:mod:`stiffkit.spatial.transfer`).
Step 4 (eq. (20)): summed (:func:`stiffkit.assembly.arm_sum`).
Passive joints are kept out of the sum as unit twists and handled by the
exact limit :func:`stiffkit.assembly.passive_limit` (eq. (22)).
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from .. import assembly
from ..checks import check_real
from ..errors import InvalidParameterError
from ..planar.arm import passive_symbol
from . import _backend as bk
from .elements import Beam, Joint, element_compliance, rotation_block
from .transfer import transfer_compliance, transfer_matrix

__all__ = ["Arm", "dh_transform", "passive_symbol"]


def dh_transform(alpha: Any, a: Any, d: Any, theta: Any):
    """Homogeneous transform of one row of modified D-H parameters (Craig).

    ``T = Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)``: from frame
    ``j-1`` to frame ``j``, whose z axis is joint ``j``'s axis and whose
    origin is on it.

    Returns
    -------
    ndarray (4, 4) or sympy.Matrix
    """
    sym = bk.any_symbolic(alpha, a, d, theta)
    cos, sin = (sp.cos, sp.sin) if sym else (math.cos, math.sin)
    ca, sa, ct, st = cos(alpha), sin(alpha), cos(theta), sin(theta)
    rows = [[ct, -st, 0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0, 0, 0, 1]]
    return sp.Matrix(rows) if sym else np.array(rows, dtype=float)


class Arm:
    """A serial spatial arm of revolute / prismatic joints and 3-D beams.

    Parameters
    ----------
    points : sequence of m array_like (3,)
        Joint positions ``O_ij`` in the base frame, m: base joint first, the
        joint on the top plate last.
    joints : sequence of m Joint
        The joints (axis in the base frame, stiffness; 0 passive, inf rigid).
    links : sequence of m-1 (Beam or None)
        Link ``j`` joins ``points[j]`` to ``points[j+1]``; ``None`` is rigid
        (compliance 0).

    Raises
    ------
    InvalidParameterError
        Naming ``points[j]``, ``joints[j]`` or ``links[j]``: wrong lengths,
        non-numeric entries, a non-Joint / non-Beam entry, coincident
        consecutive points with a ``Beam`` between them, or a beam with
        ``Iy != Iz`` whose ``y_axis`` is not perpendicular to its link.

    Examples
    --------
    >>> import math
    >>> beam = Beam(1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    >>> arm = Arm([(0, 0, 0), (1, 0, 0)], [Joint('R', (0, 0, 1), math.inf),
    ...                                    Joint('R', (0, 0, 1), 0)], [beam])
    >>> K = arm.stiffness((1, 0, 0))   # clamped cantilever, pinned about z at the tip: 3EI/L^3 in y, 12EI/L^3 in z
    >>> K.diagonal().round(6).tolist()
    [1.0, 3.0, 12.0, 1.0, 4.0, 0.0]
    """

    def __init__(self, points: Sequence[Any], joints: Sequence[Joint], links: Sequence[Beam | None]):
        points, joints, links = (bk.sequence(n, v) for n, v in
                                 (("points", points), ("joints", joints), ("links", links)))
        m = len(points)
        if m < 1:
            raise InvalidParameterError("points", points, "must hold at least one joint position")
        if len(joints) != m:
            raise InvalidParameterError("joints", joints,
                                        f"must hold one Joint per point: {m} points, {len(joints)} joints")
        if len(links) != m - 1:
            raise InvalidParameterError("links", links,
                                        f"must hold len(points) - 1 = {m - 1} entries, not {len(links)}")
        self.points = [bk.as_vector(f"points[{j}]", p) for j, p in enumerate(points)]
        for j, jt in enumerate(joints):
            if not isinstance(jt, Joint):
                raise InvalidParameterError(f"joints[{j}]", jt, "must be a Joint")
        self.joints = list(joints)
        for j, b in enumerate(links):
            if b is not None and not isinstance(b, Beam):
                raise InvalidParameterError(f"links[{j}]", b, "must be a Beam or None (rigid)")
        self.links = list(links)
        self.frames = None
        sym = self.symbolic
        for j, b in enumerate(self.links):
            d = (bk.to_sym(self.points[j + 1]) - bk.to_sym(self.points[j])) if sym \
                else self.points[j + 1] - self.points[j]
            if sym:
                coincide = bk.is_zero(bk.norm2(d, sym=True)) is True
            else:
                scale = max(1.0, float(np.abs(self.points[j]).max()), float(np.abs(self.points[j + 1]).max()))
                coincide = float(np.linalg.norm(d)) <= 1e-12 * scale
            if coincide and b is not None:
                raise InvalidParameterError(
                    f"links[{j}]", b, f"is a flexible link between coincident points[{j}] and "
                    f"points[{j + 1}]: use None (rigid) there, e.g. for a universal joint")
            if b is not None and not b.symmetric:
                try:
                    b.principal_axes(self.points[j], self.points[j + 1], sym=sym)
                except InvalidParameterError as exc:
                    raise InvalidParameterError(f"links[{j}].y_axis", exc.value, exc.reason) from None

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_dh(cls, dh: Sequence[Sequence[Any]], kinds: Sequence[str], stiffnesses: Sequence[Any],
                links: Sequence[Beam | None], base: Any = None) -> "Arm":
        """An arm from modified D-H parameters, one frame per joint (step 1).

        Parameters
        ----------
        dh : sequence of m rows (alpha_{j-1}, a_{j-1}, d_j, theta_j)
            Craig's modified D-H parameters (rad, m): row ``j`` takes frame
            ``j-1`` (the base, or ``base``, for ``j = 0``) to frame ``j``,
            whose origin is joint ``j``'s position ``O_ij`` and whose z axis
            is its axis.
        kinds : sequence of m {'R', 'P'}
        stiffnesses : sequence of m floats or sympy expressions
        links : sequence of m-1 (Beam or None)
            Straight links between consecutive joint origins.
        base : (4, 4) array_like, optional
            Pose of the frame before the first row in the base frame.

        Returns
        -------
        Arm
            With ``frames`` the list of the m 4x4 frame poses ``^B T_ij``.
        """
        dh = bk.sequence("dh", dh)
        kinds = bk.sequence("kinds", kinds)
        stiffnesses = bk.sequence("stiffnesses", stiffnesses)
        m = len(dh)
        if len(kinds) != m or len(stiffnesses) != m:
            raise InvalidParameterError("kinds", kinds, f"kinds and stiffnesses must have {m} entries like dh")
        sym = bk.any_symbolic(dh, base if base is not None else 0)
        T = (sp.eye(4) if sym else np.eye(4)) if base is None else (sp.Matrix(base) if sym else np.asarray(base, float))
        frames = []
        for j, row in enumerate(dh):
            if len(row) != 4:
                raise InvalidParameterError(f"dh[{j}]", row, "must be (alpha, a, d, theta)")
            vals = [check_real(f"dh[{j}][{k}]", v) for k, v in enumerate(row)]
            Tj = dh_transform(*vals)
            if sym and not is_sympy_matrix(Tj):
                Tj = sp.Matrix(Tj.tolist())
            T = (T * Tj).applyfunc(sp.trigsimp) if sym else T @ Tj
            frames.append(T)
        points = [T[:3, 3] if sym else T[:3, 3].copy() for T in frames]
        axes = [T[:3, 2] if sym else T[:3, 2].copy() for T in frames]
        joints = [Joint(kinds[j], axes[j], stiffnesses[j]) for j in range(m)]
        arm = cls(points, joints, links)
        arm.frames = frames
        return arm

    # ---------------------------------------------------------------- properties
    @property
    def m(self) -> int:
        """Number of joints."""
        return len(self.points)

    @property
    def symbolic(self) -> bool:
        return (any(is_sympy_matrix(p) for p in self.points)
                or any(j.symbolic for j in self.joints)
                or any(b is not None and b.symbolic for b in self.links))

    @property
    def passive(self) -> list[int]:
        """0-based indices of the passive joints."""
        return [j for j, jt in enumerate(self.joints) if jt.passive]

    def _pt(self, p, sym):
        return bk.to_sym(p) if sym else np.asarray(p, dtype=float)

    # ---------------------------------------------------------------- step 2
    def link_compliance(self, j: int, *, sym: bool | None = None):
        """Compliance of link ``j`` at its end ``points[j+1]`` in base axes (6x6; 0 if rigid)."""
        sym = self.symbolic if sym is None else sym
        b = self.links[j]
        if b is None:
            return bk.zeros(6, sym=sym)
        return b.compliance(self.points[j], self.points[j + 1], sym=sym)

    def joint_compliance(self, j: int, i: int = 1, *, sym: bool | None = None, frame=None):
        """``C*_Jij`` in base axes (or ``frame``); a passive joint as the symbol ``K_J{i}{j+1}``."""
        sym = self.symbolic if sym is None else sym
        jt = self.joints[j]
        if jt.passive:
            t = jt.unit_twist(sym=True)
            if frame is not None:
                t = rotation_block(frame, sym=True).T * t
            return t * t.T / passive_symbol(i, j + 1)
        return jt.compliance(sym=sym, frame=frame)

    def element_compliance(self, j: int, i: int = 1, *, joint: bool = True, sym: bool | None = None):
        """``C*_ij`` at ``O_ij`` in base axes, Nagai & Liu eq. (10).

        Joint ``j``'s compliance plus that of link ``j-1`` (the link that ends
        at ``O_ij``); with base axes for ``Sigma_ij`` the rotation of eq. (10)
        is the identity.  ``joint=False`` leaves the joint out (used for
        passive joints); a passive joint otherwise appears as ``1/K_J{i}{j+1}``.
        """
        sym = self.symbolic if sym is None else sym
        CJ = self.joint_compliance(j, i, sym=sym) if joint else None
        if CJ is not None and is_sympy_matrix(CJ):
            sym = True
        CL = self.link_compliance(j - 1, sym=sym) if j > 0 else None
        return element_compliance(CJ, CL, bk.eye(3, sym=sym))

    def element_compliance_dh(self, j: int):
        """``C*_ij`` in the D-H frame ``Sigma_ij`` (arms made by :meth:`from_dh`), eq. (10) as printed.

        ``C*_Jij`` is ``(1/k) e e^T`` with ``e`` the frame's z (rotation or
        translation slot); ``C_Li(j-1)`` is written in ``Sigma_i(j-1)`` and
        rotated with ``^{i(j-1)}R_ij``.  Passive joints are left out.
        """
        if self.frames is None:
            raise InvalidParameterError("frames", None, "this arm was not built with Arm.from_dh")
        sym = self.symbolic
        Rj = self.frames[j][:3, :3]
        jt = self.joints[j]
        CJ = None if jt.passive else jt.compliance(sym=sym, frame=Rj)
        if j == 0:
            return element_compliance(CJ, None, bk.eye(3, sym=sym))
        Rp = self.frames[j - 1][:3, :3]
        CLB = self.link_compliance(j - 1, sym=sym)
        Rbp = rotation_block(Rp, sym=sym)
        CL = Rbp.T * CLB * Rbp if sym else Rbp.T @ CLB @ Rbp        # C_Li(j-1) in Sigma_i(j-1)
        R = Rp.T * Rj if sym else Rp.T @ Rj                          # ^{i(j-1)}R_ij
        return element_compliance(CJ, CL, R)

    # ---------------------------------------------------------------- step 3
    def offset(self, j: int, point: Any, *, sym: bool | None = None):
        """``O_T - O_ij`` in base axes."""
        sym = self.symbolic if sym is None else sym
        return self._pt(point, sym) - self._pt(self.points[j], sym)

    def transfer_matrix(self, j: int, point: Any, *, sym: bool | None = None):
        """The matrix of eq. (19) for ``Sigma_ij`` with base axes (``^B R_ij = I``)."""
        sym = self.symbolic if sym is None else sym
        return transfer_matrix(bk.eye(3, sym=sym), self.offset(j, point, sym=sym))

    def module_compliance(self, j: int, point: Any, i: int = 1, *, joint: bool = True,
                          sym: bool | None = None):
        """``^B C*_ij``, eq. (19): element ``j`` seen at ``point`` in base axes."""
        sym = self.symbolic if sym is None else sym
        C = self.element_compliance(j, i, joint=joint, sym=sym)
        sym = sym or is_sympy_matrix(C)
        return transfer_compliance(C, bk.eye(3, sym=sym), self.offset(j, point, sym=sym))

    def passive_twists(self, point: Any, *, sym: bool | None = None) -> list:
        """Unit twists at ``point`` (base axes) of the passive joints: ``A_ij t_j``."""
        sym = self.symbolic if sym is None else sym
        out = []
        for j in self.passive:
            A = self.transfer_matrix(j, point, sym=sym)
            t = self.joints[j].unit_twist(sym=sym)
            out.append(A * t if sym else A @ t)
        return out

    # ---------------------------------------------------------------- step 4
    def compliance(self, point: Any, i: int = 1, *, sym: bool | None = None):
        """``^B C*_i``, eq. (20), passive joints as the symbols ``K_J{i}{j}``."""
        return assembly.arm_sum([self.module_compliance(j, point, i, sym=sym) for j in range(self.m)])

    def finite_compliance(self, point: Any, *, sym: bool | None = None):
        """``(C0, [t_p])``: eq. (20) without the passive joints, and their unit twists at ``point``."""
        sym = self.symbolic if sym is None else sym
        mods = [self.module_compliance(j, point, joint=not self.joints[j].passive, sym=sym)
                for j in range(self.m)]
        return assembly.arm_sum(mods), self.passive_twists(point, sym=sym)

    def stiffness(self, point: Any, name: str = "arm", *, sym: bool | None = None):
        """``^B K_i`` at ``point``: eq. (20) inverted, passive joints by the exact limit (eq. (22)).

        Raises
        ------
        SingularStiffnessError
            If the arm is rigid along a direction no passive joint frees.
        """
        C0, twists = self.finite_compliance(point, sym=sym)
        return assembly.passive_limit(C0, twists, name=f"compliance of {name}")

    def __repr__(self) -> str:
        return (f"Arm(points={[list(p) for p in self.points]!r}, joints={self.joints!r}, "
                f"links={self.links!r})")
