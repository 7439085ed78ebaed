"""The force-redundant planar mechanism of Nagai & Liu (2008), §V, Fig. 7 and eq. (36).

Two arms of three revolute joints each carry a rigid top plate of length
``L_T``: joints ``i1`` (base) and ``i2`` (elbow) are actuated, joint ``i3``
(on the plate) is passive, link ``i1`` has length ``L1`` and link ``i2``
length ``L2``.  Four actuators drive a 3-DOF plate: one degree of actuation
redundancy.

The figure is missing from the text; the geometry used here is inferred from
the printed eq. (36) and the printed pose (``theta11 = 0``, ``theta12 = pi/2``,
``theta21 = 2 pi``, ``theta22 = 3 pi/2``, ``phi = 0``):

* **Reference point and plate joints.**  Every term of the joint-space
  stiffness is a rank-one ``k g g^T``, so for each actuator the coefficients
  of the (2,2), (3,3) and (2,3) entries satisfy ``c23^2 = c22 c33``, and
  with the plate joint of arm ``i`` at ``r_i = O_i3 - P`` from ``P``,
  ``g_theta = r_x g_y - r_y g_x``.  The printed (1,1) entry has no base
  stiffness (``g_x = 0`` for joints i1) and the printed (3,3) entry is
  ``L_T^2/4`` times the (2,2) one for every actuator: ``|r_x| = L_T / 2`` for
  both arms, and ``r_y = 0`` (the (1,3) entry).  So ``P`` is the middle of the
  plate, the plate joints are its two ends, and with ``phi = 0`` the plate
  lies along the base x axis.  The signs of the printed (1,2) and (1,3)
  entries then put **arm 1's plate joint at** ``P + (L_T/2, 0)`` and arm 2's
  at ``P - (L_T/2, 0)``.
* **Arms.**  ``(K_J11 + K_J12 + K_J21 + K_J22)/L1^2`` at (2,2) and
  ``(K_J12 + K_J22)/L2^2`` at (1,1) make link i1 horizontal (length L1 along
  x) and link i2 vertical in both arms.  The pose angles say the same with
  angles counter-clockwise from the base x axis: ``theta_i1 = 0 (= 2 pi)``,
  link i1 along +x; ``theta12 = pi/2``, link 12 up to the plate;
  ``theta22 = 3 pi/2 (= -pi/2)``, link 22 down to the plate.  The sign of
  the printed (1,2) entry, ``+K_J12 - K_J22``, confirms the counter-clockwise
  sense (a clockwise convention flips both link i2 and that sign).
* **Angle convention.**  D-H joint variables are relative:
  ``theta_i2`` is the angle of link i2 relative to link i1 and ``phi`` the
  absolute plate angle.  At the paper's pose ``theta_i1 = 0 (mod 2 pi)``, so
  relative and absolute angles give the same drawing; at other poses this
  module uses the relative (D-H) convention (``convention="relative"``,
  ``"absolute"`` is available).
* **Bases.**  No base coordinates are printed; they are where the chains
  end: with ``P`` at the origin, ``O11 = (L_T/2 - L1, -L2)`` and
  ``O21 = (-L_T/2 - L1, L2)`` (:func:`base_positions`).  Arm 1 hangs below
  the right end of the plate, arm 2 above its left end.

* **The one other solution.**  The coefficient equations also admit ``r_y != 0``:
  with the pose's link directions, the five entries (1,1), (1,2), (1,3),
  (2,2), (3,3) are reproduced by exactly two placements
  (:func:`geometry_candidates`): ours (``P`` at the plate centre, arm 1 at the
  ``+x`` end) and one with the arms swapped and ``P`` off the plate, at
  ``L_T L2 / L1`` above its line.  We reject the second: the reference point
  of the paper is the origin of the top-plate frame, on the plate, and a
  distance tied to ``L2/L1`` has no reason to be chosen; its (2,3) entry,
  ``L_T (-K_J11 + K_J12 + K_J21 - K_J22)/(2 L1^2)``, also shares no term with
  the print, while ours shares ``+K_J11``.  Neither reproduces the printed (2,3).

With these, the stiffness (eq. (22), rigid links) is eq. (36) in five of its
six independent entries; the printed (2,3) entry ``L_T (K_J11 + K_J22)/(2 L1^2)``
is a misprint for ``L_T (K_J11 + K_J12 - K_J21 - K_J22)/(2 L1^2)``
(:data:`PRINTED_EQ36`, :func:`corrected_eq36`; see the chapter and the
errata).

Numbers (:data:`NOMINAL`): the paper gives none for Fig. 7; we use the
lengths of Table I (``L1 = 0.100 m``, ``L2 = 0.120 m``), ``L_T = 0.080 m``,
``E = 2.0e11 Pa``, the Case I section 16 x 12 mm, and actuator stiffnesses
of 2e4 N*m/rad.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np
import sympy as sp

from .. import assembly
from ..checks import check_array, check_positive, check_real, check_stiffness, is_symbolic
from ..errors import InvalidParameterError, UnreachableError
from ..planar import Arm, Beam, Mechanism
from ..planar.element import exact

__all__ = [
    "SYMBOLS", "PAPER_POSE", "NOMINAL", "PRINTED_EQ36", "corrected_eq36", "ACTUATORS",
    "nominal_beam", "plate_joints", "base_positions", "fig7_mechanism", "fig7_mechanism_at",
    "pose_angles", "symbolic_links", "closed_form", "rigid_limit", "entry_comparison",
    "pin_statics", "plate_tension", "redistribute", "geometry_candidates",
]

#: Symbols of §V: lengths, actuator and passive joint stiffnesses, pose.
SYMBOLS: dict[str, sp.Symbol] = {n: sp.Symbol(n, positive=True) for n in (
    "L1", "L2", "L_T", "K_J11", "K_J12", "K_J13", "K_J21", "K_J22", "K_J23")}
SYMBOLS.update({n: sp.Symbol(n, real=True) for n in (
    "theta11", "theta12", "theta21", "theta22", "phi")})

#: The printed pose of §V (exact).
PAPER_POSE: dict[str, Any] = dict(theta11=sp.Integer(0), theta12=sp.pi / 2, theta21=2 * sp.pi,
                                  theta22=3 * sp.pi / 2, phi=sp.Integer(0))

#: Order of the four actuators (0-based (arm, joint)), as in :func:`stiffkit.jointspace.actuators`.
ACTUATORS = ((0, 0), (0, 1), (1, 0), (1, 1))

#: Nominal numbers (not in the paper for Fig. 7): m, Pa, N*m/rad.
NOMINAL: dict[str, float] = dict(L1=0.100, L2=0.120, L_T=0.080, E=2.0e11, height=0.016,
                                 width=0.012, K=2.0e4)


def _printed_eq36() -> sp.Matrix:
    s = SYMBOLS
    L1, L2, LT = s["L1"], s["L2"], s["L_T"]
    k11, k12, k21, k22 = s["K_J11"], s["K_J12"], s["K_J21"], s["K_J22"]
    tot = k11 + k12 + k21 + k22
    return sp.Matrix([
        [(k12 + k22) / L2**2, (k12 - k22) / (L1 * L2), LT * (k12 + k22) / (2 * L1 * L2)],
        [(k12 - k22) / (L1 * L2), tot / L1**2, LT * (k11 + k22) / (2 * L1**2)],
        [LT * (k12 + k22) / (2 * L1 * L2), LT * (k11 + k22) / (2 * L1**2), LT**2 * tot / (4 * L1**2)],
    ])


#: Eq. (36) AS PRINTED (for comparison only).
PRINTED_EQ36: sp.Matrix = _printed_eq36()


def corrected_eq36() -> sp.Matrix:
    """Eq. (36) with the (2,3)/(3,2) entry corrected to ``L_T (K11 + K12 - K21 - K22)/(2 L1^2)``.

    This is what stiffkit derives (both methods); the other entries are as printed.
    """
    s = SYMBOLS
    M = PRINTED_EQ36.copy()
    e = s["L_T"] * (s["K_J11"] + s["K_J12"] - s["K_J21"] - s["K_J22"]) / (2 * s["L1"] ** 2)
    M[1, 2] = M[2, 1] = e
    return M


def nominal_beam(E: Any = None, height: Any = None, width: Any = None) -> Beam:
    """The nominal link section (Case I of Table I: 16 x 12 mm, E = 2e11 Pa)."""
    return Beam.rectangular(NOMINAL["E"] if E is None else E,
                            NOMINAL["height"] if height is None else height,
                            NOMINAL["width"] if width is None else width)


# --------------------------------------------------------------------------- geometry
def _trig(a: Any) -> tuple[Any, Any]:
    if isinstance(a, sp.Basic):
        return sp.cos(a), sp.sin(a)
    a = float(a)
    c, s = math.cos(a), math.sin(a)
    # exact zeros at multiples of pi/2 (math.cos(pi/2) = 6e-17)
    return (0.0 if abs(c) < 1e-15 else c), (0.0 if abs(s) < 1e-15 else s)


def _lengths(lengths: Sequence[Any] | None) -> tuple[Any, Any, Any]:
    if lengths is None:
        lengths = (NOMINAL["L1"], NOMINAL["L2"], NOMINAL["L_T"])
    if isinstance(lengths, (str, bytes)) or not hasattr(lengths, "__len__") or len(lengths) != 3:
        raise InvalidParameterError("lengths", lengths, "must be (L1, L2, L_T)")
    L1 = check_positive("L1", lengths[0])
    L2 = check_positive("L2", lengths[1])
    LT = check_real("L_T", lengths[2])
    if isinstance(LT, sp.Basic):
        if LT.is_negative:
            raise InvalidParameterError("L_T", lengths[2], "must be >= 0")
    elif LT < 0:
        raise InvalidParameterError("L_T", lengths[2], "must be >= 0 (0: both plate joints at P)")
    return L1, L2, LT


def plate_joints(P: Sequence[Any], phi: Any, LT: Any) -> tuple[tuple[Any, Any], tuple[Any, Any]]:
    """Plate joints ``(O13, O23) = P +- R(phi) (L_T/2, 0)`` (arm 1 at the ``+`` end)."""
    c, s = _trig(phi)
    hx, hy = LT * c / 2, LT * s / 2
    return (P[0] + hx, P[1] + hy), (P[0] - hx, P[1] - hy)


def _arm_points(B, a1, a2, L1, L2):
    c1, s1 = _trig(a1)
    c2, s2 = _trig(a2)
    E = (B[0] - L2 * c2, B[1] - L2 * s2)
    O = (E[0] - L1 * c1, E[1] - L1 * s1)
    return [O, E, B]


def _joints(joints: Sequence[Any] | None, passive: Sequence[Any]) -> list[Any]:
    if joints is None:
        joints = (NOMINAL["K"],) * 4
    if isinstance(joints, (str, bytes)) or not hasattr(joints, "__len__") or len(joints) != 4:
        raise InvalidParameterError("joints", joints, "must hold 4 actuator stiffnesses "
                                    "(K_J11, K_J12, K_J21, K_J22)")
    if len(passive) != 2:
        raise InvalidParameterError("passive", passive, "must hold 2 stiffnesses (K_J13, K_J23)")
    k = [check_stiffness(n, v) for n, v in zip(("K_J11", "K_J12", "K_J21", "K_J22"), joints)]
    p = [check_stiffness(n, v) for n, v in zip(("K_J13", "K_J23"), passive)]
    return [k[0], k[1], p[0], k[2], k[3], p[1]]


def _links(links: Any) -> list[Beam | None]:
    if links is None or isinstance(links, Beam):
        return [links] * 4
    if isinstance(links, (str, bytes)) or not hasattr(links, "__len__") or len(links) != 4:
        raise InvalidParameterError("links", links, "must be a Beam, None (rigid), or 4 of them "
                                    "(links 11, 12, 21, 22)")
    return list(links)


def fig7_mechanism(theta11: Any = 0.0, theta12: Any = math.pi / 2, theta21: Any = 2 * math.pi,
                   theta22: Any = 3 * math.pi / 2, phi: Any = 0.0, *,
                   lengths: Sequence[Any] | None = None, joints: Sequence[Any] | None = None,
                   links: Any = None, P: Sequence[Any] = (0, 0), passive: Sequence[Any] = (0, 0),
                   convention: str = "relative") -> Mechanism:
    """The Fig. 7 mechanism at the joint angles ``theta_ij`` and plate angle ``phi`` (inferred geometry).

    The plate (length ``L_T``, centre ``P``, angle ``phi``) carries joint 13
    at ``P + R(phi)(L_T/2, 0)`` and joint 23 at ``P - R(phi)(L_T/2, 0)``; each
    arm is built back from its plate joint with link i2 at angle ``a_i2`` and
    link i1 at angle ``a_i1``, and the base sits where the chain ends (see the
    module docstring).  Relative (D-H) convention: ``a_i1 = theta_i1``,
    ``a_i2 = theta_i1 + theta_i2``; absolute: ``a_ij = theta_ij``.

    Parameters
    ----------
    theta11, theta12, theta21, theta22, phi : float or sympy expression
        rad; default the paper's pose (numeric).  Pass sympy values
        (``sp.pi / 2``) for exact geometry.
    lengths : (L1, L2, L_T), optional
        m, numbers or symbols; default :data:`NOMINAL`.  ``L_T = 0`` puts
        both plate joints at ``P`` (a singular design, for tests).
    joints : 4 stiffnesses, optional
        ``(K_J11, K_J12, K_J21, K_J22)``, N*m/rad; default 2e4 each.
    links : Beam, None, or 4 of them
        Sections of links 11, 12, 21, 22; ``None`` is rigid (default).
    P : (x, y)
        Plate centre, m (the reference point of the stiffness).
    passive : (K_J13, K_J23)
        Plate joint stiffnesses, default ``(0, 0)`` (passive, as in Fig. 7).
    convention : {"relative", "absolute"}

    Returns
    -------
    Mechanism
        Point ``P``; arm 1 first.
    """
    if convention not in ("relative", "absolute"):
        raise InvalidParameterError("convention", convention, "must be 'relative' or 'absolute'")
    L1, L2, LT = _lengths(lengths)
    angles = {}
    for n, v in (("theta11", theta11), ("theta12", theta12), ("theta21", theta21),
                 ("theta22", theta22), ("phi", phi)):
        x = check_real(n, v)
        angles[n] = sp.sympify(v) if isinstance(v, sp.Basic) else x
    ks = _joints(joints, passive)
    bs = _links(links)
    if isinstance(P, (str, bytes)) or not hasattr(P, "__len__") or len(P) != 2:
        raise InvalidParameterError("P", P, "must be an (x, y) pair")
    P = (check_real("P[0]", P[0]), check_real("P[1]", P[1]))
    sym = (any(is_symbolic(v) for v in (L1, L2, LT, *P, *angles.values()))
           or any(is_symbolic(k) for k in ks) or any(b is not None and b.symbolic for b in bs))
    if sym:  # exact geometry: integral floats become Integers, angles are sympy
        L1, L2, LT = (exact(v) for v in (L1, L2, LT))
        P = tuple(exact(v) for v in P)
        angles = {n: sp.nsimplify(v) if isinstance(v, float) and v.is_integer() else
                  (sp.sympify(v) if isinstance(v, sp.Basic) else v) for n, v in angles.items()}
    B1, B2 = plate_joints(P, angles["phi"], LT)
    arms = []
    for i, B in enumerate((B1, B2)):
        t1, t2 = angles[f"theta{i + 1}1"], angles[f"theta{i + 1}2"]
        a2 = t1 + t2 if convention == "relative" else t2
        arms.append(Arm(_arm_points(B, t1, a2, L1, L2), ks[3 * i:3 * i + 3], bs[2 * i:2 * i + 2]))
    return Mechanism(arms, P)


def base_positions(lengths: Sequence[Any] | None = None, P: Sequence[Any] = (0, 0)
                   ) -> tuple[tuple[Any, Any], tuple[Any, Any]]:
    """Bases ``O11, O21`` at the paper's pose: ``P + (L_T/2 - L1, -L2)``, ``P + (-L_T/2 - L1, L2)``."""
    L1, L2, LT = _lengths(lengths)
    return (P[0] + LT / 2 - L1, P[1] - L2), (P[0] - LT / 2 - L1, P[1] + L2)


