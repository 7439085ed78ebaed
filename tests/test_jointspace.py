"""The joint-space method K = J^T K_q J (stiffkit.jointspace): vs the planar engine, errors."""
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from stiffkit import jointspace as js
from stiffkit.errors import InvalidParameterError, SingularStiffnessError
from stiffkit.papers import nagai_liu as nl
from stiffkit.papers import nagai_liu_redundant as nr
from stiffkit.planar import Arm, Beam, Mechanism


def _rel(A, B):
    A, B = np.asarray(A, float), np.asarray(B, float)
    return np.max(np.abs(A - B)) / np.max(np.abs(B))


def test_fig5_condition1_eq33_by_joint_space():
    # Nagai & Liu condition 1 / eq. (33): joints 11 and 21 active, the rest passive
    L = nl.symbolic_lengths()
    K = nl.symbolic_joints()
    mech = nl.fig5_mechanism(None, [K[0], 0, 0, K[3], 0, 0], L)
    Kj = js.stiffness(mech)
    assert Kj == sp.Matrix([[K[3] / L[2] ** 2, 0, 0], [0, K[0] / L[0] ** 2, 0], [0, 0, 0]])
    assert (Kj - mech.stiffness()).applyfunc(sp.cancel) == sp.zeros(3, 3)


def test_actuation_jacobian_shape_and_rows():
    m = nr.fig7_mechanism()
    J = js.actuation_jacobian(m)
    assert J.shape == (4, 3)
    assert js.actuators(m) == list(nr.ACTUATORS)
    # each row maps a plate twist to the joint rate: J S_i = rows of the identity
    for r, (i, j) in enumerate(js.actuators(m)):
        S = js.arm_twist_matrix(m.arms[i], m.point)
        e = np.zeros(3)
        e[j] = 1.0
        np.testing.assert_allclose(J[r] @ S, e, atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(x=st.floats(-0.03, 0.03), y=st.floats(-0.03, 0.03), phi=st.floats(-0.4, 0.4),
       k=st.lists(st.floats(1e3, 1e5), min_size=4, max_size=4))
def test_joint_space_equals_engine_numeric(x, y, phi, k):
    m = nr.fig7_mechanism_at((x, y), phi, joints=k)
    assert _rel(js.stiffness(m), m.stiffness()) < 1e-10


def test_offset_statics_internal_forces_only_when_redundant():
    m = nr.fig7_mechanism(joints=(1e4, 2e4, 3e4, 4e4))
    r = js.offset_statics(m, [1e-4, 0, 0, 0])
    assert np.max(np.abs(r["residual"])) < 1e-9
    J = js.actuation_jacobian(m)
    assert np.linalg.norm(r["torques"]) > 0.1          # self-stress exists
    np.testing.assert_allclose(J.T @ r["torques"], 0, atol=1e-9)
    # three actuators: no internal force, the plate just moves
    m3 = nr.fig7_mechanism(joints=(1e4, 2e4, 3e4, 0))
    r3 = js.offset_statics(m3, [1e-4, 0, 0])
    np.testing.assert_allclose(r3["torques"], 0, atol=1e-9)
    # an external load is carried: J^T tau = w
    rw = js.offset_statics(m, np.zeros(4), wrench=[1.0, 2.0, 0.1])
    np.testing.assert_allclose(rw["residual"], 0, atol=1e-9)


def test_errors_named():
    beam = Beam(2e11, 1e-4, 1e-9)
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[0\]"):
        js.stiffness(nr.fig7_mechanism(links=beam))
    np.testing.assert_allclose(js.stiffness(nr.fig7_mechanism(links=beam), ignore_links=True),
                               js.stiffness(nr.fig7_mechanism()))
    with pytest.raises(SingularStiffnessError, match=r"arms\[0\]\.joints\[0\].*rigid"):
        js.stiffness(nr.fig7_mechanism(joints=(math.inf, 1, 1, 1)))
    with pytest.raises(InvalidParameterError, match="no actuated joint"):
        js.stiffness(nr.fig7_mechanism(joints=(0, 0, 0, 0)))
    with pytest.raises(InvalidParameterError, match="Mechanism"):
        js.stiffness("not a mechanism")
    two = Arm([(0, 0), (1, 0)], [1.0, 0], [None])
    with pytest.raises(SingularStiffnessError, match="constrains the plate"):
        js.stiffness(Mechanism([two], (1, 0)))
    four = Arm([(0, 0), (1, 0), (1, 1), (0, 1)], [1.0, 1.0, 1.0, 0], [None] * 3)
    with pytest.raises(InvalidParameterError, match="4 joints"):
        js.stiffness(Mechanism([four], (0, 1)))
    # serial singularity: arm 1 stretched (theta12 = 0)
    with pytest.raises(SingularStiffnessError, match="serial singularity"):
        js.stiffness(nr.fig7_mechanism(0.0, 0.0))
    with pytest.raises(SingularStiffnessError, match="serial singularity"):
        js.stiffness(nr.fig7_mechanism(0, 0, lengths=sp.symbols("L1 L2 L_T", positive=True)))
    with pytest.raises(InvalidParameterError, match="offsets"):
        js.offset_statics(nr.fig7_mechanism(), [0.0, 0.0])
    with pytest.raises(InvalidParameterError, match="numeric"):
        js.offset_statics(nr.closed_form(flexible=False)["mechanism"], [0, 0, 0, 0])


def test_singular_pose_compliance_error_stiffness_returned():
    # non-redundant variant (K_J22 = 0): link 22 points at joint 13 -> type II singularity
    m = nr.fig7_mechanism(0, math.pi / 2, 0, -math.pi / 2, -math.pi / 2, joints=(2e4, 2e4, 2e4, 0))
    K = js.stiffness(m)
    assert K.shape == (3, 3) and np.linalg.matrix_rank(K, tol=1e-6 * np.max(K)) == 2
    with pytest.raises(SingularStiffnessError, match="parallel singularity"):
        js.compliance(m)
    # the redundant mechanism at the same pose is regular
    mr = nr.fig7_mechanism(0, math.pi / 2, 0, -math.pi / 2, -math.pi / 2)
    assert np.all(np.linalg.eigvalsh(js.compliance(mr)) > 0)
    # symbolic: determinant identically 0
    s = nr.SYMBOLS
    ms = nr.fig7_mechanism(0, sp.pi / 2, 0, -sp.pi / 2, -sp.pi / 2, lengths=(s["L1"], s["L2"], s["L_T"]),
                           joints=(s["K_J11"], s["K_J12"], s["K_J21"], 0))
    assert isinstance(js.stiffness(ms), sp.MatrixBase)
    with pytest.raises(SingularStiffnessError, match="parallel singularity"):
        js.compliance(ms)
