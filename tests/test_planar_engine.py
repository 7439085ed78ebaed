"""Each step of the planar engine (Nagai & Liu §III-B to §III-D)."""
import math

import numpy as np
import pytest
import sympy as sp

from stiffkit.planar import (Arm, Beam, Mechanism, element_compliance, joint_compliance,
                             link_compliance, module_compliance, transfer_matrix)
from stiffkit.planar.element import rotation

E, h, w = 2e11, 0.016, 0.012


def test_beam_rectangular_section():
    b = Beam.rectangular(E, h, w)
    assert b.A == pytest.approx(h * w)
    assert b.I == pytest.approx(w * h**3 / 12)
    assert (b.height, b.width) == (h, w)
    plain = Beam(E, 1e-4, 1e-9)
    assert plain.height is None and plain.width is None


def test_link_compliance_is_the_cantilever_tip_compliance():
    b = Beam(E, 2e-4, 3e-9)
    L = 0.1
    C = link_compliance(b, L)
    expected = np.array([[L / (E * 2e-4), 0, 0],
                         [0, L**3 / (3 * E * 3e-9), L**2 / (2 * E * 3e-9)],
                         [0, L**2 / (2 * E * 3e-9), L / (E * 3e-9)]])
    np.testing.assert_allclose(C, expected, rtol=1e-14)
    assert C.dtype == float
    np.testing.assert_array_equal(link_compliance(None, L), np.zeros((3, 3)))


def test_joint_compliance():
    np.testing.assert_array_equal(joint_compliance(4.0), np.diag([0, 0, 0.25]))
    np.testing.assert_array_equal(joint_compliance(math.inf), np.zeros((3, 3)))
    k = sp.Symbol("k", positive=True)
    assert joint_compliance(k) == sp.diag(0, 0, 1 / k)


def test_element_compliance_eq11_rotation():
    """eq. (11): the link compliance seen from a frame turned by +90 degrees."""
    CL = link_compliance(Beam(E, 2e-4, 3e-9), 0.1)
    R = rotation(0.0, 1.0)          # ^{i(j-1)}R_ij for Sigma_ij turned by +90 deg
    C = element_compliance(joint_compliance(10.0), CL, R)
    a, b, c, d = CL[0, 0], CL[1, 1], CL[1, 2], CL[2, 2]
    np.testing.assert_allclose(C, [[b, 0, c], [0, a, 0], [c, 0, d + 0.1]], rtol=1e-14)


def test_transfer_matrix_is_the_papers_form():
    """eq. (27): G = [[BR, BR [^ijP_T x]^T], [0, 1]] with [a x] = [-a_y, a_x]."""
    phi = 0.7
    c, s = math.cos(phi), math.sin(phi)
    d = np.array([0.3, -0.2])                 # O_T - O_ij in base axes
    BR = np.array([[c, -s], [s, c]])
    P = BR.T @ d                              # ^ij P_T
    col = BR @ np.array([-P[1], P[0]])
    G_paper = np.block([[BR, col[:, None]], [np.zeros((1, 2)), np.ones((1, 1))]])
    np.testing.assert_allclose(transfer_matrix(c, s, d), G_paper, atol=1e-15)


def test_module_compliance_of_a_joint_is_rank_one():
    G = transfer_matrix(1.0, 0.0, (0.1, 0.12))
    M = module_compliance(joint_compliance(2.0), G)
    u = np.array([-0.12, 0.1, 1.0])
    np.testing.assert_allclose(M, np.outer(u, u) / 2.0, atol=1e-16)


def test_cantilever_arm_compliance_at_its_tip_and_beyond():
    b = Beam(E, 2e-4, 3e-9)
    L = 0.1
    arm = Arm([(0, 0), (0, L)], [math.inf, math.inf], [b])     # a vertical cantilever
    C = Mechanism([arm]).compliance()
    # beam along +y: its own frame is turned by +90 deg; (y axial, x bending, coupling -c)
    CL = link_compliance(b, L)
    a, bb, c, d = CL[0, 0], CL[1, 1], CL[1, 2], CL[2, 2]
    np.testing.assert_allclose(C, [[bb, 0, -c], [0, a, 0], [-c, 0, d]], rtol=1e-12)
    # about a point e above the tip: rigid offset, x deflection gains -e*theta terms
    e = 0.05
    C2 = Mechanism([arm], point=(0, L + e)).compliance()
    A = np.array([[1, 0, -e], [0, 1, 0], [0, 0, 1]])
    np.testing.assert_allclose(C2, A @ C @ A.T, rtol=1e-12)


def test_arm_compliance_is_sum_of_modules_eq20():
    b = Beam.rectangular(E, h, w)
    arm = Arm([(0, 0), (0.1, 0.02), (0.15, 0.12)], [1e4, 2e4, 3e4], [b, b])
    P = (0.15, 0.12)
    total = sum(arm.module_compliance(j, P) for j in range(3))
    np.testing.assert_allclose(arm.compliance(P), total)
    np.testing.assert_allclose(np.linalg.inv(arm.compliance(P)), arm.stiffness(P), rtol=1e-10)