def _ik(base, target, L1, L2, elbow, name):
    dx, dy = target[0] - base[0], target[1] - base[1]
    r2 = dx * dx + dy * dy
    c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if not -1.0 <= c2 <= 1.0:
        raise UnreachableError(name, tuple(target),
                               f"is out of reach of an arm of links {L1:g}, {L2:g} m from base "
                               f"({base[0]:.4g}, {base[1]:.4g})")
    q2 = elbow * math.acos(c2)
    q1 = math.atan2(dy, dx) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
    return q1, q2


def fig7_mechanism_at(P: Sequence[float] = (0.0, 0.0), phi: float = 0.0, *,
                      lengths: Sequence[float] | None = None, joints: Sequence[Any] | None = None,
                      links: Any = None, passive: Sequence[Any] = (0, 0)) -> Mechanism:
    """The Fig. 7 mechanism with its bases fixed, moved so that the plate centre is at ``P``, angle ``phi``.

    The bases stay at :func:`base_positions` (the paper's pose with the plate
    centre at the origin); each arm takes the elbow branch of the paper's pose
    (``theta12 > 0``, ``theta22 < 0``), found by two-link inverse kinematics.
    Numeric only.

    Raises
    ------
    UnreachableError
        If a plate joint is out of reach of its arm.
    """
    L1, L2, LT = (float(v) for v in _lengths(lengths))
    P = tuple(float(v) for v in check_array("P", P, (2,)))
    phi = float(check_real("phi", phi))
    O1, O2 = base_positions((L1, L2, LT))
    B1, B2 = plate_joints(P, phi, LT)
    q11, q12 = _ik(O1, B1, L1, L2, +1, "plate joint 13")
    q21, q22 = _ik(O2, B2, L1, L2, -1, "plate joint 23")
    return fig7_mechanism(q11, q12, q21, q22, phi, lengths=(L1, L2, LT), joints=joints,
                          links=links, P=P, passive=passive)


