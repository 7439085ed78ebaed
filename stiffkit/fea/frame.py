"""An independent 2-D frame finite-element model (PyNite) of a planar Mechanism.

The model is built from the geometry, sections and joint stiffnesses of a
:class:`stiffkit.planar.Mechanism` and shares no compliance formula with the
planar engine: it is the stiffness (displacement) method -- assemble, impose
constraints, condense -- where the engine sums compliances (Nagai & Liu
eqs. (11), (20)-(22)).  It is the independent check of the engine.

What is modelled, and how exactly
---------------------------------
* **Links.**  Every :class:`~stiffkit.planar.Beam` is one PyNite
  Euler-Bernoulli member (``A``, ``Iy = Iz = I``; PyNite's element is exact
  for end loads).  Links lie in planes parallel to XY; the out-of-plane
  degrees of freedom (DZ, RX, RY) are decoupled from the in-plane ones and are
  dropped, so only (DX, DY, RZ) of each node is kept.
* **Joints.**  Each joint has one node for the side of the incoming link and
  one for the side of the outgoing link.  The outgoing side lies ``dz`` above
  the incoming side, so that a **finite joint spring** ``k`` is a PyNite
  member along z whose Saint-Venant torsion ``G J / dz = k`` couples the two
  in-plane rotations (``Iy = Iz = 0``: no bending, so no other in-plane
  coupling).  The two sides share their in-plane translation (an exact
  constraint, below).  A **passive joint** is a release: the two sides'
  rotations are simply not connected.  Each arm lives in its own band of z
  levels, so that PyNite never splits a member at a node of another arm.  A **rigid joint** merges the two
  sides into one node.  At the base, a spring is PyNite's rotational support
  spring, a rigid joint a fixed support, a passive joint a pinned support.
* **Exact constraints** (PyNite has none, so they are imposed on PyNite's
  assembled stiffness matrix ``K`` by a transformation ``u = T q``, with
  ``T`` an orthonormal basis of the null space of the constraint matrix,
  ``K_q = T^T K T`` -- no stiff stand-in members):
  shared translations at joints; a **rigid link** ``u_end = u_start + theta
  x r, theta_end = theta_start``; the **rigid top plate**: every node on the
  plate moves as the plate, ``u = u_P + theta_P x (p - P)``,
  ``theta = theta_P``.
* **Result.**  The plate stiffness is the static condensation of ``K_q`` onto
  the plate's three degrees of freedom (internal zero-energy modes, e.g. a
  four-bar made of passive joints, are skipped as zero pivots); the
  compliance is found by three unit loads at ``P`` (``K_q q = B^T e_k``).
  The condensation runs in extended precision (see :meth:`FrameModel.stiffness`).

Tolerance: the engine and this model agree to about 1e-12 relative (worst seen: 1e-10 over
400 random mechanisms, in consistent units); the tests require 1e-9 (:func:`scaled_error`).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
import scipy.linalg

from ..checks import is_infinite
from ..errors import InvalidParameterError, SingularStiffnessError

__all__ = ["FrameModel", "frame_model", "frame_stiffness", "frame_compliance", "scaled_error"]

_G = 1.0  # shear modulus of the spring members (only G*J/dz matters)


def scaled_error(A: Any, B: Any) -> float:
    """``max|A - B| / max|B|``: the largest entry error relative to the matrix scale."""
    A = np.asarray(A, float)
    B = np.asarray(B, float)
    scale = np.max(np.abs(B))
    return float(np.max(np.abs(A - B)) / scale) if scale > 0 else float(np.max(np.abs(A)))


class FrameModel:
    """The PyNite model of a planar mechanism with its exact constraints.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Numeric mechanism (every value a number; joints 0, finite or inf).
    dz : float
        Height step between the two sides of a joint (m); any positive value
        gives the same in-plane result.

    Attributes
    ----------
    model : Pynite.FEModel3D
        The PyNite model (nodes, members, supports, spring members).
    K : ndarray (n, n)
        PyNite's assembled in-plane stiffness (DX, DY, RZ per node, then the
        three plate degrees of freedom, which carry no stiffness of their own).
    T : ndarray (n, n_q)
        Basis of the constrained displacements.
    """

    def __init__(self, mechanism: Any, dz: float = 0.01):
        from Pynite import FEModel3D
        from Pynite.Analysis import _prepare_model

        if mechanism.symbolic:
            raise InvalidParameterError("mechanism", mechanism,
                                        "must be numeric for the finite-element model")
        self.mechanism = mechanism
        P = np.round(np.array([float(v) for v in mechanism.point]), 14)
        self.P = P
        model = FEModel3D()
        model.add_material("steel", 1.0, _G, 0.3, 1.0)  # E set per section below
        self._mat = {}
        nodes: list[str] = []
        pos: dict[str, np.ndarray] = {}
        cons: list[tuple[dict[str, float], str]] = []  # rows: {dof key: coeff}
        plate_nodes: list[str] = []
        base_fixed: list[str] = []

        def node(name, xy, z):
            model.add_node(name, float(xy[0]), float(xy[1]), float(z))
            model.def_support(name, False, False, True, True, True, False)
            nodes.append(name)
            pos[name] = np.array([float(xy[0]), float(xy[1])])
            return name

        def material(E):
            key = float(E)
            if key not in self._mat:
                name = f"E{len(self._mat)}"
                model.add_material(name, key, _G, 0.3, 1.0)
                self._mat[key] = name
            return self._mat[key]

        def tie_translation(a, b):
            cons.append({(a, 0): 1.0, (b, 0): -1.0})
            cons.append({(a, 1): 1.0, (b, 1): -1.0})

        for i, arm in enumerate(mechanism.arms):
            # coordinates rounded to 1e-14 m: PyNite's member-axis rule divides by
            # zero for a member whose ends differ in y by a denormal number
            pts = [np.round(np.array([float(x), float(y)]), 14) for x, y in arm.points]
            m = len(pts)
            z = float(i)  # one band of levels per arm: no node of one arm lies on
            #               another arm's member (PyNite splits members at such nodes)
            incoming = None  # node on the incoming side of the current joint
            outgoing_nodes = []
            for j in range(m):
                k = arm.joints[j]
                rigid = is_infinite(k)
                passive = (not rigid) and float(k) == 0.0
                last = j == m - 1
                if j == 0:
                    out = node(f"a{i}j{j}o", pts[j], z)
                    # base: translations fixed; rotation fixed / spring / free
                    cons.append({(out, 0): 1.0})
                    cons.append({(out, 1): 1.0})
                    if rigid:
                        cons.append({(out, 2): 1.0})
                    elif not passive:
                        model.def_support_spring(out, "RZ", float(k))
                else:
                    if rigid:
                        out = incoming  # merged
                    else:
                        z += dz
                        out = node(f"a{i}j{j}o", pts[j], z)
                        tie_translation(incoming, out)
                        if not passive:
                            sec = f"s{i}_{j}"
                            model.add_section(sec, 1.0, 0.0, 0.0, float(k) * dz / _G)
                            model.add_member(f"k{i}_{j}", incoming, out, "steel", sec)
                if last:
                    plate_nodes.append(out)
                    break
                # link j from `out` to the incoming node of joint j+1
                nxt = node(f"a{i}j{j + 1}i", pts[j + 1], z)
                beam = arm.links[j]
                if beam is None:
                    d = pts[j + 1] - pts[j]
                    cons.append({(nxt, 0): 1.0, (out, 0): -1.0, (out, 2): float(d[1])})
                    cons.append({(nxt, 1): 1.0, (out, 1): -1.0, (out, 2): -float(d[0])})
                    cons.append({(nxt, 2): 1.0, (out, 2): -1.0})
                else:
                    sec = f"b{i}_{j}"
                    I = float(beam.I)
                    model.add_section(sec, float(beam.A), I, I, I)
                    model.add_member(f"l{i}_{j}", out, nxt, material(beam.E), sec)
                incoming = nxt

        # plate: every plate node moves with the plate point P
        for nm in plate_nodes:
            r = pos[nm] - P
            cons.append({(nm, 0): 1.0, ("P", 0): -1.0, ("P", 2): float(r[1])})
            cons.append({(nm, 1): 1.0, ("P", 1): -1.0, ("P", 2): -float(r[0])})
            cons.append({(nm, 2): 1.0, ("P", 2): -1.0})

        _prepare_model(model)
        K6 = np.asarray(model.Ke(sparse=False, check_stability=False), float)
        index = {}
        sel = []
        for nm in nodes:
            nid = model.nodes[nm].ID
            for a, dof in enumerate((0, 1, 5)):
                index[(nm, a)] = len(sel)
                sel.append(6 * nid + dof)
        n_nodes = len(sel)
        for a in range(3):
            index[("P", a)] = n_nodes + a
        n = n_nodes + 3
        K = np.zeros((n, n))
        K[:n_nodes, :n_nodes] = K6[np.ix_(sel, sel)]
        C = np.zeros((len(cons), n))
        for r, row in enumerate(cons):
            for key, v in row.items():
                C[r, index[key]] += v
        T = scipy.linalg.null_space(C) if len(cons) else np.eye(n)
        self.model = model
        self.K = K
        self.T = T
        self.index = index
        Kq = T.T @ K @ T
        self.Kq = 0.5 * (Kq + Kq.T)
        S = np.zeros((3, n))
        for a in range(3):
            S[a, index[("P", a)]] = 1.0
        self.B = S @ T  # plate displacement from q

    # ---------------------------------------------------------------- results
    def stiffness(self) -> np.ndarray:
        """3x3 plate stiffness at ``P`` (base axes, (x, y, theta)), by static condensation.

        The internal degrees of freedom are eliminated by symmetric Gaussian
        elimination in extended precision (``numpy.longdouble``): the
        condensation subtracts nearly equal large numbers when a soft
        mechanism-like arm sits between stiff links, and double precision
        then loses up to eight digits.  Internal zero-energy modes (pivots
        below 1e-14 of the largest diagonal) are skipped.
        """
        B, Kq = self.B, self.Kq
        V = np.linalg.pinv(B)                      # B V = I
        W = scipy.linalg.null_space(B)             # internal motions (plate fixed)
        Q = np.hstack([W, V]).astype(np.longdouble)
        M = Q.T @ Kq.astype(np.longdouble) @ Q
        nw = W.shape[1]
        tol = np.longdouble(1e-14) * np.max(np.abs(np.diag(M)))
        todo = list(range(nw))
        while todo:
            p = max(todo, key=lambda r: M[r, r])
            todo.remove(p)
            piv = M[p, p]
            if piv > tol:
                M -= np.outer(M[:, p], M[p, :]) / piv
            M[p, :] = 0
            M[:, p] = 0
        Kp = np.array(M[nw:, nw:], dtype=float)
        return 0.5 * (Kp + Kp.T)

    def compliance(self) -> np.ndarray:
        """3x3 plate compliance at ``P`` by three unit loads (``K_q q = B^T e_k``).

        Raises
        ------
        SingularStiffnessError
            If the plate has a free motion (the stiffness is singular).
        """
        Kp = self.stiffness()
        if np.linalg.matrix_rank(Kp) < 3:
            raise SingularStiffnessError("stiffness of frame model", Kp,
                                         "is singular: the plate has a free motion")
        Kq = self.Kq
        if np.linalg.matrix_rank(Kq) == Kq.shape[0]:
            Q = np.linalg.solve(Kq, self.B.T)      # three unit-load solutions
            C = self.B @ Q
        else:                                      # internal zero-energy mode
            C = np.linalg.inv(Kp)
        return 0.5 * (C + C.T)


def frame_model(mechanism: Any, dz: float = 0.01) -> FrameModel:
    """Build the :class:`FrameModel` of a numeric planar mechanism."""
    return FrameModel(mechanism, dz)


def frame_stiffness(mechanism: Any) -> np.ndarray:
    """3x3 stiffness at the mechanism's point from the PyNite frame model."""
    return FrameModel(mechanism).stiffness()


def frame_compliance(mechanism: Any) -> np.ndarray:
    """3x3 compliance at the mechanism's point from the PyNite frame model (unit loads)."""
    return FrameModel(mechanism).compliance()
