"""Spatial engine (Nagai & Liu §III-C-1) against an independent PyNite 3-D frame model.

Random spatial mechanisms (seeded through hypothesis, derandomized): 1 to 3
arms of 1 to 3 beams ending at a common plate node, round and rectangular
sections (Iy != Iz with a principal y axis), rigid joints with random axes,
joint springs along the member axis (R: torsion, P: axial), passive joints
along or across a member (releases), universal joints (two passive revolute
joints at one point).  Agreement: 1e-9 in the unit-free scaled error
max |dK_ij| / sqrt(K_ii K_jj) for the stiffness; the compliances (both sides
invert a stiffness) agree to max(1e-9, 1e-12 kappa), kappa the condition number
of the unit-free stiffness (measured over 200 seeds: stiffness <= 2.7e-10,
compliance <= 2.2e-14 kappa).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings, strategies as st

from stiffkit.errors import InvalidParameterError, SingularStiffnessError
from stiffkit.fea.frame3d import frame_compliance, frame_stiffness, member_axes, scaled_error
from stiffkit.spatial import Arm, Beam, Joint, Mechanism

TOL = 1e-9
E, G = 2.0e11, 8.0e10


def _perp(rng, x):
    v = rng.normal(size=3)
    v -= v.dot(x) * x
    return v / np.linalg.norm(v)


def _beam(rng, pi, pj):
    x = (pj - pi) / np.linalg.norm(pj - pi)
    if rng.random() < 0.5:
        return Beam.circular(E * rng.uniform(0.5, 1.5), G * rng.uniform(0.5, 1.5), rng.uniform(0.006, 0.02))
    h, w = rng.uniform(0.005, 0.02, size=2)
    Iy, Iz = w * h**3 / 12, h * w**3 / 12
    J = 0.3 * min(h, w) ** 3 * max(h, w)
    return Beam(E, G, h * w, Iy, Iz, J, y_axis=_perp(rng, x))


def random_arm(rng, T, base):
    """A random FE-expressible arm from ``base`` to the plate node ``T``."""
    nlinks = int(rng.integers(1, 4))
    pts = [base] + [base + (T - base) * (k / nlinks) + rng.normal(scale=0.08, size=3)
                    for k in range(1, nlinks)] + [T]
    points, joints, links = [], [], []
    for g, p in enumerate(pts):
        last = g == len(pts) - 1
        a0, a1 = (pts[g - 1], p) if last else (p, pts[g + 1])
        x = (a1 - a0) / np.linalg.norm(a1 - a0)
        kind = rng.choice(["rigid", "rigid", "spring", "passive_x", "passive_perp", "u"])
        if g == 0 and kind in ("passive_x",):
            kind = "spring"
        group = []
        if kind == "rigid":
            group.append(Joint(str(rng.choice(["R", "P"])), rng.normal(size=3), math.inf))
        elif kind == "spring":
            jk = str(rng.choice(["R", "P"]))
            k = rng.uniform(1e3, 1e5) if jk == "R" else rng.uniform(1e6, 1e8)
            group.append(Joint(jk, x * rng.choice([-1, 1]), k))
        elif kind == "passive_x":
            group.append(Joint("R", x, 0.0))
        else:   # axes across a member: its principal axes (resolved below)
            group.append(("perp", kind))
        for jt in group:
            points.append(p)
            joints.append(jt)
        if not last:
            links.append("beam")
    # draw beams, then resolve the perpendicular passive joints against them
    beams, yperp = [], []
    for g in range(len(pts) - 1):
        beams.append(_beam(rng, pts[g], pts[g + 1]))
        x = (pts[g + 1] - pts[g]) / np.linalg.norm(pts[g + 1] - pts[g])
        yperp.append(_perp(rng, x) if beams[-1].symmetric else np.asarray(beams[-1].y_axis, float))
    P, J, L = [], [], []
    for g, p in enumerate(pts):
        last = g == len(pts) - 1
        y = yperp[g - 1] if last else yperp[g]
        a0, a1 = (pts[g - 1], p) if last else (p, pts[g + 1])
        x = (a1 - a0) / np.linalg.norm(a1 - a0)
        jt = joints[g]
        if isinstance(jt, tuple):
            z = np.cross(x, y)
            if jt[1] == "u":
                new = [Joint("R", y, 0.0), Joint("R", z, 0.0)]
            else:
                new = [Joint(str(rng.choice(["R", "P"])), y if rng.random() < 0.5 else z, 0.0)]
        else:
            new = [jt]
        for n, jj in enumerate(new):
            if n > 0:
                L.append(None)
            P.append(p)
            J.append(jj)
        if not last:
            L.append(beams[g])
    return Arm(P, J, L)


def random_mechanism(seed):
    rng = np.random.default_rng(seed)
    T = rng.normal(scale=0.1, size=3)
    n = int(rng.integers(1, 4))
    arms = []
    for i in range(n):
        phi = 2 * math.pi * i / n + rng.uniform(-0.3, 0.3)
        base = T + np.array([0.4 * math.cos(phi), 0.4 * math.sin(phi), -0.3]) + rng.normal(scale=0.05, size=3)
        arms.append(random_arm(rng, T, base))
    return Mechanism(arms, point=T)


@settings(max_examples=40, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1))
def test_random_mechanisms_match_frame_fe(seed):
    mech = random_mechanism(seed)
    try:
        K = mech.stiffness()
        C = mech.compliance()
    except SingularStiffnessError:
        # a free motion of the plate: the frame model must be unstable too
        with pytest.raises(Exception):
            frame_compliance(mech)
        return
    d = 1 / np.sqrt(np.diag(K))
    kappa = np.linalg.cond(d[:, None] * K * d[None, :])   # condition of the unit-free stiffness
    assume(kappa < 1e8)   # nearly free plates are not a fair round-off test
    try:
        K_fe = frame_stiffness(mech)
    except InvalidParameterError as exc:   # a member free on its own: not expressible in PyNite
        assume("releases" not in str(exc))
        raise
    assert scaled_error(K_fe, K) < TOL
    # the compliance is K^-1 on both sides: round-off grows with kappa
    C_fe = frame_compliance(mech)
    assert scaled_error(C_fe, C) < max(TOL, 1e-12 * kappa)


def test_some_random_mechanisms_have_passive_joints_and_several_arms():
    """The generator really exercises releases, springs and several arms."""
    kinds = set()
    for seed in range(30):
        mech = random_mechanism(seed)
        for arm in mech.arms:
            for jt in arm.joints:
                kinds.add("passive" if jt.passive else "rigid" if jt.rigid else "spring")
        kinds.add(f"arms{len(mech.arms)}")
    assert {"passive", "rigid", "spring", "arms1", "arms2", "arms3"} <= kinds


def test_cantilever_closed_form_and_fe():
    """One clamped beam: the 6x6 tip stiffness is the classical one (both sides)."""
    b = Beam(E, G, 1e-4, 2e-9, 5e-9, 3e-9, y_axis=(0, 0, 1))
    L = 0.5
    arm = Arm([(0, 0, 0), (L, 0, 0)], [Joint("R", (0, 0, 1), math.inf)] * 2, [b])
    mech = Mechanism([arm])
    C = mech.compliance()
    # principal y = base z, principal z = x cross y = -base y
    assert math.isclose(C[0, 0], L / (E * 1e-4), rel_tol=1e-12)
    # section y = base z, section z = x cross y = -base y
    assert math.isclose(C[2, 2], L**3 / (3 * E * 5e-9), rel_tol=1e-12)     # bends about section z: Iz
    assert math.isclose(C[1, 1], L**3 / (3 * E * 2e-9), rel_tol=1e-12)     # bends about section y: Iy
    assert math.isclose(C[3, 3], L / (G * 3e-9), rel_tol=1e-12)
    assert scaled_error(frame_compliance(mech), C) < TOL


def test_member_axes_follow_pynite():
    ax = member_axes(np.zeros(3), np.array([1.0, 0, 0]))
    np.testing.assert_allclose(ax[0], [1, 0, 0])
    np.testing.assert_allclose(np.abs(ax[1]), [0, 1, 0], atol=1e-12)


def test_frame_model_refuses_what_it_cannot_express():
    b = Beam.circular(E, G, 0.01)
    T = np.array([0.3, 0.0, 0.0])
    # a spring across the member
    arm = Arm([(0, 0, 0), T], [Joint("R", (0, 0, 1), 1e3), Joint("R", (0, 0, 1), math.inf)], [b])
    with pytest.raises(InvalidParameterError, match="joints\\[0\\]"):
        frame_stiffness(Mechanism([arm]))
    # an arm not ending at the reference point
    arm = Arm([(0, 0, 0), T], [Joint("R", (0, 0, 1), math.inf)] * 2, [b])
    with pytest.raises(InvalidParameterError, match="points\\[-1\\]"):
        frame_stiffness(Mechanism([arm], point=(0, 0, 0.1)))
    # a rigid link of non-zero length
    arm = Arm([(0, 0, 0), (0.1, 0, 0), T], [Joint("R", (0, 0, 1), math.inf)] * 3, [None, b])
    with pytest.raises(InvalidParameterError, match="links\\[0\\]"):
        frame_stiffness(Mechanism([arm]))
