"""The 3-PUU of Li & Xu (2008) built in the spatial engine (Nagai & Liu §III-C-1).

Each leg ``i`` is one arm of the spatial engine::

    points  C_i      C_i        C_i        B_i        B_i
    joints  P(h_i)   R(s_2,i)   R(s_3,i)   R(s_4,i)   R(s_5,i)
    links        None       None       Beam       None

* the prismatic joint along the rail ``h_i = s_1,i`` has the lead-screw
  stiffness ``1 / C_i`` of Li & Xu eqs. (12)-(13) (``PUU3.C_drive``);
* the two universal joints are pairs of *passive* revolute joints
  (``s_4 = s_3``, ``s_5 = s_2``, Li & Xu §3.1), taken exactly by the passive
  limit (eq. (22));
* the leg ``C_i B_i`` is a round :class:`~stiffkit.spatial.Beam` (axial,
  torsion and bending);
* the platform is rigid: the reference point is the platform centre ``P``.

All geometry (``C_i``, ``B_i``, ``h_i``, ``k_i``, ``s_2,i``) comes from
:meth:`stiffkit.puu.PUU3.legs`; ``s_3,i`` is the unit vector perpendicular
to ``s_2,i`` and to the leg, as in ``PUU3``.

Leg section from the paper's ``A`` and ``I_p`` (``section=``):

* ``"paper"`` (default): ``J = I_p`` (eq. (16) uses ``I_p`` as the torsion
  constant) and ``Iy = Iz = I_p / 2`` (a solid round section has
  ``J = 2 I``).  The torsional compliance is then exactly Li & Xu's.
* ``"solid"``: the solid rod of area ``A``: ``d = sqrt(4 A / pi)``,
  ``Iy = Iz = pi d^4/64 = A^2/(4 pi)``, ``J = pi d^4/32``.  For Table 2 this
  gives ``Iy = 3.215e-9 m^4`` -- the printed ``I_p`` -- and ``J = 6.43e-9``;
  see ``book/errata/spatial.md``.

Closed form.  A leg between two U joints transmits only two wrenches: the
force along the line ``C_i B_i``, ``t_a = (k_i, b_i x k_i)``, and the couple
``t_c = (0, r_i)`` perpendicular to both U-joint axes.  The engine's arm
stiffness is therefore (:func:`closed_form_stiffness`, checked in the tests)::

    K_i = t_a t_a^T / ((k.h)^2 C_i + l/(EA))
        + t_c t_c^T / ((k.r)^2 l/(GJ) + (1 - (k.r)^2) l/(EI))

against Li & Xu's ``J^T chi J`` contribution (eqs. (8), (14)-(17))::

    t_a t_a^T / ((k.h)^2 ((k.h) C_i + l/(EA)))  +  t_c t_c^T / ((k.r) l/(G I_p)).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from .. import assembly
from ..errors import InvalidParameterError
from ..spatial import Arm, Beam, Joint, Mechanism

__all__ = ["leg_beam", "leg_arms", "puu_mechanism", "spatial_stiffness", "closed_form_stiffness",
           "axial_torsion_stiffness", "leg_factors", "SECTIONS"]

SECTIONS = ("paper", "solid")


def leg_beam(puu: Any, section: str = "paper") -> Beam:
    """The leg as a round :class:`Beam` from ``puu.E``, ``puu.G``, ``puu.A``, ``puu.I_p``.

    Parameters
    ----------
    puu : stiffkit.puu.PUU3
    section : {"paper", "solid"}
        See the module docstring.
    """
    if section == "paper":
        return Beam(puu.E, puu.G, puu.A, puu.I_p / 2, puu.I_p / 2, puu.I_p)
    if section == "solid":
        I = puu.A**2 / (4 * math.pi)
        return Beam(puu.E, puu.G, puu.A, I, I, 2 * I)
    raise InvalidParameterError("section", section, f"must be one of {SECTIONS}")


def _s3(s2: np.ndarray, k: np.ndarray) -> np.ndarray:
    v = np.cross(s2, k)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / n


def leg_arms(puu: Any, p: Any, section: str = "paper", beam: Beam | None = None) -> list[Arm]:
    """The three legs of ``puu`` at pose ``p`` as spatial-engine arms.

    Parameters
    ----------
    puu : stiffkit.puu.PUU3
    p : array_like (3,)
        Platform centre (m); must be reachable (``UnreachableError`` otherwise).
    section : {"paper", "solid"}
    beam : Beam, optional
        Overrides the leg section.
    """
    puu.ik(p)                                     # raises UnreachableError out of reach
    L = puu.legs(p)
    beam = leg_beam(puu, section) if beam is None else beam
    kP = math.inf if puu.C_drive == 0 else 1.0 / puu.C_drive
    arms = []
    for i in range(3):
        C, B, h, s2, k = L["C"][i], L["B"][i], L["h"][i], L["s2"][i], L["k"][i]
        s3 = _s3(s2, k)
        joints = [Joint("P", h, kP), Joint("R", s2, 0.0), Joint("R", s3, 0.0),
                  Joint("R", s3, 0.0), Joint("R", s2, 0.0)]
        arms.append(Arm([C, C, C, B, B], joints, [None, None, beam, None]))
    return arms


def puu_mechanism(puu: Any, p: Any, section: str = "paper", beam: Beam | None = None) -> Mechanism:
    """The 3-PUU at ``p`` in the spatial engine, reference point the platform centre ``p``."""
    p = np.asarray(p, float)
    return Mechanism(leg_arms(puu, p, section, beam), point=p)


def spatial_stiffness(puu: Any, p: Any, section: str = "paper", beam: Beam | None = None) -> np.ndarray:
    """6x6 stiffness at the platform centre by the spatial procedure (eqs. (10)-(22))."""
    return puu_mechanism(puu, p, section, beam).stiffness()


def leg_factors(puu: Any, p: Any) -> dict[str, np.ndarray]:
    """Per-leg ``k.h`` (``kh``), ``k.r`` (``kr``), wrench lines ``t_a``, ``t_c`` at pose(s) ``p``."""
    L = puu.legs(p)
    k, r, h = L["k"], L["r"], puu.h
    b = np.broadcast_to(puu.b_vec, k.shape)
    kh = np.einsum("...ij,ij->...i", k, h)
    kr = np.einsum("...ij,...ij->...i", k, r)
    ta = np.concatenate([k, np.cross(b, k)], axis=-1)
    tc = np.concatenate([np.zeros_like(r), r], axis=-1)
    return {"kh": kh, "kr": kr, "ta": ta, "tc": tc, "ok": L["ok"]}


def _leg_compliances(puu, f, beam, bending=True):
    l = puu.l
    ca = f["kh"] ** 2 * puu.C_drive + l / (beam.E * beam.A)
    cc = f["kr"] ** 2 * l / (beam.G * beam.J)
    if bending:
        cc = cc + (1 - f["kr"] ** 2) * l / (beam.E * beam.Iy)
    return ca, cc


def closed_form_stiffness(puu: Any, p: Any, section: str = "paper", beam: Beam | None = None,
                          *, bending: bool = True) -> np.ndarray:
    """The spatial engine's 3-PUU stiffness in closed form, vectorised over poses ``(..., 3)``.

    ``bending=False`` drops the leg's bending compliance, i.e. keeps Li & Xu's
    assumptions (axial and torsional compliance only) but projects them
    consistently.  NaN outside the workspace.
    """
    beam = leg_beam(puu, section) if beam is None else beam
    f = leg_factors(puu, p)
    ca, cc = _leg_compliances(puu, f, beam, bending)
    K = (np.einsum("...ki,...k,...kj->...ij", f["ta"], 1 / ca, f["ta"])
         + np.einsum("...ki,...k,...kj->...ij", f["tc"], 1 / cc, f["tc"]))
    return np.where(f["ok"][..., None, None], K, np.nan)


def axial_torsion_stiffness(puu: Any, p: Any, section: str = "paper") -> np.ndarray:
    """The engine's steps (eqs. (19)-(22)) with a leg that only stretches and twists.

    Li & Xu's physical assumptions (their eqs. (15)-(16): the leg has only an
    axial and a torsional compliance), assembled with the shared
    :mod:`stiffkit.assembly` instead of ``J^T chi J``: per leg, the module
    compliances of the rail spring and of the leg (``l/(EA) k k^T`` and
    ``l/(GJ) k k^T``, moved to ``P`` by eq. (19)) are summed (eq. (20)), the
    four U-joint rotations are removed by the exact limit (eq. (22)), and
    the legs are added (eq. (21)).
    """
    from ..spatial import transfer_compliance
    beam = leg_beam(puu, section)
    p = np.asarray(p, float)
    arms = leg_arms(puu, p, section, beam)
    K = np.zeros((6, 6))
    for i, arm in enumerate(arms):
        C, B = np.asarray(arm.points[0]), np.asarray(arm.points[3])
        k = (B - C) / np.linalg.norm(B - C)
        CL = np.zeros((6, 6))
        CL[:3, :3] = puu.l / (beam.E * beam.A) * np.outer(k, k)
        CL[3:, 3:] = puu.l / (beam.G * beam.J) * np.outer(k, k)
        mods = [arm.module_compliance(0, p), transfer_compliance(CL, np.eye(3), p - B)]
        K = K + assembly.passive_limit(assembly.arm_sum(mods), arm.passive_twists(p),
                                       name=f"compliance of leg {i}")
    return 0.5 * (K + K.T)