def pose_angles(mechanism: Mechanism) -> dict[str, float]:
    """The relative (D-H) joint angles ``theta_ij`` (rad, in (-pi, pi]) and ``phi`` of a numeric Fig. 7 mechanism."""
    out = {}
    for i, arm in enumerate(mechanism.arms):
        (x0, y0), (x1, y1), (x2, y2) = [(float(a), float(b)) for a, b in arm.points]
        a1 = math.atan2(y1 - y0, x1 - x0)
        a2 = math.atan2(y2 - y1, x2 - x1)
        out[f"theta{i + 1}1"] = a1
        out[f"theta{i + 1}2"] = math.atan2(math.sin(a2 - a1), math.cos(a2 - a1))
    (bx, by), (cx, cy) = [(float(a), float(b)) for a, b in
                          (mechanism.arms[0].points[-1], mechanism.arms[1].points[-1])]
    out["phi"] = math.atan2(by - cy, bx - cx)
    return out


# --------------------------------------------------------------------------- closed form
#: ``e_ij = 1/E_ij`` (internal: the rigid limit is ``e_ij -> 0``), A_ij, I_ij of links 11, 12, 21, 22.
_LINK_SYMS = {n: (sp.Symbol(f"e_{n}", positive=True), sp.Symbol(f"A_{n}", positive=True),
                  sp.Symbol(f"I_{n}", positive=True)) for n in ("11", "12", "21", "22")}
