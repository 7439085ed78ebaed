"""An independent 3-D frame finite-element model (PyNite) of a spatial Mechanism.

The model is built from the *geometry and sections* of a
:class:`stiffkit.spatial.Mechanism` and solved by PyNite's Euler-Bernoulli
frame elements; it shares no compliance formula with the spatial engine, so
it is an independent check of Nagai & Liu's procedure (eqs. (10)-(22)).

What is modelled exactly
------------------------
* Every :class:`~stiffkit.spatial.Beam` is one PyNite member (Euler-Bernoulli
  bending about its principal axes, axial, Saint-Venant torsion).  A beam
  with ``Iy != Iz`` gets the PyNite member rotation that puts local y on its
  ``y_axis``.
* The base joint group is a fixed support; all arms must end at the
  mechanism's reference point, which is one node (the rigid top plate then
  has zero size and needs no stand-in stiffness).
* Rigid joints: a continuous node.
* Joint springs whose axis lies along the adjacent member: the joint is in
  series with the member's axial (P) or torsional (R) flexibility on the same
  line, so the member gets an *equivalent* section constant
  ``L/(E A') = L/(E A) + 1/k`` or ``L/(G J') = L/(G J) + 1/k`` (exact).
* Passive joints whose axis is along the member's local x, y or z: a member
  end release (``Dx``/``Dy``/``Dz`` for P, ``Rx``/``Ry``/``Rz`` for R).
  A universal joint is two such releases at one end.

A joint is attached to the member that leaves its point (the member that
arrives, for joints on the top plate).  Anything else (a spring across a
member, a rigid link of non-zero length, ...) has no exact PyNite
counterpart here and raises :class:`~stiffkit.errors.InvalidParameterError`.

>>> import math
>>> from stiffkit.spatial import Arm, Beam, Joint, Mechanism
>>> b = Beam.circular(2e11, 8e10, 0.01)
>>> arm = Arm([(0, 0, 0), (0.3, 0.1, 0.2)], [Joint('R', (1, 0, 0), math.inf)] * 2, [b])
>>> K_fe = frame_stiffness(Mechanism([arm]))
>>> scaled_error(K_fe, Mechanism([arm]).stiffness()) < 1e-9
True
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..errors import InvalidParameterError

__all__ = ["frame_model", "frame_compliance", "frame_stiffness", "member_axes", "scaled_error"]

_DIRS = ("FX", "FY", "FZ", "MX", "MY", "MZ")


def member_axes(pi: np.ndarray, pj: np.ndarray, rotation_deg: float = 0.0) -> np.ndarray:
    """PyNite's local axes (rows x, y, z) of a member from ``pi`` to ``pj``.

    Builds a throw-away PyNite member and reads its transformation matrix,
    so the rule is PyNite's own.
    """
    from Pynite import FEModel3D
    m = FEModel3D()
    m.add_node("i", *map(float, pi))
    m.add_node("j", *map(float, pj))
    m.add_material("mat", 1.0, 1.0, 0.3, 1.0)
    m.add_section("sec", 1.0, 1.0, 1.0, 1.0)
    m.add_member("m", "i", "j", "mat", "sec", rotation=rotation_deg)
    return np.array(m.members["m"].T()[:3, :3])


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _parallel(a, b, tol=1e-9):
    return abs(abs(float(np.dot(_unit(a), _unit(b)))) - 1.0) < tol


def _rotation_to(x, y0, y_target):
    """Angle (deg) about x taking y0 to y_target (both perpendicular to x)."""
    s = float(np.dot(np.cross(y0, y_target), x))
    c = float(np.dot(y0, y_target))
    return math.degrees(math.atan2(s, c))


def frame_model(mechanism: Any, *, tol: float = 1e-9):
    """The PyNite ``FEModel3D`` of ``mechanism`` with six unit load cases at the plate node.

    Parameters
    ----------
    mechanism : stiffkit.spatial.Mechanism
        Numeric; every arm's last point must equal ``mechanism.point``.
    tol : float
        Relative tolerance for "points coincide" and "axis along a member axis".

    Returns
    -------
    Pynite.FEModel3D
        Not yet analysed; load combos named ``FX .. MZ`` (1 N or 1 N m at node
        ``T``).

    Raises
    ------
    InvalidParameterError
        A symbolic mechanism, an arm not ending at the reference point, a
        rigid link of non-zero length, a joint the frame model cannot express.
    """
    from Pynite import FEModel3D

    if mechanism.symbolic:
        raise InvalidParameterError("mechanism", mechanism, "the frame model needs numeric input")
    T = np.asarray(mechanism.point, float)
    scale = max(1.0, float(np.abs(T).max()))
    model = FEModel3D()
    model.add_node("T", *T)
    model.add_material("dummy", 1.0, 1.0, 0.3, 1.0)
    for i, arm in enumerate(mechanism.arms):
        pts = [np.asarray(p, float) for p in arm.points]
        if np.linalg.norm(pts[-1] - T) > tol * scale:
            raise InvalidParameterError(f"arms[{i}].points[-1]", pts[-1].tolist(),
                                        f"must be the reference point {T.tolist()} for the frame model")
        # group consecutive coincident points (None links of zero length)
        groups = [[0]]
        for j, b in enumerate(arm.links):
            same = np.linalg.norm(pts[j + 1] - pts[j]) <= tol * scale
            if same:
                groups[-1].append(j + 1)
                continue
            if b is None:
                raise InvalidParameterError(f"arms[{i}].links[{j}]", None,
                                            "a rigid link of non-zero length has no exact frame model")
            groups.append([j + 1])
        nodes = []
        for g, grp in enumerate(groups):
            p = pts[grp[0]]
            if g == len(groups) - 1:
                nodes.append("T")
            else:
                name = f"a{i}n{g}"
                model.add_node(name, *p)
                nodes.append(name)
        if len(groups) == 1:
            raise InvalidParameterError(f"arms[{i}]", arm, "has no flexible link (the frame model needs one)")
        model.def_support(nodes[0], True, True, True, True, True, True)
        members = []
        for g in range(len(groups) - 1):
            j = groups[g][-1]          # link j runs from points[j] to points[j+1]
            beam = arm.links[j]
            pi, pj = pts[j], pts[j + 1]
            members.append(dict(name=f"a{i}m{g}", i=nodes[g], j=nodes[g + 1], beam=beam, pi=pi, pj=pj,
                                rel=[False] * 12, cA=0.0, cJ=0.0, ydir=None))
        # attach joints to members
        for g, grp in enumerate(groups):
            last = g == len(groups) - 1
            mem = members[g - 1] if last else members[g]
            off = 6 if last else 0
            x = _unit(mem["pj"] - mem["pi"])
            for j in grp:
                jt = arm.joints[j]
                if jt.rigid:
                    continue
                a = np.asarray(jt.axis, float)
                if _parallel(a, x, tol):
                    if jt.passive:
                        mem["rel"][off + (0 if jt.kind == "P" else 3)] = True
                    elif jt.kind == "P":
                        mem["cA"] += 1.0 / jt.stiffness
                    else:
                        mem["cJ"] += 1.0 / jt.stiffness
                    continue
                if not jt.passive or abs(float(np.dot(_unit(a), x))) > tol:
                    raise InvalidParameterError(
                        f"arms[{i}].joints[{j}]", jt,
                        "the frame model expresses a joint spring only along the member axis and a "
                        "passive joint only along a member axis or perpendicular to it")
                mem.setdefault("perp", []).append((off, jt.kind, _unit(a)))
        for mem in members:
            beam = mem["beam"]
            x = _unit(mem["pj"] - mem["pi"])
            y0 = member_axes(mem["pi"], mem["pj"])[1]
            if not beam.symmetric:
                ytarget = beam.principal_axes(mem["pi"], mem["pj"], sym=False)
            elif mem.get("perp"):
                ytarget = mem["perp"][0][2]
            else:
                ytarget = y0
            rot = _rotation_to(x, y0, ytarget)
            axes = member_axes(mem["pi"], mem["pj"], rot)
            for off, kind, a in mem.get("perp", []):
                if _parallel(a, axes[1], tol):
                    k = 1
                elif _parallel(a, axes[2], tol):
                    k = 2
                else:
                    raise InvalidParameterError("joint axis", a.tolist(),
                                                "two passive joints across one member must be perpendicular "
                                                "to each other (or along the principal axes of the section)")
                mem["rel"][off + (k if kind == "P" else 3 + k)] = True
            L = float(np.linalg.norm(mem["pj"] - mem["pi"]))
            E, G = float(beam.E), float(beam.G)
            A = 1.0 / (1.0 / float(beam.A) + E * mem["cA"] / L)
            J = 1.0 / (1.0 / float(beam.J) + G * mem["cJ"] / L)
            mat = f"{mem['name']}_mat"
            model.add_material(mat, E, G, E / (2 * G) - 1.0, 1.0)
            model.add_section(f"{mem['name']}_sec", A, float(beam.Iy), float(beam.Iz), J)
            model.add_member(mem["name"], mem["i"], mem["j"], mat, f"{mem['name']}_sec", rotation=rot)
            if any(mem["rel"]):
                model.def_releases(mem["name"], *mem["rel"])
                member = model.members[mem["name"]]
                k22 = member._partition(member._ke_unc())[3]
                if k22.size and np.linalg.matrix_rank(k22) < k22.shape[0]:
                    names = [f"{n}{e}" for e in "ij" for n in ("Dx", "Dy", "Dz", "Rx", "Ry", "Rz")]
                    rel = [names[k] for k in range(12) if mem["rel"][k]]
                    raise InvalidParameterError(
                        f"arms[{i}] member {mem['name']} releases", rel,
                        "make the member a mechanism on its own (e.g. the same release at both "
                        "ends); PyNite cannot condense it")
    for d in _DIRS:
        model.add_node_load("T", d, 1.0, case=d)
        model.add_load_combo(d, {d: 1.0})
    return model


def frame_compliance(mechanism: Any, **kw) -> np.ndarray:
    """6x6 compliance at the reference point from the PyNite model (columns: unit loads)."""
    model = frame_model(mechanism, **kw)
    model.analyze_linear(check_stability=True)
    node = model.nodes["T"]
    C = np.empty((6, 6))
    for c, d in enumerate(_DIRS):
        C[:, c] = [node.DX[d], node.DY[d], node.DZ[d], node.RX[d], node.RY[d], node.RZ[d]]
    return 0.5 * (C + C.T)


def frame_stiffness(mechanism: Any, **kw) -> np.ndarray:
    """6x6 stiffness at the reference point: the inverse of :func:`frame_compliance`."""
    K = np.linalg.inv(frame_compliance(mechanism, **kw))
    return 0.5 * (K + K.T)


def scaled_error(K: Any, K_ref: Any) -> float:
    """``max_ij |K_ij - Kref_ij| / sqrt(Kref_ii Kref_jj)``: a unit-free relative error.

    Entries of a 6x6 stiffness carry N/m, N/rad and N m/rad; scaling each by
    the geometric mean of its two diagonal entries makes the error
    independent of units and of the choice of reference point.  Diagonal
    entries that are 0 (a free direction) are replaced by the largest
    diagonal entry of their block.
    """
    K = np.asarray(K, float)
    R = np.asarray(K_ref, float)
    d = np.abs(np.diag(R)).copy()
    n = d.size
    for blk in (slice(0, n // 2), slice(n // 2, n)):
        big = d[blk].max() if d[blk].size else 0.0
        d[blk] = np.where(d[blk] > 0, d[blk], big if big > 0 else 1.0)
    return float(np.max(np.abs(K - R) / np.sqrt(np.outer(d, d))))
