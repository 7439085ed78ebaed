"""The spatial engine (Nagai & Liu §III-C-1): elements, steps, symbols, planar embedding, errors."""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from stiffkit import planar
from stiffkit.errors import InvalidParameterError, ShapeError, SingularStiffnessError
from stiffkit.fea.frame3d import scaled_error
from stiffkit.spatial import (Arm, Beam, Joint, Mechanism, beam_local_compliance, dh_transform,
                              element_compliance, jacobian_ijT, module_compliance_eq18,
                              rotation_block, transfer_compliance, transfer_matrix)

E, G = 2.0e11, 8.0e10
INF = math.inf
HYP = dict(max_examples=30, derandomize=True, deadline=None)


def _rot(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


# ---------------------------------------------------------------- elements, eq. (10)
def test_beam_circular_section():
    b = Beam.circular(E, G, 0.02)
    assert math.isclose(b.A, math.pi * 0.02**2 / 4)
    assert math.isclose(b.Iy, math.pi * 0.02**4 / 64) and b.Iy == b.Iz
    assert math.isclose(b.J, 2 * b.Iy)
    d = sp.Symbol("d", positive=True)
    bs = Beam.circular(sp.Symbol("E", positive=True), sp.Symbol("G", positive=True), d)
    assert bs.J == sp.pi * d**4 / 32


@settings(**HYP)
@given(seed=st.integers(0, 2**32 - 1))
def test_beam_compliance_is_the_rotated_local_compliance(seed):
    """Base-axes link compliance = diag(R, R) C_L diag(R, R)^T (eqs. (8)-(9))."""
    rng = np.random.default_rng(seed)
    R = _rot(rng)
    L = rng.uniform(0.1, 1.0)
    p0 = rng.normal(size=3)
    p1 = p0 + L * R[:, 0]
    b = Beam(E, G, 1e-4, rng.uniform(1, 5) * 1e-9, rng.uniform(1, 5) * 1e-9, 2e-9, y_axis=R[:, 1] * 3)
    Rb = rotation_block(R)
    np.testing.assert_allclose(b.compliance(p0, p1), Rb @ beam_local_compliance(b, L) @ Rb.T,
                               rtol=1e-12, atol=1e-12 * np.abs(beam_local_compliance(b, L)).max())


def test_local_compliance_planar_part_is_nagai_liu_28():
    """(x, y, theta_z) part of C_L = the paper's [[a, 0, 0], [0, b, c], [0, c, d]] (§III-D)."""
    L, A, I = 0.3, 1e-4, 2e-9
    C = beam_local_compliance(Beam(E, G, A, 1e-9, I, 1e-9, y_axis=(0, 1, 0)), L)
    sub = C[np.ix_([0, 1, 5], [0, 1, 5])]
    np.testing.assert_allclose(sub, [[L / (E * A), 0, 0], [0, L**3 / (3 * E * I), L**2 / (2 * E * I)],
                                     [0, L**2 / (2 * E * I), L / (E * I)]], rtol=1e-14)


def test_element_compliance_eq10():
    rng = np.random.default_rng(3)
    R = _rot(rng)
    CJ = np.diag([0, 0, 0, 0, 0, 1e-3])
    CL = np.diag(rng.uniform(1, 2, 6))
    Rb = rotation_block(R)
    np.testing.assert_allclose(element_compliance(CJ, CL, R), CJ + np.linalg.inv(Rb) @ CL @ Rb)
    np.testing.assert_allclose(element_compliance(None, None, R), np.zeros((6, 6)))


def test_joint_compliance_and_twist():
    j = Joint("P", (0, 3, 4), 10.0)
    np.testing.assert_allclose(j.axis, [0, 0.6, 0.8])
    C = j.compliance(sym=False)
    np.testing.assert_allclose(C[:3, :3], np.outer([0, 0.6, 0.8], [0, 0.6, 0.8]) / 10)
    assert not C[3:].any()
    assert not Joint("R", (1, 0, 0), INF).compliance(sym=False).any()
    with pytest.raises(InvalidParameterError, match="passive"):
        Joint("R", (1, 0, 0), 0).compliance(sym=False)


# ---------------------------------------------------------------- transfer, eqs. (13)-(19), (27)
@settings(**HYP)
@given(seed=st.integers(0, 2**32 - 1))
def test_eq18_reduces_to_eq19(seed):
    rng = np.random.default_rng(seed)
    R_Bij, R_BT = _rot(rng), _rot(rng)
    P = rng.normal(size=3)                     # ^ij P_T
    M = rng.normal(size=(6, 6))
    C = M @ M.T
    R_ijT = R_Bij.T @ R_BT
    np.testing.assert_allclose(module_compliance_eq18(C, R_BT, R_ijT, P),
                               transfer_compliance(C, R_Bij, P), rtol=1e-10, atol=1e-12 * np.abs(C).max())


def test_eq14_is_the_rigid_body_map():
    """J_ijT maps the plate twist to the twist of a frame carried rigidly (eq. (13))."""
    rng = np.random.default_rng(1)
    R, P = _rot(rng), rng.normal(size=3)
    t_T = rng.normal(size=6)                   # in Sigma_T
    d, th = t_T[:3], t_T[3:]
    # O_ij = O_T - R P in Sigma_T components; its translation is d + th x (O_ij - O_T)
    expect = np.concatenate([R @ (d + np.cross(th, -R.T @ P)), R @ th])
    np.testing.assert_allclose(jacobian_ijT(R, P) @ t_T, expect, atol=1e-12)


def test_transfer_moves_a_joint_twist():
    """A rotation about z at O_ij moves O_T = O_ij + (1, 0, 0) along +y."""
    A = transfer_matrix(np.eye(3), [1.0, 0.0, 0.0])
    np.testing.assert_allclose(A @ [0, 0, 0, 0, 0, 1.0], [0, 1, 0, 0, 0, 1])


@settings(**HYP)
@given(seed=st.integers(0, 2**32 - 1))
def test_planar_transfer_eq27_is_the_restriction_of_eq19(seed):
    """Eq. (27) = eq. (19) on the (x, y, theta_z) rows and columns; and = the planar engine's G_ij."""
    rng = np.random.default_rng(seed)
    phi = rng.uniform(-math.pi, math.pi)
    c, s = math.cos(phi), math.sin(phi)
    R2 = np.array([[c, -s], [s, c]])
    P2 = rng.normal(size=2)
    R3 = np.eye(3)
    R3[:2, :2] = R2
    A6 = transfer_matrix(R3, [*P2, 0.0])
    A3 = transfer_matrix(R2, P2)
    np.testing.assert_allclose(A6[np.ix_([0, 1, 5], [0, 1, 5])], A3, atol=1e-15)
    np.testing.assert_allclose(A3, planar.transfer_matrix(c, s, R2 @ P2), atol=1e-15)


def test_transfer_symbolic():
    x, y, z = sp.symbols("x y z", real=True)
    A = transfer_matrix(sp.eye(3), sp.Matrix([x, y, z]))
    assert A[:3, 3:] == -sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


# ---------------------------------------------------------------- D-H frames
def test_dh_frames_give_the_same_module_compliances():
    """Element compliances in D-H frames (eq. (10) with ^{i(j-1)}R_ij), moved by eq. (19)
    with ^B R_ij and ^ij P_T, equal the base-axes path."""
    b = Beam.circular(E, G, 0.012)
    dh = [(0.0, 0.0, 0.1, 0.3), (math.pi / 2, 0.25, 0.0, -0.4), (-math.pi / 3, 0.2, 0.05, 0.7)]
    arm = Arm.from_dh(dh, ["R", "R", "P"], [2e3, 0.0, 5e6], [b, b])
    T = np.array([0.1, 0.2, 0.3])
    for j in range(arm.m):
        F = arm.frames[j]
        R, o = F[:3, :3], F[:3, 3]
        np.testing.assert_allclose(arm.joints[j].axis, R[:, 2])
        C_dh = arm.element_compliance_dh(j)
        via_dh = transfer_compliance(C_dh, R, R.T @ (T - o))
        direct = arm.module_compliance(j, T, joint=not arm.joints[j].passive)
        np.testing.assert_allclose(via_dh, direct, rtol=1e-10, atol=1e-12 * np.abs(direct).max())
    # the joint compliance in its D-H frame is diag(0, ..., 1/k) in the R slot
    np.testing.assert_allclose(arm.element_compliance_dh(0), np.diag([0, 0, 0, 0, 0, 1 / 2e3]), atol=1e-18)


def test_dh_transform_symbolic_matches_numeric():
    q = sp.Symbol("q", real=True)
    Ts = dh_transform(sp.pi / 2, 0.3, 0.1, q)
    Tn = dh_transform(math.pi / 2, 0.3, 0.1, 0.4)
    np.testing.assert_allclose(np.array(Ts.subs(q, 0.4).evalf(), dtype=float), Tn, atol=1e-15)


# ---------------------------------------------------------------- passive joints, symbols
def test_passive_tip_pin_cantilever():
    """Clamped beam, passive z-pin at the tip: 3EI/L^3 in y, 12EI/L^3 in z, 0 about z."""
    b = Beam.circular(E, G, 0.01)
    L = 0.4
    arm = Arm([(0, 0, 0), (L, 0, 0)], [Joint("R", (0, 0, 1), INF), Joint("R", (0, 0, 1), 0)], [b])
    K = Mechanism([arm]).stiffness()
    EI = E * b.Iz
    np.testing.assert_allclose(np.diag(K), [E * b.A / L, 3 * EI / L**3, 12 * EI / L**3, G * b.J / L,
                                            4 * EI / L, 0.0], rtol=1e-12, atol=1e-9)
    with pytest.raises(SingularStiffnessError):
        Mechanism([arm]).compliance()


def test_symbolic_and_numeric_share_one_path():
    Es, Gs, As, Is, Js, k = sp.symbols("E G A I J k", positive=True)
    bs = Beam(Es, Gs, As, Is, Is, Js)
    pts = [(0, 0, 0), (sp.Rational(3, 10), 0, 0), (sp.Rational(3, 10), sp.Rational(1, 5), 0)]
    arm = Arm(pts, [Joint("R", (0, 0, 1), k), Joint("R", (0, 0, 1), 0), Joint("R", (1, 0, 0), sp.oo)],
              [bs, bs])
    mech = Mechanism([arm], point=(sp.Rational(3, 10), sp.Rational(1, 10), 0))
    Ks = mech.stiffness()
    assert isinstance(Ks, sp.MatrixBase) and Ks.shape == (6, 6)
    vals = {Es: E, Gs: G, As: 1e-4, Is: 2e-9, Js: 3e-9, k: 5e3}
    bn = Beam(E, G, 1e-4, 2e-9, 2e-9, 3e-9)
    armn = Arm([(0, 0, 0), (0.3, 0, 0), (0.3, 0.2, 0)],
               [Joint("R", (0, 0, 1), 5e3), Joint("R", (0, 0, 1), 0), Joint("R", (1, 0, 0), INF)], [bn, bn])
    Kn = Mechanism([armn], point=(0.3, 0.1, 0)).stiffness()
    Kv = np.array(Ks.subs(vals).evalf(), dtype=float)
    assert scaled_error(Kv, Kn) < 1e-12


def test_substitution_route_equals_projection():
    """Eq. (22) the paper's way (symbols K_J, cancel, set 0) = the exact projection."""
    k = sp.Symbol("k", positive=True)
    b = Beam(1, 1, 1, 1, 1, 1)
    arm = Arm([(0, 0, 0), (1, 0, 0)], [Joint("R", (0, 0, 1), k), Joint("R", (0, 1, 0), 0)], [b])
    mech = Mechanism([arm])
    K1 = mech.stiffness()
    K2 = mech.stiffness_by_substitution()
    assert (K1 - K2).applyfunc(sp.cancel) == sp.zeros(6, 6)
    assert mech.passive_symbols() == [sp.Symbol("K_J12", positive=True)]


def test_symbolic_unit_axis_accepted():
    q = sp.Symbol("q", real=True)
    j = Joint("P", (sp.cos(q), sp.sin(q), 0), 1e6)
    assert j.axis[0] == sp.cos(q)
    b = Beam.circular(E, G, 0.01)
    arm = Arm([(0, 0, 0), (0.3, 0, 0)], [Joint("R", (0, 0, 1), INF), j], [b])
    K = Mechanism([arm]).stiffness()
    Kn = np.array(K.subs(q, 0.7).evalf(), dtype=float)
    armn = Arm([(0, 0, 0), (0.3, 0, 0)], [Joint("R", (0, 0, 1), INF),
                                          Joint("P", (math.cos(0.7), math.sin(0.7), 0), 1e6)], [b])
    assert scaled_error(Kn, Mechanism([armn]).stiffness()) < 1e-12


# ---------------------------------------------------------------- planar embedding
def _planar_case(rng):
    """A random planar mechanism and the same mechanism in the spatial engine."""
    n = int(rng.integers(1, 4))
    T = rng.normal(scale=0.05, size=2)
    p_arms, s_arms = [], []
    for i in range(n):
        m = int(rng.integers(2, 4))
        phi = 2 * math.pi * i / n + rng.uniform(-0.4, 0.4)
        base = T + 0.4 * np.array([math.cos(phi), math.sin(phi)])
        pts = [base + (T - base) * (k / (m - 1)) + (rng.normal(scale=0.06, size=2) if 0 < k < m - 1 else 0)
               for k in range(m)]
        ks = [float(rng.choice([0.0, INF, rng.uniform(1e3, 1e5)])) for _ in range(m)]
        ks[0] = rng.uniform(1e3, 1e5) if ks[0] == 0 and n == 1 else ks[0]
        links_p, links_s = [], []
        for j in range(m - 1):
            if j > 0 and rng.random() < 0.3:
                links_p.append(None)
                links_s.append(None)
                continue
            h, w = rng.uniform(0.005, 0.02, size=2)
            links_p.append(planar.Beam.rectangular(E, h, w))
            # in-plane bending about base z: section y = base z carries Iy = w h^3/12
            links_s.append(Beam(E, G, h * w, w * h**3 / 12, h * w**3 / 12, 0.2 * h * w * min(h, w)**2,
                                y_axis=(0, 0, 1)))
        if all(l is None for l in links_s):
            h, w = 0.01, 0.01
            links_p[0] = planar.Beam.rectangular(E, h, w)
            links_s[0] = Beam(E, G, h * w, w * h**3 / 12, h * w**3 / 12, 1e-10, y_axis=(0, 0, 1))
        p_arms.append(planar.Arm([tuple(p) for p in pts], ks, links_p))
        s_arms.append(Arm([(p[0], p[1], 0.0) for p in pts], [Joint("R", (0, 0, 1), k) for k in ks], links_s))
    return planar.Mechanism(p_arms, point=tuple(T)), Mechanism(s_arms, point=(T[0], T[1], 0.0))


@settings(**HYP)
@given(seed=st.integers(0, 2**32 - 1))
def test_planar_mechanism_embedded_in_the_spatial_engine(seed):
    pm, sm = _planar_case(np.random.default_rng(seed))
    Kp = pm.stiffness()
    Ks = sm.stiffness()
    idx = [0, 1, 5]
    sub = Ks[np.ix_(idx, idx)]
    scale = np.sqrt(np.outer(np.abs(np.diag(Kp)), np.abs(np.diag(Kp)))) + np.abs(Kp).max() * 1e-300
    ok = np.diag(Kp) > 0
    err = np.abs(sub - Kp)[np.ix_(ok, ok)] / scale[np.ix_(ok, ok)]
    assert err.max(initial=0.0) < 1e-10
    assert np.abs(sub - Kp)[~ok].max(initial=0.0) <= 1e-9 * np.abs(Kp).max()
    # in-plane and out-of-plane problems decouple
    out = [2, 3, 4]
    assert np.abs(Ks[np.ix_(idx, out)]).max() <= 1e-9 * np.sqrt(np.abs(Ks).max() * np.abs(np.diag(Ks)).max())


def test_planar_paper_example_embedded():
    """Nagai & Liu Fig. 5 mechanism (planar engine) reproduced in the spatial engine."""
    from stiffkit.papers import nagai_liu
    pm = nagai_liu.fig5_mechanism(nagai_liu.section("I"))
    arms = []
    for a in pm.arms:
        links = [None if b is None else Beam(b.E, b.E / 2.6, b.A, b.I, b.I, 2 * b.I) for b in a.links]
        arms.append(Arm([(float(x), float(y), 0.0) for x, y in a.points],
                        [Joint("R", (0, 0, 1), k) for k in a.joints], links))
    sm = Mechanism(arms, point=(float(pm.point[0]), float(pm.point[1]), 0.0))
    Kp = np.asarray(pm.stiffness(), float)
    sub = sm.stiffness()[np.ix_([0, 1, 5], [0, 1, 5])]
    np.testing.assert_allclose(sub, Kp, rtol=1e-10, atol=1e-10 * np.abs(Kp).max())


# ---------------------------------------------------------------- bad input
def test_joint_errors():
    with pytest.raises(InvalidParameterError, match="axis"):
        Joint("R", (0, 0, 0), 1.0)
    with pytest.raises(InvalidParameterError, match="kind"):
        Joint("U", (0, 0, 1), 1.0)
    with pytest.raises(InvalidParameterError, match="stiffness"):
        Joint("R", (0, 0, 1), -1.0)
    with pytest.raises(ShapeError):
        Joint("R", (0, 1), 1.0)
    a, b = sp.symbols("a b", real=True)
    with pytest.raises(InvalidParameterError, match="unit vector"):
        Joint("P", (a, b, 0), 1.0)          # not provably unit: refused, not normalised
    with pytest.raises(InvalidParameterError, match="unit vector"):
        Joint("R", (a, 0, 0), 1.0)
    with pytest.raises(InvalidParameterError, match="zero"):
        Joint("P", (a - a, 0, 0), 1.0)


def test_beam_errors():
    with pytest.raises(InvalidParameterError, match="^E = "):
        Beam(-1.0, G, 1, 1, 1, 1)
    with pytest.raises(InvalidParameterError, match="^G = "):
        Beam(E, 0.0, 1, 1, 1, 1)
    with pytest.raises(InvalidParameterError, match="^J = "):
        Beam(E, G, 1, 1, 1, -1)
    with pytest.raises(InvalidParameterError, match="y_axis.*Iy != Iz"):
        Beam(E, G, 1e-4, 1e-9, 2e-9, 1e-9)
    with pytest.raises(InvalidParameterError, match="y_axis"):
        Beam(E, G, 1e-4, 1e-9, 2e-9, 1e-9, y_axis=(0, 0, 0))
    with pytest.raises(InvalidParameterError, match="diameter"):
        Beam.circular(E, G, 0)
    with pytest.raises(InvalidParameterError, match="^E = "):
        Beam(sp.Symbol("E", negative=True), G, 1, 1, 1, 1)


def test_arm_errors():
    b = Beam.circular(E, G, 0.01)
    R = Joint("R", (0, 0, 1), INF)
    with pytest.raises(InvalidParameterError, match=r"links\[0\].*coincident"):
        Arm([(0, 0, 0), (0, 0, 0)], [R, R], [b])
    Arm([(0, 0, 0), (0, 0, 0)], [R, R], [None])           # a universal joint is fine
    with pytest.raises(InvalidParameterError, match=r"links\[0\].y_axis.*perpendicular"):
        Arm([(0, 0, 0), (1, 0, 0)], [R, R], [Beam(E, G, 1e-4, 1e-9, 2e-9, 1e-9, y_axis=(1, 1, 0))])
    with pytest.raises(InvalidParameterError, match="links"):
        Arm([(0, 0, 0), (1, 0, 0)], [R, R], [])
    with pytest.raises(InvalidParameterError, match="joints"):
        Arm([(0, 0, 0), (1, 0, 0)], [R], [b])
    with pytest.raises(InvalidParameterError, match=r"joints\[1\]"):
        Arm([(0, 0, 0), (1, 0, 0)], [R, 5.0], [b])
    with pytest.raises(InvalidParameterError, match=r"links\[0\]"):
        Arm([(0, 0, 0), (1, 0, 0)], [R, R], ["steel"])
    with pytest.raises(InvalidParameterError, match=r"points\[1\]"):
        Arm([(0, 0, 0), (1, 0, "x")], [R, R], [b])
    x = sp.Symbol("x", real=True)
    with pytest.raises(InvalidParameterError, match=r"links\[0\].*coincident"):
        Arm([(x, 0, 0), (x, 0, 0)], [R, R], [b])
    with pytest.raises(InvalidParameterError, match="dh"):
        Arm.from_dh([(0, 0, 0)], ["R"], [1.0], [])


def test_mechanism_errors():
    b = Beam.circular(E, G, 0.01)
    R = Joint("R", (0, 0, 1), INF)
    with pytest.raises(InvalidParameterError, match="arms"):
        Mechanism([])
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]"):
        Mechanism(["arm"])
    arm = Arm([(0, 0, 0), (1, 0, 0)], [R, R], [b])
    with pytest.raises(ShapeError):
        Mechanism([arm], point=(0, 0))
    rigid = Arm([(0, 0, 0), (0, 0, 0)], [R, R], [None])    # nothing flexible: infinite stiffness
    with pytest.raises(SingularStiffnessError, match="rigid"):
        Mechanism([rigid]).stiffness()
    free = Arm([(0, 0, 0), (1, 0, 0)], [Joint("R", (0, 0, 1), 0), R], [b])
    with pytest.raises(SingularStiffnessError, match="stiffness of Mechanism"):
        Mechanism([free]).compliance()


def test_symbolic_reference_point_with_numeric_arms():
    z = sp.Symbol("z", real=True)
    b = Beam.circular(E, G, 0.01)
    arm = Arm([(0, 0, 0), (0.3, 0, 0)], [Joint("R", (0, 0, 1), INF), Joint("R", (0, 0, 1), 0)], [b])
    mech = Mechanism([arm], point=(0.3, 0, z))
    K = mech.stiffness()
    assert isinstance(K, sp.MatrixBase)
    Kn = Mechanism([arm], point=(0.3, 0, 0.1)).stiffness()
    assert scaled_error(np.array(K.subs(z, 0.1).evalf(), dtype=float), Kn) < 1e-12
    C_arm = mech.arm_compliance(0)            # passive joint as the symbol K_J12
    assert sp.Symbol("K_J12", positive=True) in C_arm.free_symbols