#: Display symbols ``E_ij``.
E_SYMBOLS = {n: sp.Symbol(f"E_{n}", positive=True) for n in _LINK_SYMS}


def symbolic_links() -> list[Beam]:
    """Symbolic sections of links 11, 12, 21, 22: ``Beam(1/e_ij, A_ij, I_ij)`` (``e_ij = 1/E_ij``).

    The moduli enter through their inverses so that the rigid-link limit is
    the substitution ``e_ij = 0`` after cancelling (no 1e12 stand-in, no
    ``sympy.limit``); ``display_moduli`` writes ``E_ij`` back.
    """
    return [Beam(1 / e, A, I) for (e, A, I) in (_LINK_SYMS[n] for n in ("11", "12", "21", "22"))]


def display_moduli(M: Any) -> Any:
    """Replace ``e_ij`` by ``1/E_ij`` for display."""
    return sp.Matrix(M).xreplace({_LINK_SYMS[n][0]: 1 / E_SYMBOLS[n] for n in _LINK_SYMS})


def rigid_limit(M: Any) -> sp.Matrix:
    """Every link rigid: ``e_ij -> 0`` in each (cancelled) entry, Nagai & Liu §V."""
    es = [v[0] for v in _LINK_SYMS.values()]

    def lim(x):
        x = sp.cancel(sp.together(x))
        num, den = sp.fraction(x)
        d0 = sp.expand(den.subs({e: 0 for e in es}))
        if d0 == 0:
            for e in es:
                x = sp.limit(x, e, 0, "+")
            return sp.cancel(x)
        return sp.cancel(num.subs({e: 0 for e in es}) / d0)

    return sp.Matrix(M).applyfunc(lim)


