"""A serial sub-arm of a planar parallel mechanism (Nagai & Liu steps 1-4).

Frames (step 1).  Joint ``j`` of an arm (0-based here, ``ij`` with
``j+1`` in the paper) carries the D-H frame ``Sigma_ij``: origin at the joint,
z out of the plane, **x along the outgoing link** ``j`` (from ``points[j]`` to
``points[j+1]``).  The last joint (on the top plate) has no outgoing link; its
frame has its axes parallel to the base, like the top-plate frame
``Sigma_T`` (in Fig. 5 of the paper ``Sigma_13 = Sigma_23 = Sigma_T``).  The
link compliance ``C_L`` of link ``j`` is written in ``Sigma_ij`` (x along the
link) and element ``j+1`` sees it through ``^{ij}R_i(j+1)``, which is why the
paper's eq. (28) shows ``C_L11b`` at (1,1) and ``C_L11a`` at (2,2) of
``C*_12``: frame ``Sigma_12``'s x axis runs along link 12, at +90 degrees to
link 11, so link 11 lies along ``-y_12``.

Passive joints (stiffness 0) are kept as the paper's temporary symbols
``K_J{i}{j}`` (1-based, positive) in the per-step accessors, and as exact
load directions in :meth:`Arm.stiffness`.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from .. import assembly
from ..checks import check_real, check_stiffness, is_infinite, is_symbolic
from ..errors import InvalidParameterError
from .element import Beam, exact, element_compliance, joint_compliance, link_compliance, rotation
from .transfer import load_direction, module_compliance, transfer_matrix

__all__ = ["Arm", "passive_symbol"]


def passive_symbol(i: int, j: int) -> sp.Symbol:
    """The paper's temporary passive-joint stiffness ``K_J{i}{j}`` (1-based indices)."""
    return sp.Symbol(f"K_J{i}{j}", positive=True)


