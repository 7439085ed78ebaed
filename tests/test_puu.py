"""Tests of stiffkit.puu, the 3-PUU machine of Li & Xu (2008)."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stiffkit.errors import (InvalidParameterError, ShapeError, SingularStiffnessError,
                             UnreachableError)
from stiffkit.papers.li_xu_puu import (EIG29_PRINTED, EQ30_PRINTED, EQ32_PRINTED, K0_PRINTED,
                                       K0_SCALE, Z_HOME_PRINTED)
from stiffkit.puu import HAVE_NUMBA, PUU3

M = PUU3()
DELTA = np.block([[np.zeros((3, 3)), np.eye(3)], [np.eye(3), np.zeros((3, 3))]])


def cube(step=0.01):
    return M.usable_cube(0.1, step).reshape(-1, 3)


def rot(axis, ang):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    Kx = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(ang) * Kx + (1 - math.cos(ang)) * Kx @ Kx


def ik_rotated(m, p, R):
    """Eq. (1) for a platform rotated by R about P (independent re-implementation)."""
    d = np.empty(3)
    for i in range(3):
        e = p + R @ m.b_vec[i] - m.a_vec[i]
        he = m.h[i] @ e
        d[i] = he - math.sqrt(he * he - e @ e + m.l ** 2)
    return d


# ---------------------------------------------------------------- eq. (22)
def test_home_pose():
    h = M.home()
    np.testing.assert_allclose(h, [0, 0, -math.sqrt(0.3 ** 2 - 0.2 ** 2)], atol=1e-15)
    assert round(h[2], 3) == Z_HOME_PRINTED
    np.testing.assert_allclose(M.ik(h), 0, atol=1e-15)


def test_k0_matches_eq22_to_printed_digits():
    K0 = M.stiffness(M.home()) / K0_SCALE
    # four decimals printed: half a unit of the last digit
    np.testing.assert_allclose(K0, K0_PRINTED, rtol=0, atol=0.5e-4)
    # K66 carries one significant digit in eq. (22); eq. (30) prints it to five
    np.testing.assert_allclose(K0[5, 5] * K0_SCALE, EQ30_PRINTED[5], rtol=0, atol=0.05)
    # eq. (30): K0 Delta e3 = K66 e6
    np.testing.assert_allclose(M.stiffness(M.home()) @ DELTA @ np.eye(6)[2], EQ30_PRINTED, atol=0.05)
    # eq. (32): Delta K0^-1 e3 = e6 / K33
    np.testing.assert_allclose(DELTA @ np.linalg.solve(M.stiffness(M.home()), np.eye(6)[2]),
                               EQ32_PRINTED, rtol=0, atol=0.00005e-8)


def test_eigenstiffnesses_eq29_select_normal_ujoint():
    lam = np.sort(np.linalg.eigvals(M.stiffness(M.home()) @ DELTA).real)
    np.testing.assert_allclose(lam, np.sort(EIG29_PRINTED), rtol=0, atol=0.00005e5)
    mt = PUU3(ujoint="tangential")
    lam_t = np.sort(np.linalg.eigvals(mt.stiffness(mt.home()) @ DELTA).real)
    assert np.abs(lam_t - np.sort(EIG29_PRINTED)).max() > 1e4


def test_open_choices_are_discriminated():
    # tangential first U-joint axis: K66 = 1404.3, not eq. (30)'s 1265.8
    mt = PUU3(ujoint="tangential")
    assert abs(mt.stiffness(mt.home())[5, 5] - EQ30_PRINTED[5]) > 100
    # homogenised Jacobian of eq. (9): K15 = -1.0162e8, K44 = 1.1361e8 -- not eq. (22)
    Kh = M.stiffness(M.home(), homogenize=True) / K0_SCALE
    assert abs(Kh[0, 4] - K0_PRINTED[0, 4]) > 5
    assert abs(Kh[3, 3] - K0_PRINTED[3, 3]) > 5


# ---------------------------------------------------------------- kinematics
def test_fk_inverts_ik():
    rng = np.random.default_rng(0)
    P = M.home() + rng.uniform(-0.05, 0.05, (200, 3))
    np.testing.assert_allclose(M.fk(M.ik(P)), P, atol=1e-12)
    d = rng.uniform(-0.05, 0.05, (50, 3))
    np.testing.assert_allclose(M.ik(M.fk(d), limits=False), d, atol=1e-12)


def test_batch_shapes_and_nan_out_of_reach():
    P = np.zeros((2, 4, 3)) + M.home()
    P[1, 2] = [0, 0, 5.0]
    d = M.ik(P)
    assert d.shape == (2, 4, 3)
    assert np.isnan(d[1, 2]).all() and not np.isnan(d[0]).any()
    assert M.stiffness(P).shape == (2, 4, 6, 6)
    assert np.isnan(M.stiffness(P)[1, 2]).all()
    E = M.eigen_extremes(P)
    assert E.shape == (2, 4, 2) and np.isnan(E[1, 2]).all()
    assert M.jacobian(P).shape == (2, 4, 6, 6)


def test_joint_limits_stroke_and_cone():
    h = M.home()
    # straight down: all three sliders move together; the stroke ends first
    P = h + np.array([[0, 0, -dz] for dz in np.linspace(0, 0.2, 401)])
    d = M.ik(P, limits=False)
    inside = M.within_limits(P)
    np.testing.assert_array_equal(inside, (np.abs(d) <= M.stroke).all(-1) &
                                  (M.cone_angles(P) <= M.cone).all(-1))
    assert inside[0] and not inside[-1]
    assert np.all(M.cone_angles(h) < 1e-7)


def test_ja_translation_columns_are_ik_rates():
    rng = np.random.default_rng(1)
    eps = 1e-6
    for p in M.home() + rng.uniform(-0.05, 0.05, (10, 3)):
        J = M.jacobian(p)
        fd = np.column_stack([(M.ik(p + eps * e) - M.ik(p - eps * e)) / (2 * eps) for e in np.eye(3)])
        np.testing.assert_allclose(J[:3, :3], fd, rtol=1e-7, atol=1e-8)
        # the whole J maps a pure translation to (d_dot, 0)
        v = rng.standard_normal(3)
        qd = J @ np.r_[v, 0, 0, 0]
        np.testing.assert_allclose(qd[:3], fd @ v, rtol=1e-7, atol=1e-8)
        np.testing.assert_allclose(qd[3:], 0, atol=1e-15)


def test_ja_rotation_columns_are_ik_rates_of_a_rotated_platform():
    rng = np.random.default_rng(2)
    eps = 1e-6
    for p in M.home() + rng.uniform(-0.05, 0.05, (10, 3)):
        J = M.jacobian(p)
        fd = np.column_stack([(ik_rotated(M, p, rot(e, eps)) - ik_rotated(M, p, rot(e, -eps))) / (2 * eps)
                              for e in np.eye(3)])
        np.testing.assert_allclose(J[:3, 3:], fd, rtol=1e-6, atol=1e-8)


def test_every_row_is_reciprocal_to_the_limb_joint_twists():
    """Joint twists by finite differences of the limb motion; J rows are wrenches."""
    rng = np.random.default_rng(3)
    eps = 1e-6
    for p in M.home() + rng.uniform(-0.05, 0.05, (5, 3)):
        J = M.jacobian(p)
        L = M.legs(p)
        for i in range(3):
            c, B, k = L["C"][i], L["B"][i], L["k"][i]
            s2 = M.s2[i]
            s3 = np.cross(s2, k)
            s3 /= np.linalg.norm(s3)
            twists = [np.r_[M.h[i], 0, 0, 0]]       # prismatic: P moves along h
            for axis, point in ((s2, c), (s3, c), (s3, B), (s2, B)):
                R = rot(axis, eps)
                v = (point + R @ (p - point) - p) / eps   # velocity of P
                twists.append(np.r_[v, axis])
            for j, T in enumerate(twists):
                wa = J[i]            # actuation wrench row (force, moment) scaled by 1/k.h
                wc = J[3 + i]        # constraint couple (0, r)
                expected = 1.0 if j == 0 else 0.0
                assert abs(wa[:3] @ T[:3] + wa[3:] @ T[3:] - expected) < 1e-5
                assert abs(wc[:3] @ T[:3] + wc[3:] @ T[3:]) < 1e-5


def test_jc_rows_are_unit_couples_perpendicular_to_ujoint_axes():
    P = cube(0.025)
    J = M.jacobian(P)
    np.testing.assert_allclose(J[:, 3:, :3], 0)
    np.testing.assert_allclose(np.linalg.norm(J[:, 3:, 3:], axis=-1), 1, atol=1e-12)
    np.testing.assert_allclose(np.einsum("nij,ij->ni", J[:, 3:, 3:], M.s2), 0, atol=1e-12)


# ---------------------------------------------------------------- stiffness
def test_stiffness_symmetric_psd_rank6_in_usable_cube():
    P = cube(0.01)
    K = M.stiffness(P)
    assert np.isfinite(K).all()
    np.testing.assert_allclose(K, np.swapaxes(K, -1, -2), rtol=0, atol=1e-6)
    w = np.linalg.eigvalsh(K)
    assert (w > 0).all()
    assert np.all(w[:, -1] / w[:, 0] < 1e7)          # numerically rank 6
    assert np.all(np.linalg.matrix_rank(K[::50]) == 6)


def test_stiffness_equals_jt_chi_j():
    p = M.home() + [0.02, -0.01, 0.03]
    J = M.jacobian(p)
    chi = M.joint_stiffness(p)
    np.testing.assert_allclose(M.stiffness(p), J.T @ np.diag(chi) @ J, rtol=1e-12)
    # eqs. (13)-(17)
    L = M.legs(p)
    kh = np.einsum("ij,ij->i", L["k"], M.h)
    C_drive = 0.25 * 0.020 * 0.003 / (2 * 1.45e6)
    np.testing.assert_allclose(chi[:3], 1 / (kh * C_drive + 0.3 / (2.01e-4 * 2.03e11)), rtol=1e-12)
    kr = np.einsum("ij,ij->i", L["k"], L["r"])
    np.testing.assert_allclose(chi[3:], 7.85e10 * 3.22e-9 / (0.3 * kr), rtol=1e-12)


def test_homogenization_invariants():
    P = cube(0.02)
    K = M.stiffness(P)
    Kh = M.stiffness(P, homogenize=True)
    # the translational block and the constraint part are untouched by eq. (9)
    np.testing.assert_allclose(Kh[:, :3, :3], K[:, :3, :3], rtol=1e-13)
    J = M.jacobian(P)
    chi = M.joint_stiffness(P)
    Kc = np.einsum("nki,nk,nkj->nij", J[:, 3:], chi[:, 3:], J[:, 3:])
    W = np.diag([1, 1, 1, 1 / M.b, 1 / M.b, 1 / M.b])
    np.testing.assert_allclose(Kh - Kc, W @ (K - Kc) @ W, rtol=1e-12, atol=1e-6)
    # the coupling block scales with 1/b exactly, the actuator rotational part with 1/b^2
    np.testing.assert_allclose(Kh[:, :3, 3:], K[:, :3, 3:] / M.b, rtol=1e-12,
                               atol=1e-12 * np.abs(Kh[:, :3, 3:]).max())
    # det J_h = det J (J_a W only rescales the columns of a block that multiplies
    # the rotational part of the block-triangular J), so det K_h = det K
    np.testing.assert_allclose(np.linalg.det(Kh), np.linalg.det(K), rtol=1e-6)
    # J_c rows are dimensionless and unchanged
    np.testing.assert_allclose(M.jacobian(P, True)[:, 3:], M.jacobian(P)[:, 3:])
    # the compliant translation under a pure force is NOT invariant: eq. (9) is not a
    # change of units of the twist (that would also scale the J_c block)
    w = np.r_[20.0, 0, 0, 0, 0, 0]
    dx = np.linalg.solve(K[0], w)[0]
    dxh = np.linalg.solve(Kh[0], w)[0]
    assert abs(dxh / dx - 1) > 1.0


def test_unit_change_invariance_of_the_physical_K():
    """All lengths in mm (and moduli in N/mm^2): K transforms as a change of units."""
    mm = PUU3(a=300, b=100, l=300, d_s=20, lead=3, E=2.03e5, G=7.85e4, A=201, I_p=3.22e3,
              stroke=100, K_alpha=1.45e9)
    p = M.home() + [0.01, 0.02, -0.01]
    K = M.stiffness(p)
    Kmm = mm.stiffness(p * 1000)
    S = np.diag([1e3, 1e3, 1e3, 1, 1, 1])      # twist in mm, rad; wrench in N, N mm
    T = np.diag([1, 1, 1, 1e3, 1e3, 1e3])
    np.testing.assert_allclose(T @ K @ np.linalg.inv(S), Kmm, rtol=1e-9, atol=1e-9 * np.abs(Kmm).max())


# ---------------------------------------------------------------- fast eigen path
def test_eigen_extremes_equal_eigvalsh():
    P = M.usable_cube(0.1, 0.005).reshape(-1, 3)
    E = M.eigen_extremes(P)
    w = np.linalg.eigvalsh(M.stiffness(P))
    np.testing.assert_allclose(E[:, 0], w[:, 0], rtol=1e-9)
    np.testing.assert_allclose(E[:, 1], w[:, -1], rtol=1e-9)


def test_eigen_extremes_homogenized():
    """The homogenised K has condition numbers up to ~1e8: no double-precision solver,
    numpy's included, resolves its lambda_min to 1e-9 relative; both must agree to a
    few eps * lambda_max (the backward-error bound) and to 1e-12 on lambda_max."""
    P = M.usable_cube(0.1, 0.005).reshape(-1, 3)
    E = M.eigen_extremes(P, homogenize=True)
    w = np.linalg.eigvalsh(M.stiffness(P, homogenize=True))
    np.testing.assert_allclose(E[:, 1], w[:, -1], rtol=1e-12)
    assert np.all(np.abs(E[:, 0] - w[:, 0]) < 50 * np.finfo(float).eps * w[:, -1])


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.floats(-0.12, 0.12), st.floats(-0.12, 0.12), st.floats(-0.15, 0.15),
       st.floats(math.radians(15), math.radians(75)), st.floats(-0.5, 0.5))
def test_eigen_extremes_property(x, y, z, alpha, theta):
    m = PUU3(alpha=alpha, theta=theta)
    p = m.home() + [x, y, z]
    E = m.eigen_extremes(p[None])[0]
    if not m.within_limits(p):
        assert np.isnan(E).all()
        return
    w = np.linalg.eigvalsh(m.stiffness(p))
    # 1e-9 relative, except where eigvalsh itself cannot resolve lambda_min that well:
    # its error is ~eps * lambda_max (condition numbers reach 1e7 at the workspace edge)
    np.testing.assert_allclose(E[1], w[-1], rtol=1e-12)
    assert abs(E[0] - w[0]) <= max(1e-9 * w[0], 50 * np.finfo(float).eps * w[-1])


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_numba_and_numpy_backends_agree():
    P = cube(0.01)
    np.testing.assert_allclose(M.eigen_extremes(P, backend="numba"),
                               M.eigen_extremes(P, backend="numpy"), rtol=1e-9)


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_fast_path_falls_back_at_a_singular_pose():
    # legs coplanar (limits off): G is singular, the secular solver declines, QL answers
    P = np.array([[0.0, 0.0, 0.1], M.home()])
    E = M.eigen_extremes(P, limits=False)
    w = np.linalg.eigvalsh(M.stiffness(P, limits=False))
    np.testing.assert_allclose(E[:, 1], w[:, -1], rtol=1e-12)
    assert np.all(np.abs(E[:, 0] - w[:, 0]) < 50 * np.finfo(float).eps * w[:, -1])
    assert E[0, 0] < 1e-6 * E[0, 1]


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_fast_path_matches_high_precision():
    mp = pytest.importorskip("mpmath")
    mp.mp.dps = 40
    m = PUU3(alpha=math.radians(80))        # ill-conditioned: eigvalsh is off by ~1e-8 here
    P = m.usable_cube(0.1, 0.05).reshape(-1, 3)
    P = P[m.within_limits(P)]
    assert len(P) > 10
    E = m.eigen_extremes(P)
    for p, e in zip(P, E):
        # K = J^T chi J in 40 digits from the double J and chi (forming K in double
        # would already move lambda_min by ~eps * lambda_max)
        J = mp.matrix(m.jacobian(p).tolist())
        chi = mp.diag(m.joint_stiffness(p).tolist())
        ev = sorted(mp.eigsy(J.T * chi * J)[0])
        assert abs(e[0] - float(ev[0])) <= 1e-12 * float(ev[0])
        assert abs(e[1] - float(ev[-1])) <= 1e-12 * float(ev[-1])


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("name, value", [
    ("a", -0.3), ("a", 0.0), ("b", 0.0), ("b", -0.1), ("l", 0.0), ("l", -1.0),
    ("K_alpha", 0.0), ("K_alpha", -1.0), ("E", 0.0), ("E", -2e11), ("G", -1.0),
    ("A", 0.0), ("I_p", -1e-9), ("mu_c", 0.0), ("d_s", -0.02), ("lead", 0.0),
    ("stroke", 0.0), ("cone", 0.0), ("cone", -0.1),
    ("alpha", 0.0), ("alpha", math.pi / 2), ("alpha", -0.1), ("alpha", 2.0),
    ("alpha", float("nan")), ("l", 0.15), ("ujoint", "radial"),
])
def test_bad_parameters_name_the_parameter(name, value):
    with pytest.raises(InvalidParameterError) as exc:
        PUU3(**{name: value})
    assert str(exc.value).startswith(f"{name} = ")


@pytest.mark.parametrize("p", [np.zeros(2), np.zeros((4, 2)), np.zeros(4), [[1, 2, 3, 4]]])
def test_wrong_pose_shape(p):
    for f in (M.ik, M.stiffness, M.jacobian, M.eigen_extremes):
        with pytest.raises(ShapeError) as exc:
            f(p)
        assert str(exc.value).startswith("p = ")


def test_nan_pose_rejected():
    with pytest.raises(InvalidParameterError, match="^p = "):
        M.ik([0, np.nan, -0.2])


@pytest.mark.parametrize("p, why", [([0, 0, 1.0], "no real root"), ([0, 0, -0.35], "stroke"),
                                    ([0.12, 0, -0.2236], "cone")])
def test_single_unreachable_pose_raises(p, why):
    for f in (M.ik, M.stiffness, M.jacobian, M.eigen_extremes):
        with pytest.raises(UnreachableError) as exc:
            f(p)
        assert str(exc.value).startswith("p = ") and why in str(exc.value)


def test_singular_pose_raises():
    # legs horizontal (z = +0.1 m, outside the stroke, so limits off): k_i coplanar
    p = [0.0, 0.0, 0.1]
    with pytest.raises(SingularStiffnessError) as exc:
        M.stiffness(p, limits=False)
    assert "at p" in str(exc.value) and "singular" in str(exc.value)
    with pytest.raises(SingularStiffnessError):
        M.jacobian(p, limits=False)
    with pytest.raises(SingularStiffnessError):
        M.eigen_extremes(p, limits=False)


def test_bad_backend_and_wrench():
    with pytest.raises(InvalidParameterError, match="^backend = "):
        M.eigen_extremes(M.home(), backend="cuda")
    with pytest.raises(ShapeError, match="^wrench = "):
        M.displacement(M.home(), [1, 2, 3])