def closed_form(pose: dict[str, Any] | None = None, *, flexible: bool = True,
                method: str = "exact") -> dict[str, Any]:
    """Symbolic stiffness of the Fig. 7 mechanism, flexible links, then rigid links (eq. (36)).

    Steps (Nagai & Liu §III-C, §V): per arm, the arm compliance ``^B C*_i``
    (eq. (20)) with the passive joint's stiffness as the symbol ``K_Ji3``, its
    inverse (eq. (21)) and the passive limit (eq. (22)); then the rigid-link
    limit, and the sum over the arms.  The passive and rigid limits are taken
    arm by arm: each passive symbol and each link appears in one arm only, so
    the limits commute with the sum of eq. (21) and the sum is never cancelled
    as a whole (an adapter around the planar engine: its ``Mechanism.stiffness``
    cancels the sum of two large fractions, which takes minutes with four
    symbolic sections).

    Parameters
    ----------
    pose : dict, optional
        ``theta11 ... phi`` (exact sympy values); default :data:`PAPER_POSE`.
    flexible : bool
        Symbolic link sections (``E_ij, A_ij, I_ij``) before the rigid limit;
        ``False`` starts from rigid links.
    method : {"exact", "substitution"}
        Eq. (22) by the engine's exact projection (``Arm.stiffness``) or the
        paper's way (``K*`` with ``K_Ji3`` symbolic, cancel, substitute 0).

    Returns
    -------
    dict
        ``mechanism`` (symbolic), ``arm_star`` (list of ``(^B C*_i)^-1``,
        only for ``method="substitution"``), ``arm_flexible`` (list of arm
        stiffnesses after eq. (22), flexible links), ``arm_rigid`` (the same,
        rigid links), ``rigid`` (their sum: eq. (36)).
    """
    if method not in ("exact", "substitution"):
        raise InvalidParameterError("method", method, "must be 'exact' or 'substitution'")
    pose = dict(PAPER_POSE if pose is None else pose)
    s = SYMBOLS
    lengths = (s["L1"], s["L2"], s["L_T"])
    joints = (s["K_J11"], s["K_J12"], s["K_J21"], s["K_J22"])
    mech = fig7_mechanism(pose["theta11"], pose["theta12"], pose["theta21"], pose["theta22"],
                          pose["phi"], lengths=lengths, joints=joints,
                          links=symbolic_links() if flexible else None)
    out: dict[str, Any] = dict(mechanism=mech, arm_star=None)
    arm_k = []
    stars = []
    for i in range(2):
        if method == "exact":
            arm_k.append(mech.arm_stiffness(i))
        else:
            Kstar = assembly.invert(mech.arm_compliance(i), f"compliance of arms[{i}]")
            stars.append(Kstar)
            arm_k.append(assembly.passive_limit_substitute(Kstar, [s[f"K_J{i + 1}3"]]))
    if stars:
        out["arm_star"] = stars
    out["arm_flexible"] = arm_k if flexible else None
    rigid = [rigid_limit(K) for K in arm_k] if flexible else arm_k
    out["arm_rigid"] = rigid
    out["rigid"] = assembly.cancel_entries(rigid[0] + rigid[1])
    return out