class Arm:
    """A serial planar arm of revolute joints and Euler-Bernoulli links.

    Parameters
    ----------
    points : sequence of m (x, y) pairs
        Joint positions in the base frame, m: base joint first, the joint on
        the top plate last.
    joints : sequence of m stiffnesses
        Revolute-joint stiffnesses, N*m/rad: 0 passive, ``math.inf`` /
        ``sympy.oo`` rigid, any number > 0 or sympy expression.
    links : sequence of m-1 entries
        A :class:`Beam` or ``None`` (rigid); link ``j`` runs from
        ``points[j]`` to ``points[j+1]``.

    Raises
    ------
    InvalidParameterError
        Naming ``points[j]``, ``joints[j]`` or ``links[j]``: a non-numeric
        value, a negative stiffness, coincident consecutive points, list
        lengths that do not match.
    """

    def __init__(self, points: Sequence[Sequence[Any]], joints: Sequence[Any],
                 links: Sequence[Beam | None]):
        for nm, v in (("points", points), ("joints", joints), ("links", links)):
            if isinstance(v, (str, bytes)) or not hasattr(v, "__len__"):
                raise InvalidParameterError(nm, v, "must be a sequence")
        m = len(points)
        if m < 1:
            raise InvalidParameterError("points", points, "must hold at least one joint position")
        if len(joints) != m:
            raise InvalidParameterError(
                "joints", joints, f"must hold one stiffness per point: {m} points, {len(joints)} joints")
        if len(links) != m - 1:
            raise InvalidParameterError(
                "links", links, f"must hold len(points) - 1 = {m - 1} entries, not {len(links)}")
        pts = []
        for j, p in enumerate(points):
            if isinstance(p, (str, bytes)) or not hasattr(p, "__len__") or len(p) != 2:
                raise InvalidParameterError(f"points[{j}]", p, "must be an (x, y) pair")
            pts.append((check_real(f"points[{j}][0]", p[0]), check_real(f"points[{j}][1]", p[1])))
        self.points = pts
        self.joints = [check_stiffness(f"joints[{j}]", k) for j, k in enumerate(joints)]
        for j, b in enumerate(links):
            if b is not None and not isinstance(b, Beam):
                raise InvalidParameterError(f"links[{j}]", b, "must be a Beam or None (rigid)")
        self.links = list(links)
        if self.symbolic:
            self.points = [(exact(x), exact(y)) for x, y in self.points]
            self.joints = [exact(k) for k in self.joints]
            pts = self.points
        self.lengths = []
        self._cs = []
        sym = self.symbolic
        for j in range(m - 1):
            (x0, y0), (x1, y1) = pts[j], pts[j + 1]
            dx, dy = x1 - x0, y1 - y0
            if sym:
                dx, dy = sp.sympify(dx), sp.sympify(dy)
                if dx == 0 and dy == 0:
                    raise InvalidParameterError(f"points[{j + 1}]", points[j + 1],
                                                f"coincides with points[{j}]: link {j} has length 0")
                r2 = sp.factor_terms(sp.expand(dx**2 + dy**2))
                if r2.has(sp.sin, sp.cos):
                    r2 = sp.trigsimp(r2)
                L = sp.sqrt(r2)
                if L.is_positive is False:
                    raise InvalidParameterError(f"links[{j}] length", L, "must be > 0")
                c, s = sp.cancel(dx / L), sp.cancel(dy / L)
            else:
                dx, dy = float(dx), float(dy)
                L = float(np.hypot(dx, dy))
                scale = max(1.0, abs(x0), abs(y0), abs(x1), abs(y1))
                if L <= 1e-12 * scale:
                    raise InvalidParameterError(f"points[{j + 1}]", points[j + 1],
                                                f"coincides with points[{j}]: link {j} has length 0")
                c, s = dx / L, dy / L
            self.lengths.append(L)
            self._cs.append((c, s))
        self._cs.append((1, 0) if self.symbolic else (1.0, 0.0))

    # ------------------------------------------------------------------ properties
    @property
    def m(self) -> int:
        """Number of joints."""
        return len(self.points)

    @property
    def symbolic(self) -> bool:
        """True when a point, a finite joint stiffness or a link section is symbolic."""
        return (any(is_symbolic(v) for p in self.points for v in p)
                or any(is_symbolic(k) and not is_infinite(k) for k in self.joints)
                or any(b is not None and b.symbolic for b in self.links))

    @property
    def passive(self) -> list[int]:
        """0-based indices of the passive joints (stiffness exactly 0)."""
        return [j for j, k in enumerate(self.joints) if not is_infinite(k) and k == 0]

    def frame(self, j: int) -> tuple[tuple[Any, Any], tuple[Any, Any]]:
        """Origin and ``(cos, sin)`` of the x axis of ``Sigma_ij`` in the base frame (step 1)."""
        return self.points[j], self._cs[j]

    def frames(self) -> list[tuple[tuple[Any, Any], tuple[Any, Any]]]:
        """All D-H frames of the arm (see the module docstring)."""
        return [self.frame(j) for j in range(self.m)]

    # ------------------------------------------------------------------ step 2
    def link_compliance(self, j: int) -> Any:
        """``C_L`` of link ``j`` in its own frame ``Sigma_ij`` (x along the link), §III-D."""
        return link_compliance(self.links[j], self.lengths[j])

    def joint_compliance(self, j: int, i: int = 1) -> Any:
        """``C*_Jij = diag(0, 0, 1/K_Jij)``; a passive joint gives ``1/K_J{i}{j+1}`` (symbol)."""
        k = self.joints[j]
        if not is_infinite(k) and k == 0:
            return sp.diag(0, 0, 1 / passive_symbol(i, j + 1))
        return joint_compliance(k, f"joints[{j}]")

    def relative_rotation(self, j: int) -> Any:
        """``^{i(j-1)}R_ij`` (3x3) for ``j >= 1``: components in ``Sigma_ij`` -> ``Sigma_i(j-1)``."""
        c0, s0 = self._cs[j - 1]
        c1, s1 = self._cs[j]
        c, s = c0 * c1 + s0 * s1, c0 * s1 - s0 * c1
        if self.symbolic:
            c, s = sp.cancel(sp.sympify(c)), sp.cancel(sp.sympify(s))
            return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        return rotation(float(c), float(s))

    def element_compliance(self, j: int, i: int = 1, *, joint: bool = True) -> Any:
        """``C*_ij`` in ``Sigma_ij``, Nagai & Liu eq. (11) / (28).

        Parameters
        ----------
        j : int
            0-based joint index (the paper's ``j`` is ``j+1``).
        i : int
            1-based arm number used to name passive symbols ``K_J{i}{j+1}``.
        joint : bool
            Include the joint term (``False`` gives the link part only).
        """
        sym = self.symbolic
        J = self.joint_compliance(j, i) if joint else (sp.zeros(3, 3) if sym else np.zeros((3, 3)))
        if j == 0:
            CL = sp.zeros(3, 3) if sym else np.zeros((3, 3))
            R = sp.eye(3) if sym else np.eye(3)
        else:
            CL = self.link_compliance(j - 1)
            R = self.relative_rotation(j)
        if sym or is_sympy_matrix(J):
            return element_compliance(sp.Matrix(J), sp.Matrix(CL), sp.Matrix(R))
        return element_compliance(J, CL, R)

    # ------------------------------------------------------------------ step 3
    def offset(self, j: int, point: Sequence[Any]) -> tuple[Any, Any]:
        """``d = O_T - O_ij`` in base axes."""
        return (point[0] - self.points[j][0], point[1] - self.points[j][1])

    def transfer_matrix(self, j: int, point: Sequence[Any]) -> Any:
        """``G_ij`` of eq. (27) for the plate point ``point``."""
        c, s = self._cs[j]
        return transfer_matrix(c, s, self.offset(j, point), self.symbolic or None)

    def module_compliance(self, j: int, point: Sequence[Any], i: int = 1, *,
                          joint: bool = True) -> Any:
        """``^B C*_ij``, Nagai & Liu eq. (27) / (29): element ``j`` seen at ``point`` in base axes."""
        return module_compliance(self.element_compliance(j, i, joint=joint),
                                 self.transfer_matrix(j, point))

    # ------------------------------------------------------------------ step 4
    def compliance(self, point: Sequence[Any], i: int = 1) -> Any:
        """``^B C*_i``, Nagai & Liu eq. (20) / (30), passive joints as symbols ``K_J{i}{j}``."""
        return assembly.arm_sum([self.module_compliance(j, point, i) for j in range(self.m)])

    def finite_compliance(self, point: Sequence[Any]) -> tuple[Any, list[Any]]:
        """``(C0, [u_p])``: the arm compliance without the passive joints, and their directions.

        ``^B C*_i = C0 + sum_p (1/K_JP) u_p u_p^T``; see
        :func:`stiffkit.assembly.passive_limit`.
        """
        mods, dirs = [], []
        for j in range(self.m):
            k = self.joints[j]
            passive = not is_infinite(k) and k == 0
            mods.append(self.module_compliance(j, point, joint=not passive))
            if passive:
                dirs.append(load_direction(self.offset(j, point), self.symbolic or None))
        return assembly.arm_sum(mods), dirs

    def stiffness(self, point: Sequence[Any], name: str = "arm") -> Any:
        """``^B K_i``: the arm stiffness at ``point``, passive joints by the exact limit.

        Raises
        ------
        SingularStiffnessError
            If the arm is rigid along a direction (infinite stiffness).
        """
        C0, dirs = self.finite_compliance(point)
        return assembly.passive_limit(C0, dirs, name=f"compliance of {name}")

    def __repr__(self) -> str:
        return f"Arm(points={self.points!r}, joints={self.joints!r}, links={self.links!r})"
