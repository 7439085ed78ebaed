"""A spatial parallel mechanism: arms joined by one rigid top plate (steps 5-6).

* :meth:`Mechanism.stiffness` -- ``^B K_r`` (eq. (22)): the sum (eq. (21)) of
  the arm stiffnesses, each with its passive joints removed by the exact
  limit (:func:`stiffkit.assembly.passive_limit`).
* :meth:`Mechanism.stiffness_star` / :meth:`Mechanism.stiffness_by_substitution` --
  the paper's route with passive stiffnesses as symbols ``K_J{i}{j}``
  (symbolic 6x6 inverses: small examples only).
* :meth:`Mechanism.compliance` -- ``^B K_r^-1``.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..checks import is_sympy_matrix, sp  # sympy, imported on first use

from .. import assembly
from ..checks import check_instances
from ..errors import InvalidParameterError
from . import _backend as bk
from .arm import Arm, passive_symbol

__all__ = ["Mechanism"]


class Mechanism:
    """Spatial parallel mechanism: serial arms whose last joints carry one rigid top plate.

    Parameters
    ----------
    arms : sequence of Arm
    point : array_like (3,), optional
        Reference point ``O_T`` (axes parallel to the base), m; default: the
        last point of the first arm (as in the planar engine).

    Notes
    -----
    Stiffness and compliance are about ``point`` in base-frame axes, twist
    (translation, rotation), wrench (force, moment).  numpy arrays when
    every input is a number, sympy matrices otherwise.

    Examples
    --------
    >>> import math
    >>> from stiffkit.spatial import Arm, Beam, Joint, Mechanism
    >>> beam = Beam.circular(2e11, 8e10, 0.01)
    >>> arm = Arm([(0, 0, 0), (0.2, 0, 0)], [Joint('R', (0, 0, 1), math.inf)] * 2, [beam])
    >>> K = Mechanism([arm]).stiffness()
    >>> round(float(K[1, 1] / (12 * 2e11 * beam.Iz / 0.2**3)), 12)   # both ends clamped: 12EI/L^3
    1.0
    """

    def __init__(self, arms: Sequence[Arm], point: Any = None):
        self.arms = check_instances("arms", arms, Arm)
        if point is None:
            point = self.arms[0].points[-1]
        self.point = bk.as_vector("point", point)

    @property
    def symbolic(self) -> bool:
        return any(a.symbolic for a in self.arms) or is_sympy_matrix(self.point)

    def _arm(self, i: int) -> Arm:
        if not isinstance(i, (int, np.integer)) or not 0 <= i < len(self.arms):
            raise InvalidParameterError("arm", i, f"must be an arm index 0..{len(self.arms) - 1}")
        return self.arms[i]

    # ---------------------------------------------------------------- per step
    def element_compliance(self, arm: int, joint: int):
        """``C*_ij`` (eq. (10)) at ``O_ij``, base axes; passive joints as ``1/K_J{i}{j}``."""
        return self._arm(arm).element_compliance(joint, arm + 1, sym=self.symbolic or None)

    def module_compliance(self, arm: int, joint: int):
        """``^B C*_ij`` (eq. (19)) about ``point``."""
        return self._arm(arm).module_compliance(joint, self.point, arm + 1, sym=self.symbolic or None)

    def arm_compliance(self, arm: int):
        """``^B C*_i`` (eq. (20)), passive joints as symbols."""
        return self._arm(arm).compliance(self.point, arm + 1, sym=self.symbolic or None)

    def arm_stiffness(self, arm: int):
        """``^B K_i``: the exact stiffness of one arm (passive limit taken)."""
        return self._arm(arm).stiffness(self.point, name=f"arms[{arm}]", sym=self.symbolic)

    def passive_symbols(self) -> list[sp.Symbol]:
        return [passive_symbol(i + 1, j + 1) for i, a in enumerate(self.arms) for j in a.passive]

    def stiffness_star(self):
        """``^B K*_r = sum_i (^B C*_i)^-1``, eq. (21), passive joints as symbols."""
        return assembly.parallel_sum([self.arm_compliance(i) for i in range(len(self.arms))],
                                     name="arm compliances")

    def stiffness_by_substitution(self) -> sp.Matrix:
        """Eq. (22) the paper's way: cancel, then ``K_JPij -> 0`` (symbolic, slow)."""
        return assembly.passive_limit_substitute(sp.Matrix(self.stiffness_star()), self.passive_symbols())

    # ---------------------------------------------------------------- result
    def stiffness(self):
        """``^B K_r``, the 6x6 stiffness at ``point`` (eqs. (21)-(22), exact limit).

        Returns
        -------
        (6, 6) ndarray of float or sympy.Matrix
            Wrench (N, N m) per twist (m, rad): N/m, N/rad, N m/rad blocks.

        Raises
        ------
        SingularStiffnessError
            If an arm is rigid along some direction (infinite stiffness).
        """
        return assembly.stiffness_sum(self.arm_stiffness(i) for i in range(len(self.arms)))

    def compliance(self):
        """``^B K_r^-1`` (6x6): m/N, 1/N, rad/(N m) blocks.

        Raises
        ------
        SingularStiffnessError
            Where the stiffness is singular (the plate can move freely).
        """
        return assembly.invert(self.stiffness(), "stiffness of Mechanism")

    def __repr__(self) -> str:
        return f"Mechanism(arms={self.arms!r}, point={list(self.point)!r})"