def geometry_candidates() -> list[dict[str, Any]]:
    """Every placement consistent with the printed pose that reproduces five entries of eq. (36).

    Links point as the pose says (both links i1 along +x, link 12 up, link 22
    down, rigid); the plate is horizontal (``phi = 0``) with its joints at
    ``x = +-L_T/2``; arm 1 holds the ``+x`` end (``end = +1``) or the ``-x``
    end (``end = -1``); ``P`` is at height ``d`` above the plate's line
    (a symbol).  For each ``end`` the equations "entries (1,1), (1,2), (1,3),
    (2,2), (3,3) equal the print, for all stiffnesses" are solved for ``d``
    (joint-space method, :mod:`stiffkit.jointspace`).

    Returns
    -------
    list of dict
        ``end``, ``d`` (sympy), ``K`` (the 3x3 stiffness at that ``d``) for the
        solutions; the (2,3) entry is ``K[1, 2]``.
    """
    from .. import jointspace

    s = SYMBOLS
    L1, L2, LT = s["L1"], s["L2"], s["L_T"]
    K = [s[k] for k in ("K_J11", "K_J12", "K_J21", "K_J22")]
    d = sp.Symbol("d", real=True)
    out = []
    for end in (1, -1):
        a1, a2 = end * LT / 2, -end * LT / 2
        arm1 = Arm([(a1 - L1, -L2), (a1, -L2), (a1, 0)], [K[0], K[1], 0], [None, None])
        arm2 = Arm([(a2 - L1, L2), (a2, L2), (a2, 0)], [K[2], K[3], 0], [None, None])
        M = jointspace.stiffness(Mechanism([arm1, arm2], (0, d)))
        eqs = []
        for r, c in ((0, 0), (0, 1), (0, 2), (1, 1), (2, 2)):
            num = sp.numer(sp.together(sp.cancel(M[r, c] - PRINTED_EQ36[r, c])))
            eqs += sp.Poly(sp.expand(num), *K).coeffs()
        for sol in sp.solve(eqs, d, dict=True):
            out.append(dict(end=end, d=sol[d], K=M.subs(d, sol[d]).applyfunc(sp.factor)))
    return out


