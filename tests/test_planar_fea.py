"""The planar engine against the independent PyNite frame model (stiffkit.fea.frame)."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from stiffkit.errors import SingularStiffnessError
from stiffkit.fea.frame import FrameModel, frame_compliance, frame_stiffness, scaled_error
from stiffkit.papers import nagai_liu as nl
from stiffkit.planar import Arm, Beam, Mechanism

pytest.importorskip("Pynite")

TOL = 1e-9  # max entry error / max entry (scaled_error)


def unit_consistent_error(K_fe, K, mech):
    """Error of a stiffness in consistent units, relative to its largest entry.

    Entries are made N/m by ``D K D`` with ``D = diag(1, 1, 1/s)``, ``s`` the
    mechanism size (m).  When the engine's stiffness is zero (every arm free:
    below ``1e-9 max(E A / L)``, while a non-zero stiffness of these mechanisms
    is at least ~1e3 N/m) the reference is ``max(E A / L)`` instead, so the
    frame model's round-off (~1e-15 of it) is what is measured.
    """
    s = mech.size()
    D = np.diag([1.0, 1.0, 1.0 / s])
    A, B = D @ K_fe @ D, D @ K @ D
    axial = max(float(b.E * b.A / L) for a in mech.arms for b, L in zip(a.links, a.lengths)
                if b is not None)
    ref = np.max(np.abs(B))
    if ref < 1e-9 * axial:
        ref = axial
    return float(np.max(np.abs(A - B)) / ref)


@pytest.mark.parametrize("case", nl.CASES)
def test_paper_cases_match_frame_model(case):
    m = nl.case_mechanism(case)
    assert scaled_error(frame_compliance(m), m.compliance()) < TOL


def test_fig5_with_passive_joints_matches_frame_model():
    m = nl.fig5_mechanism(nl.section("I"), [2e4, 0, 0, 3e4, 0, 0])
    K = m.stiffness()
    assert scaled_error(frame_stiffness(m), K) < TOL
    assert abs(K[2, 2]) < 1e-9 * np.max(np.abs(K))      # free rotation at P
    with pytest.raises(SingularStiffnessError):
        frame_compliance(m)
    with pytest.raises(SingularStiffnessError):
        m.compliance()


def test_rigid_links_and_offset_plate_match_frame_model():
    b = nl.section("II")
    arm1 = Arm([(0, 0), (0.1, 0.0), (0.12, 0.1)], [1e4, math.inf, 5e3], [b, None])
    arm2 = Arm([(0.3, 0.0), (0.25, 0.1), (0.16, 0.11)], [2e4, 0, 3e3], [None, b])
    arm3 = Arm([(0.1, 0.3), (0.14, 0.13)], [0, math.inf], [b])
    m = Mechanism([arm1, arm2, arm3], point=(0.14, 0.12))
    assert scaled_error(frame_stiffness(m), m.stiffness()) < TOL
    assert scaled_error(frame_compliance(m), m.compliance()) < TOL


@st.composite
def mechanisms(draw):
    n_arms = draw(st.integers(2, 3))
    P = np.array([0.0, 0.0])
    arms = []
    for i in range(n_arms):
        m = draw(st.integers(2, 4))
        ang0 = 2 * math.pi * i / n_arms + draw(st.floats(-0.5, 0.5))
        end = P + draw(st.floats(0.0, 0.03)) * np.array([math.cos(ang0 + 1), math.sin(ang0 + 1)])
        pts = [end]
        for _ in range(m - 1):  # walk from the plate to the base
            ang = ang0 + draw(st.floats(-1.2, 1.2))
            L = draw(st.floats(0.05, 0.2))
            pts.append(pts[-1] + L * np.array([math.cos(ang), math.sin(ang)]))
        pts = [tuple(p) for p in reversed(pts)]
        kinds = draw(st.lists(st.sampled_from(["finite", "passive", "rigid"]), min_size=m, max_size=m))
        joints = []
        for kind in kinds:
            if kind == "finite":
                joints.append(draw(st.floats(1e3, 1e6)))
            else:
                joints.append(0.0 if kind == "passive" else math.inf)
        links = [Beam.rectangular(2e11, draw(st.floats(0.004, 0.02)), draw(st.floats(0.004, 0.02)))
                 for _ in range(m - 1)]
        arms.append(Arm(pts, joints, links))
    return Mechanism(arms, point=tuple(P))


def _well_posed(mech):
    """Reject near-degenerate passive-joint layouts (both models are then ill-conditioned)."""
    for arm in mech.arms:
        _, dirs = arm.finite_compliance(mech.point)
        if 0 < len(dirs) <= 3:
            U = np.column_stack([d / np.linalg.norm(d) for d in dirs])
            s = np.linalg.svd(U, compute_uv=False)
            if s[-1] < 1e-2:
                return False
    return True


@settings(max_examples=50, derandomize=True, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(mechanisms())
def test_engine_equals_frame_model(mech):
    assume(_well_posed(mech))
    K = mech.stiffness()
    K_fe = FrameModel(mech).stiffness()
    assert unit_consistent_error(K_fe, K, mech) < TOL
