"""The conventions page (book/conventions.md), checked against the code.

Each test pins one rule of that page on a case whose answer is known in
closed form, so that a change of ordering or sign anywhere fails here.
"""
import math

import numpy as np
import pytest

E, A, I, L = 2.0e11, 1.0e-4, 1.0e-8, 0.5


def test_planar_order_is_x_y_theta_and_angles_counter_clockwise():
    from stiffkit.planar import Arm, Beam, Mechanism

    # a cantilever along +x, clamped at the origin, loaded at its tip
    arm = Arm(points=[(0.0, 0.0), (L, 0.0)], joints=[math.inf, math.inf], links=[Beam(E, A, I)])
    C = Mechanism([arm], point=(L, 0.0)).compliance()
    expected = np.array([
        [L / (E * A), 0.0, 0.0],                      # f_x stretches the beam: x only
        [0.0, L**3 / (3 * E * I), L**2 / (2 * E * I)],  # f_y bends it: +y and a counter-clockwise turn
        [0.0, L**2 / (2 * E * I), L / (E * I)],
    ])
    np.testing.assert_allclose(C, expected, rtol=1e-12, atol=1e-30)


def test_planar_reference_point_moves_moments():
    from stiffkit.planar import Arm, Beam, Mechanism

    # the same beam, stiffness referred to a point beyond the tip: f_y there adds a moment at the tip
    arm = Arm(points=[(0.0, 0.0), (L, 0.0)], joints=[math.inf, math.inf], links=[Beam(E, A, I)])
    d = 0.1
    C_far = Mechanism([arm], point=(L + d, 0.0)).compliance()
    assert C_far[1, 1] == pytest.approx(L**3 / (3 * E * I) + 2 * d * L**2 / (2 * E * I) + d**2 * L / (E * I), rel=1e-12)


def test_spatial_order_is_translation_then_rotation():
    from stiffkit.spatial import Arm, Beam, Joint, Mechanism

    G, J = 8.0e10, 2.0e-8
    Iy, Iz = 1.0e-8, 4.0e-8
    beam = Beam(E, G, A, Iy, Iz, J, y_axis=(0.0, 1.0, 0.0))
    rigid = [Joint("R", (0.0, 0.0, 1.0), math.inf), Joint("R", (0.0, 0.0, 1.0), math.inf)]
    arm = Arm([(0.0, 0.0, 0.0), (L, 0.0, 0.0)], rigid, [beam])
    C = Mechanism([arm], point=(L, 0.0, 0.0)).compliance()
    assert C[0, 0] == pytest.approx(L / (E * A), rel=1e-12)                 # f_x -> x
    assert C[1, 1] == pytest.approx(L**3 / (3 * E * Iz), rel=1e-12)         # f_y bends about z
    assert C[2, 2] == pytest.approx(L**3 / (3 * E * Iy), rel=1e-12)         # f_z bends about y
    assert C[3, 3] == pytest.approx(L / (G * J), rel=1e-12)                 # m_x twists
    assert C[1, 5] == pytest.approx(+L**2 / (2 * E * Iz), rel=1e-12)        # f_y -> +theta_z (right hand)
    assert C[2, 4] == pytest.approx(-L**2 / (2 * E * Iy), rel=1e-12)        # f_z -> -theta_y
    np.testing.assert_allclose(C, C.T, rtol=0, atol=1e-12 * np.abs(C).max())


def test_planar_embeds_in_spatial_rows_x_y_theta_z():
    from stiffkit import planar, spatial

    p_arm = planar.Arm([(0.0, 0.0), (L, 0.0)], [math.inf, math.inf], [planar.Beam(E, A, I)])
    K_planar = planar.Mechanism([p_arm], point=(L, 0.0)).compliance()
    beam = spatial.Beam(E, 8.0e10, A, I, I, 2 * I)
    s_arm = spatial.Arm([(0.0, 0.0, 0.0), (L, 0.0, 0.0)],
                        [spatial.Joint("R", (0, 0, 1), math.inf)] * 2, [beam])
    C = spatial.Mechanism([s_arm], point=(L, 0.0, 0.0)).compliance()
    rows = [0, 1, 5]
    np.testing.assert_allclose(C[np.ix_(rows, rows)], K_planar, rtol=1e-12, atol=1e-30)


def test_screw_transfer_moves_the_moment_by_q_cross_f():
    from stiffkit.screws import transfer

    rng = np.random.default_rng(0)
    M = rng.normal(size=(6, 6))
    K = M @ M.T + 6 * np.eye(6)
    q = np.array([0.1, -0.2, 0.3])
    Kq = transfer(K, q)
    # a twist at the new point O' = O + q, expressed at O, must meet the same wrench
    t_new = rng.normal(size=6)
    t_old = np.concatenate([t_new[:3] - np.cross(t_new[3:], q), t_new[3:]])
    w_old = K @ t_old
    w_new = np.concatenate([w_old[:3], w_old[3:] - np.cross(q, w_old[:3])])
    np.testing.assert_allclose(Kq @ t_new, w_new, rtol=1e-12, atol=1e-12)


def test_puu_constraints_act_on_rotation_only():
    from stiffkit.puu import PUU3

    m = PUU3()
    J = m.jacobian(m.home())
    # rows 4-6 are the constraint couples (0, r_i): they meet only the rotational half of a twist
    np.testing.assert_array_equal(J[3:, :3], 0.0)
    K = m.stiffness(m.home())
    assert K.shape == (6, 6)
    # translational block in N/m is much larger than 1 (leg axial stiffness, about 1e7-1e8 N/m)
    assert np.all(np.linalg.eigvalsh(K[:3, :3]) > 1e6)
