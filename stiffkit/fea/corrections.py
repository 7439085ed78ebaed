"""Beam models between the procedure and the continuum: shear and stiff corners.

The procedure of Nagai & Liu models each link as an Euler-Bernoulli beam along
its centre line, from joint to joint.  A plane-stress continuum of the same
links (:mod:`stiffkit.fea.continuum`) differs in three ways that a beam model
can add back one at a time:

* **shear deformation** -- Timoshenko's beam adds ``L/(kappa G A)`` to the
  transverse tip compliance ``C_Lb`` (Timoshenko & Goodier 1970; ``kappa =
  5/6`` for a rectangle, ``G = E / (2 (1 + nu))``);
* **stiff corner regions** -- where two perpendicular links meet, the square
  junction block is much stiffer than two beam ends; the classical "rigid end
  zone" treats a length ``corner * h_other / 2`` of each link as rigid
  (``corner = 1``: the whole block);
* **where the load is applied** -- the rigid region around P of the continuum
  model is a rigid end zone of length ``end`` on the last link of each arm.

All joints are welded (the comparison of Nagai & Liu §IV is of the total
*link* compliance).  With ``shear=False, corner=0, end=0`` the result is the
procedure's ``Mechanism.compliance()`` of the welded mechanism.

The link compliance and the transfer to P reuse the planar engine
(:func:`stiffkit.planar.element.link_compliance`, eq. (27) via
:func:`stiffkit.planar.transfer.transfer_matrix`).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..checks import check_nonnegative, check_positive, check_real
from ..errors import InvalidParameterError
from .continuum import link_rectangles

__all__ = ["beam_compliance"]


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def beam_compliance(mechanism: Any, *, shear: bool = False, nu: float = 0.3,
                    kappa: float = 5 / 6, corner: float = 0.0, end: float = 0.0,
                    weld_joints: bool = False) -> np.ndarray:
    """Compliance at P (3, 3) of the welded links as corrected beams.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Rectangular links (``Beam.rectangular``), joints rigid unless
        ``weld_joints``.
    shear : bool
        Add Timoshenko shear compliance ``L/(kappa G A)`` to every link.
    nu : float
        Poisson's ratio for ``G = E / (2 (1 + nu))``.
    kappa : float
        Shear coefficient (5/6 for a rectangle).
    corner : float
        Fraction of the junction block treated as rigid at interior joints
        where the link meets a perpendicular one: the link loses
        ``corner * h_other / 2`` of its length there (0: none, 1: the block).
    end : float
        Rigid length at the arm end (P side) of the last link, m.
    weld_joints : bool
        Weld non-rigid joints instead of refusing them.

    Returns
    -------
    ndarray, shape (3, 3)
        Order (x, y, theta) / (f_x, f_y, m_z), base axes, about P;
        m/N, 1/N, rad/(N m).
    """
    from ..planar.element import Beam, link_compliance
    from ..planar.transfer import module_compliance, transfer_matrix

    nu = float(check_real("nu", nu))
    if not -1.0 < nu < 0.5:
        raise InvalidParameterError("nu", nu, "must lie in (-1, 0.5)")
    kappa = float(check_positive("kappa", kappa))
    corner = float(check_nonnegative("corner", corner))
    if corner > 1:
        raise InvalidParameterError("corner", corner, "must lie in [0, 1]")
    end = float(check_nonnegative("end", end))
    rects, point, ends = link_rectangles(mechanism, weld_joints=weld_joints)
    P = np.asarray(point, float)
    K = np.zeros((3, 3))
    k = 0
    for i, arm in enumerate(mechanism.arms):
        n = len(arm.links)
        arm_rects = rects[k:k + n]
        k += n
        C = np.zeros((3, 3))
        for j, r in enumerate(arm_rects):
            d = r.direction
            o0 = o1 = 0.0
            if j > 0:
                o0 = corner * arm_rects[j - 1].height / 2 * abs(_cross(arm_rects[j - 1].direction, d))
            if j < n - 1:
                o1 = corner * arm_rects[j + 1].height / 2 * abs(_cross(d, arm_rects[j + 1].direction))
            else:
                o1 = end
            L = r.length - o0 - o1
            if L <= 0:
                raise InvalidParameterError(f"arms[{i}].links[{j}]", r.length,
                                            "is shorter than its rigid zones")
            a = r.start + o0 * d
            tip = a + L * d
            CL = np.array(link_compliance(Beam(r.E, r.height * r.width,
                                               r.width * r.height ** 3 / 12), L), float)
            if shear:
                G = r.E / (2 * (1 + nu))
                CL[1, 1] += L / (kappa * G * r.height * r.width)
            C += module_compliance(CL, transfer_matrix(d[0], d[1], P - tip))
        K += np.linalg.inv(C)
    return np.linalg.inv(K)
