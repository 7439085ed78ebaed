"""The discretised planar mechanism of :mod:`stiffkit.loaded` and its energy (one concept: the model).

:func:`build` turns a numeric :class:`stiffkit.planar.Mechanism` into a :class:`Model`: every flexible
link split into corotational Euler-Bernoulli beam elements (Crisfield 1991, vol. 1, ch. 7: the rigid
motion of each element exact, its deformation relative to its chord linear), rigid links and the plate
as rigid bodies, joints as exact position constraints with a rotational spring (``0`` passive, ``inf``
welded). The functions here give the energy's gradient and Hessian and the constraints at a
displacement ``u`` (``_system``); :mod:`stiffkit.loaded` solves for the equilibrium on them and
condenses the tangent stiffness. ``stiffkit.loaded.Model`` and ``stiffkit.loaded.build`` are these.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from .errors import InvalidParameterError

__all__ = ["Model", "build"]

_GROUND, _PLATE = -1, 0


# --------------------------------------------------------------------------------------------- model
@dataclass
class Model:
    """The discretised mechanism: nodes (x, y, θ), beam elements, joints, the plate.

    Attributes
    ----------
    n_nodes : int
        Node 0 is the plate (its reference point is the mechanism's point); the others are beam nodes and
        rigid-link bodies.
    X0 : (n_nodes, 2) ndarray
        Reference positions of the nodes, m.
    elements : (n_e, 2) int ndarray
        Node pairs of the beam elements; ``L0``, ``beta0``, ``EA``, ``EI`` their lengths (m), chord angles
        (rad), axial (N) and bending (N m^2) rigidities.
    joints : list of dict
        ``in``/``out``: (node or -1 for the ground, offset (2,) from the node's reference point, m) of the
        two sides; ``k``: stiffness (N m/rad; 0 passive, inf welded); ``where``: "arms[i].joints[j]".
    size : float
        Length scale of the mechanism, m.
    """

    n_nodes: int
    X0: np.ndarray
    elements: np.ndarray
    L0: np.ndarray
    beta0: np.ndarray
    EA: np.ndarray
    EI: np.ndarray
    joints: list
    size: float
    point: np.ndarray
    mechanism: Any = field(repr=False, default=None)

    @property
    def ndof(self) -> int:
        return 3 * self.n_nodes


def build(mechanism, elements: int = 8) -> Model:
    """Discretise a numeric :class:`stiffkit.planar.Mechanism` (``elements`` beam elements per flexible link).

    Raises
    ------
    InvalidParameterError
        For a symbolic mechanism, or ``elements`` not a positive integer.
    """
    from . import planar
    if not isinstance(mechanism, planar.Mechanism):
        raise InvalidParameterError("mechanism", mechanism,
                                    "must be a stiffkit.planar.Mechanism (the loaded case is planar here)")
    if mechanism.symbolic:
        raise InvalidParameterError("mechanism", "symbolic",
                                    "the loaded equilibrium is solved numerically: give numbers")
    if not isinstance(elements, (int, np.integer)) or isinstance(elements, bool) or elements < 1:
        raise InvalidParameterError("elements", elements, "must be a positive integer (elements per link)")
    P = np.array([float(v) for v in mechanism.point])
    X0 = [P]
    elems, L0, b0, EA, EI, joints = [], [], [], [], [], []

    def new_node(x):
        X0.append(np.asarray(x, float))
        return len(X0) - 1
    for i, arm in enumerate(mechanism.arms):
        pts = [np.array([float(x), float(y)]) for x, y in arm.points]
        side_in = (_GROUND, pts[0])                     # the ground holds the base joint at its position
        for j in range(arm.m):
            if j < arm.m - 1:
                b = arm.links[j]
                if b is None:                           # a rigid link: one body, reference at its start
                    nd = new_node(pts[j])
                    side_out, next_in = (nd, np.zeros(2)), (nd, pts[j + 1] - pts[j])
                else:
                    nodes = [new_node(pts[j] + t * (pts[j + 1] - pts[j]))
                             for t in np.linspace(0.0, 1.0, elements + 1)]
                    d = pts[j + 1] - pts[j]
                    L = float(np.hypot(*d))
                    for a_, b_ in zip(nodes[:-1], nodes[1:]):
                        elems.append((a_, b_))
                        L0.append(L / elements)
                        b0.append(math.atan2(d[1], d[0]))
                        EA.append(float(b.E * b.A))
                        EI.append(float(b.E * b.I))
                    side_out, next_in = (nodes[0], np.zeros(2)), (nodes[-1], np.zeros(2))
            else:                                       # the last joint carries the plate
                side_out, next_in = (_PLATE, pts[j] - P), None
            joints.append({"in": side_in, "out": side_out, "k": float(arm.joints[j]),
                           "where": f"arms[{i}].joints[{j}]"})
            side_in = next_in
    X0 = np.array(X0)
    return Model(len(X0), X0, np.array(elems, int).reshape(-1, 2), np.array(L0), np.array(b0),
                 np.array(EA), np.array(EI), joints, float(mechanism.size()), P, mechanism)


# --------------------------------------------------------------------------------------------- energy
def _rot(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s], [s, c]])


def _beams(model: Model, u: np.ndarray):
    """Internal force vector and tangent matrix of the corotational beam elements (Crisfield's 2-D element)."""
    n = model.ndof
    f = np.zeros(n)
    K = np.zeros((n, n))
    if len(model.elements) == 0:
        return f, K, np.zeros((0, 3))
    a, b = model.elements[:, 0], model.elements[:, 1]
    x = model.X0 + u.reshape(-1, 3)[:, :2]
    th = u.reshape(-1, 3)[:, 2]
    d = x[b] - x[a]
    l = np.hypot(d[:, 0], d[:, 1])
    c, s = d[:, 0] / l, d[:, 1] / l
    c0, s0 = np.cos(model.beta0), np.sin(model.beta0)
    rig = np.arctan2(c0 * s - s0 * c, c0 * c + s0 * s)          # chord rotation β - β0
    ul = l - model.L0
    t1, t2 = th[a] - rig, th[b] - rig
    kA, kB = model.EA / model.L0, model.EI / model.L0
    N = kA * ul
    M1, M2 = kB * (4 * t1 + 2 * t2), kB * (2 * t1 + 4 * t2)
    z0 = np.zeros_like(c)
    r = np.stack([-c, -s, z0, c, s, z0], 1)                        # d l / d q
    zz = np.stack([s, -c, z0, -s, c, z0], 1)                      # l d β / d q
    B1 = np.stack([z0, z0, z0 + 1, z0, z0, z0], 1) - zz / l[:, None]
    B2 = np.stack([z0, z0, z0, z0, z0, z0 + 1], 1) - zz / l[:, None]
    fe = r * N[:, None] + B1 * M1[:, None] + B2 * M2[:, None]
    Kl = (kA[:, None, None] * r[:, :, None] * r[:, None, :]
          + kB[:, None, None] * (4 * B1[:, :, None] * B1[:, None, :] + 2 * B1[:, :, None] * B2[:, None, :]
                                 + 2 * B2[:, :, None] * B1[:, None, :] + 4 * B2[:, :, None] * B2[:, None, :]))
    Kg = ((N / l)[:, None, None] * zz[:, :, None] * zz[:, None, :]
          + ((M1 + M2) / l**2)[:, None, None] * (r[:, :, None] * zz[:, None, :] + zz[:, :, None] * r[:, None, :]))
    Ke = Kl + Kg
    dofs = np.concatenate([3 * a[:, None] + np.arange(3), 3 * b[:, None] + np.arange(3)], 1)
    np.add.at(f, dofs, fe)
    np.add.at(K, (dofs[:, :, None], dofs[:, None, :]), Ke)
    return f, K, np.stack([N, M1, M2], 1)


def _side(model, u, side):
    """Position (2,), rotation, d position / d (x, y, θ), d² position / d θ² of a joint side."""
    node, r = side
    if node == _GROUND:
        return r.copy(), 0.0, None, None
    q = u[3 * node:3 * node + 3]
    R = _rot(q[2])
    Rr = R @ r
    pos = model.X0[node] + q[:2] + Rr
    dR = np.array([-Rr[1], Rr[0]])
    return pos, q[2], np.array([[1.0, 0.0, dR[0]], [0.0, 1.0, dR[1]]]), -Rr


def _joints(model: Model, u: np.ndarray, preload: np.ndarray):
    """Spring energy gradient/Hessian, constraint values, Jacobian and constraint Hessians (per row)."""
    n = model.ndof
    f = np.zeros(n)
    K = np.zeros((n, n))
    g, G, Hg = [], [], []
    for jt, off in zip(model.joints, preload):
        pi, ri, Ji, Hi = _side(model, u, jt["in"])
        po, ro, Jo, Ho = _side(model, u, jt["out"])
        ni, no = jt["in"][0], jt["out"][0]
        for row in range(2):
            grow = np.zeros(n)
            hess = []
            if Ji is not None:
                grow[3 * ni:3 * ni + 3] += Ji[row]
                hess.append((3 * ni + 2, Hi[row]))
            if Jo is not None:
                grow[3 * no:3 * no + 3] -= Jo[row]
                hess.append((3 * no + 2, -Ho[row]))
            g.append(pi[row] - po[row])
            G.append(grow)
            Hg.append(hess)
        k = jt["k"]
        rot = np.zeros(n)
        if ni != _GROUND:
            rot[3 * ni + 2] -= 1.0
        if no != _GROUND:
            rot[3 * no + 2] += 1.0
        rel = (ro - ri)
        if math.isinf(k):
            g.append(rel)
            G.append(rot)
            Hg.append([])
        elif k > 0:
            f += k * (rel - off) * rot
            K += k * np.outer(rot, rot)
    return f, K, np.array(g), np.array(G).reshape(-1, n), Hg


def _constraint_hessian(Hg, lam, n):
    H = np.zeros((n, n))
    for hess, l_ in zip(Hg, lam):
        for dof, val in hess:
            H[dof, dof] += l_ * val
    return H


def _preload_vector(model: Model, preload) -> np.ndarray:
    off = np.zeros(len(model.joints))
    if preload is None:
        return off
    if not isinstance(preload, Mapping):
        raise InvalidParameterError("preload", preload,
                                    "must be a mapping {(arm, joint): rest-angle offset in rad}")
    index = {}
    for t, jt in enumerate(model.joints):
        i, j = (int(v) for v in jt["where"].replace("arms[", "").replace("].joints[", " ").rstrip("]").split())
        index[(i, j)] = t
    for key, val in preload.items():
        if key not in index:
            raise InvalidParameterError(f"preload[{key!r}]", val, "names no joint (use (arm, joint), 0-based)")
        t = index[key]
        k = model.joints[t]["k"]
        if not (0 < k < math.inf):
            raise InvalidParameterError(f"preload[{key!r}]", val,
                                        f"joint {model.joints[t]['where']} has stiffness {k}: only a finite "
                                        "spring (an actuator) can be preloaded")
        v = float(val)
        if not math.isfinite(v):
            raise InvalidParameterError(f"preload[{key!r}]", val, "must be a finite angle in rad")
        off[t] = v
    return off


def _system(model, u, lam, w, off):
    """At displacement ``u`` (3 n_nodes,), multipliers ``lam``, wrench ``w`` (3,), preload offsets ``off``:
    the residual (gradient of the total potential plus ``G^T lam``), the constraints ``g``, the Hessian
    ``H`` (with the constraint curvatures), the constraint Jacobian ``G`` and the member forces."""
    fb, Kb, forces = _beams(model, u)
    fj, Kj, g, G, Hg = _joints(model, u, off)
    grad = fb + fj
    grad[:3] -= w
    H = Kb + Kj + _constraint_hessian(Hg, lam, model.ndof)
    return grad + G.T @ lam, g, H, G, forces
