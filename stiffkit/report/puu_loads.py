"""Leg, actuator and joint loads of the 3-PUU under the load cases (Li & Xu's joint-space model).

The report's stiffness of the 3-PUU is Li & Xu's ``K = J^T chi J`` (eq. (21),
:class:`stiffkit.puu.PUU3`); the loads here come from the same model, so that
they belong to the deflections the report shows.  Under the wrench ``w`` at
the platform centre P the platform moves by ``t = C w``; the joint-space
deflections are ``dq = J t`` and the joint loads ``tau = chi * dq`` (eqs.
(17)-(21)), which balance the load: ``J^T tau = w``.  Because J is square
and invertible at a usable pose, ``tau = J^-T w`` as well: the leg loads are
statically determinate and do not depend on the compliances (only the
deflections do).

Per leg i (rows of J: ``(k_i, b_i x k_i) / (k_i . h_i)`` and ``(0, r_i)``):

* the actuator force ``tau_a,i`` (N): the generalised force of the lead-screw
  drive, conjugate to the slider coordinate d_i along the rail h_i; its joint
  deflection ``dq_a,i`` (m) is that of the drive and the leg in series, along
  d_i;
* the leg's axial force ``N_i = tau_a,i / (k_i . h_i)`` along the leg
  direction k_i (from the slider C_i to the platform joint B_i; N > 0 tension)
  and the constraint couple ``M_i = tau_c,i`` (N·m) about r_i (eq. (3)), the
  couple the two U joints pass through the leg; ``dq_c,i`` (rad) is the leg's
  twist;
* at both ends of the leg the same force ``N_i k_i`` and moment ``M_i r_i``
  (the load of the part towards the platform on the part towards the base,
  as ``stiffkit.report.internal``): the leg is a two-force member with a couple, so its
  torsion ``T_i = M_i (k_i . r_i)`` and bending moment ``M_b,i = |M_i| |k_i x
  r_i|`` are constant along it, and the largest bending moment is ``M_b,i``;
* the passive U joints (axes s_2 = s_5 fixed on the slider and the platform,
  s_3 = s_4 across the leg) carry no moment about their axes (``r_i`` is
  perpendicular to both: a check of the model), and pass the force ``N_i k_i``
  and the couple ``M_i r_i``;
* the rail (the guide of the prismatic joint) carries the rest of the leg's
  force at the slider, ``N_i (k_i - (k_i . h_i) h_i)``, and the couple.

The stresses: axial ``N_i / A``.  The model gives the leg section by its area
A and the torsion constant I_p only, not its outer fibre, so the bending stress
is computed only when the outer diameter d of the round legs is given (the
description key ``parameters.leg_diameter``; otherwise None): the leg is then
a round tube of outer diameter d and area A (a solid bar when A is the area of
the circle), inner diameter ``d_i = sqrt(d^2 - 4 A / pi)``, second moment
``I = pi (d^4 - d_i^4) / 64``, and the largest bending stress is
``M_b,i (d / 2) / I`` at the outer fibre, the same all along the leg (M_b,i is
constant).  The moment itself is the model's honestly: the leg is a two-force
member with end couples in Li & Xu's model, so statics alone give M_b,i.

SI units: N, N·m, m, rad, Pa.
"""
from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["leg_loads", "puu3_internal_loads", "round_leg_section"]


def round_leg_section(diameter: float, area: float) -> dict:
    """The round leg of outer diameter ``diameter`` (m) and area ``area`` (m^2): a tube, or a solid bar.

    Returns ``diameter``, ``inner_diameter`` (m; 0 for a solid bar, also when
    ``area`` exceeds the circle's by round-off of the data) and ``I`` (m^4),
    the second moment of area about a diameter, ``pi (d^4 - d_i^4) / 64``.

    >>> s = round_leg_section(0.016, 2.01e-4)           # Li & Xu's legs: A of a 16 mm bar, to 3 digits
    >>> round(s["inner_diameter"] * 1e3, 2), f"{s['I']:.4g}"
    (0.28, '3.217e-09')
    """
    d = float(diameter)
    inner2 = max(0.0, d * d - 4.0 * float(area) / np.pi)
    di = float(np.sqrt(inner2))
    return {"diameter": d, "inner_diameter": di, "I": float(np.pi * (d ** 4 - di ** 4) / 64.0)}


