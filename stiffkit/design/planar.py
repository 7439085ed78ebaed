"""Least link mass of the Fig. 5 mechanism under a compliance bound (Nagai & Liu 2008).

The Fig. 5 machine with its drives (joints 11 and 21, stiffness ``K_J``)
and its four passive joints: each arm's second link is a two-force member,
and chapter 2 derives the closed form of its stiffness at P,
``K = diag(1/c_x, 1/c_y, 0)`` with

    c_y = L11^2 / K_J11 + L11^3 / (3 E I11) + L12 / (E A12),
    c_x = L21^2 / K_J21 + L21^3 / (3 E I21) + L22 / (E A22):

the drive through its lever, the first link bent as a cantilever, the second
stretched.  The plate turns freely about P, so the compliance "at P" is the
translational one, C_tt = diag(c_x, c_y) (``Mechanism.translational_compliance``),
and its largest value is max(c_x, c_y).

:func:`optimise_sections` chooses rectangular sections (height h in the
plane, width w out of it, within bounds) of the four links that minimise the
link mass ``rho sum L_ij h_ij w_ij`` subject to ``max(c_x, c_y) <= c_max``,
with ``scipy.optimize.minimize`` (SLSQP: smooth, with the constraint
evaluated by the planar engine, not by the closed form) from several seeded
starts.  :func:`closed_form_optimum` solves the same problem by hand: for
a link in bending only I/A matters, so h takes its upper bound; the axial
link only sees A = h w; then a Lagrange multiplier on
``alpha / A11 + beta / A12 <= c`` gives ``A_1j = sqrt(alpha_j / L_1j) S / c``,
``S = sum_j sqrt(alpha_j L_1j)``.

    >>> from stiffkit.design.planar import closed_form_optimum, optimise_sections
    >>> cf = closed_form_optimum(2.0e-7)
    >>> num = optimise_sections(2.0e-7, starts=1)
    >>> bool(abs(num["mass"] / cf["mass"] - 1) < 1e-4)
    True
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.optimize import minimize

from ..checks import check_positive
from ..errors import InvalidParameterError
from ..planar import Beam
from ..papers import nagai_liu as nl

__all__ = ["DENSITY", "K_DRIVE", "SECTION_BOUNDS", "fig5_with_sections", "compliance_at_P",
           "closed_form_compliance", "link_mass", "optimise_sections", "closed_form_optimum"]

#: link density (steel), kg/m^3
DENSITY = 7850.0
#: drive stiffness of joints 11 and 21 (N m/rad): ten times chapter 2's panel default, so that
#: the links, not the drives, decide (the drives alone give L^2/K_J = 5e-8 m/N)
K_DRIVE = 2.0e5
#: bounds of each height and width (m)
SECTION_BOUNDS = (0.002, 0.020)
_LENGTHS = (nl.L11, nl.L12, nl.L21, nl.L22)


def _sections(hw: Any) -> np.ndarray:
    hw = np.asarray(hw, float).reshape(4, 2)
    if not np.all(np.isfinite(hw)) or np.any(hw <= 0):
        raise InvalidParameterError("sections", hw.tolist(), "heights and widths must be finite and > 0 (m)")
    return hw


def fig5_with_sections(hw: Any, k_drive: float = K_DRIVE, E: float = nl.E):
    """The Fig. 5 mechanism (drives 11, 21; joints 12, 13, 22, 23 passive) with sections hw.

    hw : array_like, shape (4, 2)
        (height, width) of links 11, 12, 21, 22 (m).
    """
    hw = _sections(hw)
    links = [Beam.rectangular(E, h, w) for h, w in hw]
    return nl.fig5_mechanism(links, [k_drive, 0, 0, k_drive, 0, 0])


def compliance_at_P(hw: Any, k_drive: float = K_DRIVE, E: float = nl.E) -> np.ndarray:
    """Translational compliance C_tt at P (2x2, m/N) from the planar engine."""
    return np.asarray(fig5_with_sections(hw, k_drive, E).translational_compliance(), float)


def closed_form_compliance(hw: Any, k_drive: float = K_DRIVE, E: float = nl.E) -> tuple[float, float]:
    """(c_x, c_y) of chapter 2's closed form (m/N)."""
    (h11, w11), (h12, w12), (h21, w21), (h22, w22) = _sections(hw)
    L11, L12, L21, L22 = _LENGTHS
    cy = L11 ** 2 / k_drive + L11 ** 3 / (3 * E * w11 * h11 ** 3 / 12) + L12 / (E * h12 * w12)
    cx = L21 ** 2 / k_drive + L21 ** 3 / (3 * E * w21 * h21 ** 3 / 12) + L22 / (E * h22 * w22)
    return cx, cy


def link_mass(hw: Any, density: float = DENSITY) -> float:
    """rho sum L_ij h_ij w_ij (kg)."""
    hw = _sections(hw)
    return float(density * sum(L * h * w for L, (h, w) in zip(_LENGTHS, hw)))


