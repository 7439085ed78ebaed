"""A planar parallel mechanism: arms joined by one rigid top plate (Nagai & Liu steps 5-6).

* :meth:`Mechanism.stiffness_star` -- ``^B K*_r`` of eq. (21) with the passive
  joint stiffnesses as the paper's symbols ``K_J{i}{j}``.
* :meth:`Mechanism.stiffness` -- ``^B K_r`` of eq. (22), the passive limit
  taken exactly arm by arm (:func:`stiffkit.assembly.passive_limit`).  This is
  the same code for numbers and symbols.
* :meth:`Mechanism.stiffness_by_substitution` -- eq. (22) the paper's way
  (cancel, then substitute 0); always symbolic.
* :meth:`Mechanism.compliance` -- ``^B K_r^-1``.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from .. import assembly
from ..checks import check_instances
from ..checks import check_real, is_symbolic
from ..errors import InvalidParameterError, SingularStiffnessError
from .arm import Arm, passive_symbol

__all__ = ["Mechanism"]


class Mechanism:
    """Planar parallel mechanism: serial arms whose last joints carry one rigid top plate.

    Parameters
    ----------
    arms : sequence of stiffkit.planar.Arm
        The sub-arms (at least one).
    point : (x, y), optional
        Origin of the top-plate frame ``Sigma_T`` (axes parallel to the base),
        m; default: the last point of the first arm.  Stiffness and compliance
        are about this point.

    Notes
    -----
    The last joints of all arms must lie on the same rigid plate; the plate
    itself is rigid (its geometry is implied by the joint positions).
    Indices in method arguments are 0-based (``arm=0`` is the paper's arm 1).
    """

    def __init__(self, arms: Sequence[Arm], point: Sequence[Any] | None = None):
        self.arms = check_instances("arms", arms, Arm)
        if point is None:
            point = self.arms[0].points[-1]
        if isinstance(point, (str, bytes)) or not hasattr(point, "__len__") or len(point) != 2:
            raise InvalidParameterError("point", point, "must be an (x, y) pair")
        self.point = (check_real("point[0]", point[0]), check_real("point[1]", point[1]))

    @property
    def symbolic(self) -> bool:
        return any(a.symbolic for a in self.arms) or any(is_symbolic(v) for v in self.point)

    def _arm(self, i: int) -> Arm:
        if not isinstance(i, (int, np.integer)) or not 0 <= i < len(self.arms):
            raise InvalidParameterError("arm", i, f"must be an arm index 0..{len(self.arms) - 1}")
        return self.arms[i]

    # ------------------------------------------------------------------ per step
    def link_compliance(self, arm: int, link: int) -> Any:
        """``C_L`` of link ``i(j)`` in its own frame (x along the link), §III-D (``i = arm+1``)."""
        a = self._arm(arm)
        if not isinstance(link, (int, np.integer)) or not 0 <= link < len(a.links):
            raise InvalidParameterError("link", link, f"must be a link index 0..{len(a.links) - 1}")
        return a.link_compliance(link)

    def element_compliance(self, arm: int, joint: int) -> Any:
        """``C*_ij`` of eq. (11)/(28) in ``Sigma_ij`` (``i = arm+1``, ``j = joint+1``)."""
        return self._arm(arm).element_compliance(joint, arm + 1)

    def module_compliance(self, arm: int, joint: int) -> Any:
        """``^B C*_ij`` of eq. (27)/(29) about ``point`` in base axes."""
        return self._arm(arm).module_compliance(joint, self.point, arm + 1)

    def arm_compliance(self, arm: int) -> Any:
        """``^B C*_i`` of eq. (20)/(30), passive joints as symbols ``K_J{i}{j}``."""
        return self._arm(arm).compliance(self.point, arm + 1)

    def arm_stiffness(self, arm: int) -> Any:
        """``^B K_i``: the exact stiffness of one arm (passive limit taken)."""
        return self._arm(arm).stiffness(self.point, name=f"arms[{arm}]")

    def passive_symbols(self) -> list[sp.Symbol]:
        """The symbols ``K_J{i}{j}`` that stand for the passive joints in the per-step terms."""
        return [passive_symbol(i + 1, j + 1) for i, a in enumerate(self.arms) for j in a.passive]

    def stiffness_star(self) -> sp.Matrix | np.ndarray:
        """``^B K*_r = sum_i (^B C*_i)^-1``, Nagai & Liu eq. (21), passive joints as symbols."""
        return assembly.parallel_sum([self.arm_compliance(i) for i in range(len(self.arms))],
                                     name="arm compliances")

    # ------------------------------------------------------------------ result
    def stiffness(self) -> Any:
        """``^B K_r``, the 3x3 Cartesian stiffness at ``Sigma_T`` (eq. (22), exact limit).

        Returns
        -------
        (3, 3) ndarray of float (all inputs numeric) or sympy.Matrix
            Order ``(x, y, theta)`` / ``(fx, fy, mz)``; N/m, N, N*m/rad.

        Raises
        ------
        SingularStiffnessError
            If an arm is rigid along some direction (infinite stiffness).
        """
        return assembly.stiffness_sum(self.arm_stiffness(i) for i in range(len(self.arms)))

    def stiffness_by_substitution(self) -> sp.Matrix:
        """Eq. (22) the paper's way: ``^B K*_r`` with ``K_JPij -> 0`` after cancelling."""
        K = self.stiffness_star()
        return assembly.passive_limit_substitute(sp.Matrix(K), self.passive_symbols())

    def compliance(self) -> Any:
        """``^B K_r^-1``: 3x3 compliance at ``Sigma_T`` (m/N, 1/N, rad/(N*m)).

        Raises
        ------
        SingularStiffnessError
            Where the stiffness is singular (a free motion of the plate).
        """
        K = self.stiffness()
        return assembly.invert(K, "stiffness of Mechanism")

    def size(self) -> float:
        """Largest distance from ``point`` to a joint, m (a length scale; numeric only)."""
        P = np.array([float(v) for v in self.point])
        return max(float(np.hypot(float(x) - P[0], float(y) - P[1]))
                   for a in self.arms for x, y in a.points)

    def translational_compliance(self) -> Any:
        """2x2 compliance of the point ``P`` under pure forces ``(fx, fy)`` (no moment).

        This is the translational block ``C[:2, :2]`` of :meth:`compliance`,
        i.e. the inverse of the Schur complement
        ``K_tt - K_t3 K_3t / K_33`` of the stiffness.  It also exists when the
        plate turns freely about ``P`` (``K_33 = 0`` and ``K_t3 = 0``, as in
        Fig. 5 with its passive joints at ``P``): then it is ``K_tt^-1``.

        Raises
        ------
        SingularStiffnessError
            If a pure force at ``P`` meets no stiffness in some direction.
        """
        K = self.stiffness()
        if is_sympy_matrix(K):
            Ktt, Kt3, k33 = K[:2, :2], K[:2, 2], sp.cancel(K[2, 2])
            if k33 == 0:
                if any(sp.cancel(v) != 0 for v in Kt3):
                    raise SingularStiffnessError("stiffness of Mechanism", K,
                                                 "a pure force at the point meets no stiffness")
                S = Ktt
            else:
                S = assembly.cancel_entries(Ktt - Kt3 * Kt3.T / k33)
            return assembly.invert(S, "translational stiffness of Mechanism")
        K = np.asarray(K, float)
        scale = np.max(np.abs(K)) if K.size else 0.0
        Ktt, Kt3, k33 = K[:2, :2], K[:2, 2], K[2, 2]
        # K_33 has other units (N m/rad): compare it with scale * size**2
        if abs(k33) <= 1e-12 * scale * self.size() ** 2:
            if np.max(np.abs(Kt3)) > 1e-9 * scale:
                raise SingularStiffnessError("stiffness of Mechanism", K,
                                             "a pure force at the point meets no stiffness")
            S = Ktt
        else:
            S = Ktt - np.outer(Kt3, Kt3) / k33
        return assembly.invert(S, "translational stiffness of Mechanism")

    def __repr__(self) -> str:
        return f"Mechanism(arms={self.arms!r}, point={self.point!r})"