def leg_loads(model: Any, pose: Any, twist: Any, diameter: float | None = None) -> dict:
    """Actuator, leg and U-joint loads of a :class:`stiffkit.puu.PUU3` at ``pose`` deflected by ``twist``.

    Parameters
    ----------
    model : stiffkit.puu.PUU3
    pose : array_like, shape (3,)
        Platform centre P (m), a usable pose.
    twist : array_like, shape (6,)
        Deflection of the platform at P (translation m, rotation rad), ``C w``.
    diameter : float, optional
        Outer diameter of the round legs (m), a tube of area ``model.A``
        (:func:`round_leg_section`): gives the bending stress.  None: no
        bending stress (the model has no outer fibre).

    Returns
    -------
    dict
        ``wrench`` (6,) ``J^T tau`` (the load the legs carry, N and N·m: equals the applied one),
        ``residual`` ``|J^T tau - K t| / |K t|`` (round-off), ``moment_scale`` (N·m, the size moments
        are compared with for round-off) and ``legs``: per leg ``actuator_force`` (N),
        ``actuator_deflection`` (m), ``axial`` N (N, tension > 0), ``couple`` M (N·m), ``twist`` (rad),
        ``force`` (3,) and ``moment`` (3,) at both ends, ``torsion`` T, ``bending_max`` M_b (N·m),
        ``ujoint_moments`` (4,) the moments about s_2, s_3 at the slider and s_3, s_2 at the platform
        (N·m, zero), ``rail_force`` (3,) (N), ``length`` (m), ``axial_stress`` N / A (Pa) and
        ``bending_stress`` M_b (d / 2) / I (Pa; None without ``diameter``); ``section``: the round leg
        (:func:`round_leg_section`) or None.

    Examples
    --------
    >>> import numpy as np
    >>> from stiffkit.puu import PUU3
    >>> m = PUU3()
    >>> p = m.home()
    >>> w = np.array([0.0, 0, -100, 0, 0, 0])                  # 100 N down
    >>> r = leg_loads(m, p, np.linalg.solve(m.stiffness(p), w))
    >>> [round(leg["axial"], 3) for leg in r["legs"]]          # the platform hangs from three legs in tension
    [44.721, 44.721, 44.721]
    >>> round(r["legs"][0]["actuator_force"], 3)               # N (k . h) along the rail
    44.652
    >>> r["legs"][0]["bending_stress"] is None                 # no outer fibre given
    True
    """
    p = np.asarray(pose, float)
    t = np.asarray(twist, float)
    J = np.asarray(model.jacobian(p), float)
    chi = np.asarray(model.joint_stiffness(p), float)
    g = model.legs(p)
    dq = J @ t
    tau = chi * dq
    w = J.T @ tau
    K = J.T @ (chi[:, None] * J)
    Kt = K @ t
    k, r, h, s2 = (np.asarray(g[x], float) for x in ("k", "r", "h", "s2"))
    section = None if diameter is None else round_leg_section(diameter, float(model.A))
    legs = []
    for i in range(3):
        kh = float(k[i] @ h[i])
        kr = float(k[i] @ r[i])
        N = float(tau[i] / kh)
        M = float(tau[3 + i])
        s3 = np.cross(s2[i], k[i])
        s3 = s3 / np.linalg.norm(s3)
        f = N * k[i]
        m = M * r[i]
        um = [float(m @ s2[i]), float(m @ s3), float(m @ s3), float(m @ s2[i])]
        legs.append({"leg": i, "length": float(model.l), "actuator_force": float(tau[i]),
                     "actuator_deflection": float(dq[i]), "axial": N, "couple": M, "twist": float(dq[3 + i]),
                     "force": f.tolist(), "moment": m.tolist(), "torsion": M * kr,
                     "bending_max": abs(M) * float(np.linalg.norm(np.cross(k[i], r[i]))),
                     "ujoint_moments": um, "rail_force": (N * (k[i] - kh * h[i])).tolist(),
                     "axial_stress": N / float(model.A), "bending_stress": None})
        if section is not None:
            legs[-1]["bending_stress"] = legs[-1]["bending_max"] * (section["diameter"] / 2) / section["I"]
    scale = max(abs(x["axial"]) for x in legs) * float(model.b)
    res = float(np.linalg.norm(w - Kt) / max(np.linalg.norm(Kt), 1e-300))
    return {"wrench": w.tolist(), "residual": res, "moment_scale": scale, "legs": legs, "section": section}


def puu3_internal_loads(model: Any, pose: Any, deflections: list[dict], diameter: float | None = None
                        ) -> list[dict]:
    """Per load case at one pose: :func:`leg_loads` (``legs`` None without a deflection).

    ``deflections`` as :func:`stiffkit.report.analysis.deflections` (``twist`` None: no equilibrium);
    ``diameter``: the legs' outer diameter (m) for the bending stress, or None.
    """
    out = []
    for d in deflections:
        if d["twist"] is None:
            out.append({"name": d["name"], "legs": None})
            continue
        out.append({"name": d["name"], **leg_loads(model, pose, d["twist"], diameter)})
    return out