def entry_comparison(derived: Any, printed: Any = None) -> list[dict[str, Any]]:
    """Entry-by-entry comparison of a derived 3x3 stiffness with the printed eq. (36).

    Returns
    -------
    list of dict
        One per upper-triangle entry ``(r, c)`` (1-based): ``entry``,
        ``derived``, ``printed``, ``difference`` (cancelled), ``equal`` (bool).
    """
    printed = PRINTED_EQ36 if printed is None else sp.Matrix(printed)
    D = sp.Matrix(derived)
    rows = []
    for r in range(3):
        for c in range(r, 3):
            diff = sp.factor(sp.cancel(D[r, c] - printed[r, c]))
            rows.append(dict(entry=(r + 1, c + 1), derived=sp.factor(D[r, c]),
                             printed=printed[r, c], difference=diff, equal=diff == 0))
    return rows


# --------------------------------------------------------------------------- statics, internal force
def _numeric(mech: Mechanism) -> None:
    if mech.symbolic:
        raise InvalidParameterError("mechanism", mech, "must be numeric")


def pin_statics(mechanism: Mechanism, offsets: Any = (0, 0, 0, 0), wrench: Any = None
                ) -> dict[str, Any]:
    """Plate equilibrium with actuator position offsets, flexible or rigid links (planar engine).

    Each arm ends in a passive joint, so it acts on the plate by a force at its
    plate joint only.  Its stiffness there, ``K_pin_i`` (2x2, links and
    actuators, from :meth:`~stiffkit.planar.mechanism.Mechanism.arm_stiffness` about
    the plate joint), and the free displacement of the plate joint caused by
    the offsets ``dq0`` of its actuators (rigid kinematics, springs unloaded),
    ``dp0_i = sum_j dq0_ij z x (O_i3 - O_ij)``, give by superposition the force
    ``F_i = K_pin_i (dp_i - dp0_i)`` that the plate applies on arm ``i``.
    With ``dp_i = A_i t`` (``A_i = [[1, 0, -r_y], [0, 1, r_x]]``,
    ``r = O_i3 - P``), plate equilibrium ``sum A_i^T F_i = w`` gives::

        (sum A_i^T K_pin_i A_i) t = w + sum A_i^T K_pin_i dp0_i.

    The matrix on the left is the mechanism stiffness at ``P`` (checked in the
    tests).  Actuator torques follow from statics (``tau_ij`` = moment of
    ``F_i`` about joint ``ij``).

    Parameters
    ----------
    mechanism : Mechanism
        Numeric Fig. 7 mechanism (any links; actuators finite or ``inf``).
    offsets : 4 floats
        ``dq0`` of actuators 11, 12, 21, 22, rad.
    wrench : (3,), optional
        External load at ``P``.

    Returns
    -------
    dict
        ``twist`` (3,), ``forces`` [F_1, F_2] (N, plate on arm), ``torques``
        (4,) N*m (order 11, 12, 21, 22), ``tension`` N (the axial force in the
        plate, > 0 tension; meaningful for ``wrench = 0``), ``stiffness`` (3x3).
    """
    _numeric(mechanism)
    dq0 = check_array("offsets", offsets, (4,))
    w = np.zeros(3) if wrench is None else check_array("wrench", wrench, (3,))
    P = np.array([float(v) for v in mechanism.point])
    Ksum = np.zeros((3, 3))
    rhs = w.copy()
    As, Kps, p0s = [], [], []
    for i, arm in enumerate(mechanism.arms):
        pts = [np.array([float(x), float(y)]) for x, y in arm.points]
        pin = pts[-1]
        Kp = Mechanism([arm], tuple(pin)).arm_stiffness(0)[:2, :2]
        dp0 = np.zeros(2)
        for j in range(2):
            d = pin - pts[j]
            dp0 += dq0[2 * i + j] * np.array([-d[1], d[0]])
        r = pin - P
        A = np.array([[1.0, 0.0, -r[1]], [0.0, 1.0, r[0]]])
        Ksum += A.T @ Kp @ A
        rhs += A.T @ Kp @ dp0
        As.append(A), Kps.append(Kp), p0s.append(dp0)
    t = np.linalg.solve(Ksum, rhs)
    forces, torques = [], []
    for i, arm in enumerate(mechanism.arms):
        F = Kps[i] @ (As[i] @ t - p0s[i])
        forces.append(F)
        pin = np.array([float(v) for v in arm.points[-1]])
        for j in range(2):
            d = pin - np.array([float(v) for v in arm.points[j]])
            torques.append(float(d[0] * F[1] - d[1] * F[0]))
    return dict(twist=t, forces=forces, torques=np.array(torques),
                tension=plate_tension(mechanism, forces), stiffness=0.5 * (Ksum + Ksum.T))


def plate_tension(mechanism: Mechanism, forces: Sequence[Any]) -> float:
    """Axial force in the plate (N, > 0 tension) from the forces ``F_i`` the plate applies on the arms.

    The plate is pulled at joint 13 by ``-F_1``; its component along the unit
    vector from joint 23 to joint 13 is the tension (for a self-equilibrated
    state ``F_1 = -F_2`` along that line).
    """
    a = np.array([float(v) for v in mechanism.arms[0].points[-1]])
    b = np.array([float(v) for v in mechanism.arms[1].points[-1]])
    d = a - b
    n = np.linalg.norm(d)
    if n == 0:
        raise InvalidParameterError("mechanism", mechanism, "has both plate joints at one point")
    return float(-np.asarray(forces[0], float) @ (d / n))


def redistribute(total: Any, share: Any) -> tuple[Any, Any]:
    """``(K_J12, K_J22) = (total (1 + share)/2, total (1 - share)/2)``: the sum held at ``total``.

    ``share`` in [-1, 1]; 0 is the even split.
    """
    return total * (1 + share) / 2, total * (1 - share) / 2