def test_frames_are_denavit_hartenberg():
    arm = Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [1, 1, 1], [None, None])
    (o0, cs0), (o1, cs1), (o2, cs2) = arm.frames()
    assert cs0 == (1.0, 0.0) and cs1 == (0.0, 1.0) and cs2 == (1.0, 0.0)   # x along outgoing link
    np.testing.assert_allclose(arm.relative_rotation(1), rotation(0.0, 1.0), atol=1e-16)


def test_numeric_and_symbolic_share_one_path():
    L1, L2, k1, k2, k3, EI = sp.symbols("L1 L2 k1 k2 k3 EI", positive=True)
    EA = sp.Symbol("EA", positive=True)
    beam_s = Beam(1, EA, EI)
    arm_s = Arm([(0, 0), (L1, 0), (L1, L2)], [k1, k2, k3], [beam_s, beam_s])
    arm2_s = Arm([(L1 + L2, L2 - L1), (L1 + L2, L2), (L1, L2)], [k1, 0, k3], [beam_s, None])
    ms = Mechanism([arm_s, arm2_s])
    Ks = ms.stiffness()
    assert isinstance(Ks, sp.MatrixBase)
    vals = {L1: 0.1, L2: 0.12, k1: 1e4, k2: 2e4, k3: 3e4, EI: 800.0, EA: 4e7}
    beam_n = Beam(1, 4e7, 800.0)
    mn = Mechanism([Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [1e4, 2e4, 3e4], [beam_n, beam_n]),
                    Arm([(0.22, 0.02), (0.22, 0.12), (0.1, 0.12)], [1e4, 0, 3e4], [beam_n, None])])
    Kn = mn.stiffness()
    assert isinstance(Kn, np.ndarray) and Kn.dtype == float
    np.testing.assert_allclose(np.array(Ks.subs(vals), dtype=float), Kn, rtol=1e-10)


def test_passive_by_projection_equals_papers_substitution():
    L1, L2, k1, k2 = sp.symbols("L1 L2 k1 k2", positive=True)
    b = Beam(*sp.symbols("E A I", positive=True))
    arm1 = Arm([(0, 0), (L1, 0), (L1, L2)], [k1, 0, 0], [b, None])
    arm2 = Arm([(L1 + L2, L2 - L1), (L1 + L2, L2), (L1, L2)], [k2, 0, 0], [None, None])
    m = Mechanism([arm1, arm2])
    diff = (m.stiffness() - m.stiffness_by_substitution()).applyfunc(sp.cancel)
    assert diff == sp.zeros(3, 3)
    assert set(m.passive_symbols()) == {sp.Symbol(f"K_J{a}", positive=True)
                                        for a in ("12", "13", "22", "23")}


def test_stiffness_star_contains_passive_symbols():
    m = Mechanism([Arm([(0, 0), (1, 0)], [5.0, 0], [Beam(1.0, 1.0, 1.0)])])
    Kstar = m.stiffness_star()
    assert Kstar.free_symbols == {sp.Symbol("K_J12", positive=True)}


def test_sympy_oo_rigid_joint_keeps_numeric_output():
    b = Beam.rectangular(E, h, w)
    m1 = Mechanism([Arm([(0, 0), (0.1, 0)], [sp.oo, sp.oo], [b])])
    m2 = Mechanism([Arm([(0, 0), (0.1, 0)], [math.inf, math.inf], [b])])
    assert isinstance(m1.stiffness(), np.ndarray)
    np.testing.assert_array_equal(m1.stiffness(), m2.stiffness())


def test_translational_compliance_with_free_rotation():
    b = Beam.rectangular(E, h, w)
    arm1 = Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [2e4, 0, 0], [b, b])
    arm2 = Arm([(0.22, 0.02), (0.22, 0.12), (0.1, 0.12)], [3e4, 0, 0], [b, b])
    m = Mechanism([arm1, arm2])
    K = m.stiffness()
    np.testing.assert_allclose(m.translational_compliance(), np.linalg.inv(K[:2, :2]), rtol=1e-12)
    m_rigid = Mechanism([Arm(a.points, [math.inf] * 3, a.links) for a in (arm1, arm2)])
    np.testing.assert_allclose(m_rigid.translational_compliance(), m_rigid.compliance()[:2, :2],
                               rtol=1e-10)


def test_mechanism_link_compliance_accessor():
    b = Beam.rectangular(E, h, w)
    m = Mechanism([Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [1e4, 0, 0], [b, None])])
    np.testing.assert_allclose(m.link_compliance(0, 0), link_compliance(b, 0.1))
    np.testing.assert_array_equal(m.link_compliance(0, 1), np.zeros((3, 3)))