#: a design is feasible when its largest compliance exceeds c_max by at most this fraction (SLSQP's
#: constraint accuracy at ftol 1e-8)
FEASIBLE_TOL = 1e-8


def optimise_sections(c_max: float, k_drive: float = K_DRIVE, bounds: tuple = SECTION_BOUNDS,
                      density: float = DENSITY, starts: int = 6, seed: int = 0) -> dict[str, Any]:
    """Least link mass with max eig C_tt(P) <= c_max, numerically (planar engine + SLSQP).

    Parameters
    ----------
    c_max : float
        Bound on the largest compliance of P under a pure force (m/N); must
        exceed the drives' own share L^2 / K_J.
    starts : int
        Number of SLSQP starts; the best feasible result is returned. The first starts from the
        stiffest sections (every h and w at the upper bound: feasible whenever any design is, so a
        single start already converges from inside the feasible set); the others from seeded random
        sections.

    Returns
    -------
    dict
        ``hw`` (4, 2) sections (m), ``mass`` (kg), ``C_tt`` (2x2, m/N),
        ``largest`` (m/N), ``feasible``, ``evaluations``.
    """
    c_max = check_positive("c_max", c_max)
    lo, hi = (float(b) for b in bounds)
    if not 0 < lo < hi:
        raise InvalidParameterError("bounds", bounds, "must be 0 < low < high (m)")
    floor = max(nl.L11, nl.L21) ** 2 / k_drive
    if c_max <= floor + max(nl.L11, nl.L21) ** 3 * 4 / (nl.E * hi ** 4) + max(nl.L12, nl.L22) / (nl.E * hi * hi):
        raise InvalidParameterError("c_max", c_max, f"cannot be met with sections up to {hi * 1e3:g} mm "
                                    f"(the drives alone give {floor:.4g} m/N)")
    # variables: log of (h, w) of the four links -> well scaled
    scale = c_max

    def unpack(z):
        return np.exp(z).reshape(4, 2)

    def mass(z):
        return link_mass(unpack(z), density)

    def cons(z):
        C = compliance_at_P(unpack(z), k_drive)
        return 1.0 - np.linalg.eigvalsh(C)[-1] / scale

    rng = np.random.default_rng(seed)
    best = None
    nfev = 0
    zb = [(math.log(lo), math.log(hi))] * 8
    for k in range(int(starts)):
        z0 = np.full(8, math.log(hi)) if k == 0 else rng.uniform(math.log(lo), math.log(hi), 8)
        r = minimize(mass, z0, method="SLSQP", bounds=zb, constraints=[{"type": "ineq", "fun": cons}],
                     options={"maxiter": 300, "ftol": 1e-8})   # 1e-10: "constraints incompatible" at times
        nfev += int(r.nfev)
        if cons(r.x) >= -FEASIBLE_TOL and (best is None or r.fun < best.fun):
            best = r
    if best is None:
        raise InvalidParameterError("c_max", c_max, "no start converged to a feasible design")
    hw = unpack(best.x)
    C = compliance_at_P(hw, k_drive)
    return {"hw": hw, "mass": link_mass(hw, density), "C_tt": C, "largest": float(np.linalg.eigvalsh(C)[-1]),
            "feasible": bool(cons(best.x) >= -FEASIBLE_TOL), "evaluations": nfev}


def closed_form_optimum(c_max: float, k_drive: float = K_DRIVE, bounds: tuple = SECTION_BOUNDS,
                        density: float = DENSITY) -> dict[str, Any]:
    """The same optimum by hand (see the module docstring); valid when no width hits a bound.

    Returns
    -------
    dict
        ``hw`` (4, 2), ``mass`` (kg), ``A`` the four areas (m^2), ``inside``
        (every width within bounds, so the hand solution is the optimum).
    """
    c_max = check_positive("c_max", c_max)
    lo, hi = (float(b) for b in bounds)
    E = nl.E
    out = []
    for L1, L2 in ((nl.L11, nl.L12), (nl.L21, nl.L22)):
        c = c_max - L1 ** 2 / k_drive
        if c <= 0:
            raise InvalidParameterError("c_max", c_max, "is below the drives' own compliance L^2/K_J")
        # bending link: c_b = L1^3 / (3 E w h^3/12) = 4 L1^3 / (E h^2 A)  with h = hi
        a1 = 4 * L1 ** 3 / (E * hi ** 2)
        a2 = L2 / E
        S = math.sqrt(a1 * L1) + math.sqrt(a2 * L2)
        A1 = math.sqrt(a1 / L1) * S / c
        A2 = math.sqrt(a2 / L2) * S / c
        out.append((A1, A2))
    (A11, A12), (A21, A22) = out
    # the axial link's split of A into h, w is free: take a square section
    hw = np.array([[hi, A11 / hi], [math.sqrt(A12), math.sqrt(A12)], [hi, A21 / hi],
                   [math.sqrt(A22), math.sqrt(A22)]])
    inside = bool(np.all((hw >= lo) & (hw <= hi)))
    return {"hw": hw, "A": np.array([A11, A12, A21, A22]), "mass": link_mass(hw, density), "inside": inside}
