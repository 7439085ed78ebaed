"""stiffkit.puu.loaded: the 3-PUU under load (equilibrium, tangent stiffness, limit load, errors)."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from stiffkit.errors import (ConvergenceError, InvalidParameterError, LimitLoadError, ShapeError,
                             UnreachableError)
from stiffkit.puu import PUU3
from stiffkit.puu import loaded as pl

M = PUU3()
HOME = M.home()
D = np.diag([1.0, 1.0, 1.0, 1 / M.l, 1 / M.l, 1 / M.l])      # rotations scaled by the leg length


def _rel(A, B):
    return float(np.max(np.abs(np.asarray(A) - np.asarray(B))) / np.max(np.abs(B)))


POSES = [HOME, HOME + np.array([0.03, -0.02, 0.01]), HOME + np.array([-0.04, 0.0, -0.03])]


@pytest.mark.parametrize("pose", POSES)
def test_zero_load_is_the_linear_stiffness(pose):
    K = M.stiffness(pose)
    assert _rel(pl.tangent_stiffness(M, pose), K) < 1e-9
    assert _rel(pl.tangent_stiffness(M, pose, np.zeros(6)), K) < 1e-9
    assert _rel(pl.equilibrium(M, pose, np.zeros(6)).tangent, K) < 1e-9


@pytest.mark.parametrize("ujoint", ["normal", "tangential"])
def test_zero_load_on_other_designs(ujoint):
    m = PUU3(a=0.32, b=0.12, l=0.33, theta=0.2, K_alpha=3e6, ujoint=ujoint)
    p = m.home() + np.array([0.01, 0.02, -0.01])
    assert _rel(pl.tangent_stiffness(m, p), m.stiffness(p)) < 1e-9


def test_energy_derivatives_are_the_finite_differences_of_the_energy():
    """The exact gradient and Hessian (exponential map, implicit eq. (1), torsion angle) against differences."""
    nom = pl._nominal(M, POSES[1])
    x = np.array([4e-4, -2e-4, 3e-4, 0.03, -0.02, 0.05])
    st = pl.energy(M, POSES[1], x)
    h = 1e-6
    g, H = np.zeros(6), np.zeros((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = h
        a, b = pl._evaluate(nom, x + e), pl._evaluate(nom, x - e)
        g[j] = (a["U"] - b["U"]) / (2 * h)
        H[:, j] = (a["gradient"] - b["gradient"]) / (2 * h)
    assert _rel(g, st["gradient"]) < 1e-7
    assert _rel(D @ H @ D, D @ st["hessian"] @ D) < 1e-9


LOADS = {"f_x = 20 N (Li & Xu Fig. 6)": np.array([20.0, 0, 0, 0, 0, 0]),
         "f_z = -200 N": np.array([0, 0, -200.0, 0, 0, 0]),
         "mixed wrench": np.array([30.0, -15.0, -100.0, 0.8, -0.5, 0.6])}


@pytest.mark.parametrize("name", list(LOADS))
def test_tangent_is_symmetric_and_changes_with_the_load(name):
    w = LOADS[name]
    KT = pl.tangent_stiffness(M, HOME, w)
    assert np.array_equal(KT, KT.T)
    assert _rel(D @ KT @ D, D @ M.stiffness(HOME) @ D) > 1e-6        # the geometric term is seen


def _c_fd(w, h):
    """Two-sided differences of the equilibrium pose x per load: steps h N (forces), h/20 N m (moments)."""
    scale = np.array([1.0, 1.0, 1.0, 0.05, 0.05, 0.05])
    C = np.zeros((6, 6))
    for j in range(6):
        dw = np.zeros(6)
        dw[j] = h * scale[j]
        C[:, j] = (pl.equilibrium(M, HOME, w + dw).x - pl.equilibrium(M, HOME, w - dw).x) / (2 * dw[j])
    return C


def _norm(A, S):
    return float(np.linalg.norm(S @ A @ S, 2))


@pytest.mark.parametrize("name", list(LOADS))
def test_tangent_equals_finite_differences_of_the_equilibrium(name):
    """Step-size study: the stiffness from two-sided differences (C_fd^-1) agrees with K_T to 1e-6
    (relative, scaled spectral norm) at h = 0.03 N; round-off rises below, truncation (h^2) above; the
    Richardson extrapolation of h = 0.3 and 0.15 N satisfies C K_T = I to 1e-6 entry by entry."""
    w = LOADS[name]
    KT = pl.tangent_stiffness(M, HOME, w)
    Di = np.linalg.inv(D)
    err = {h: _norm(np.linalg.inv(_c_fd(w, h)) - KT, D) / _norm(KT, D) for h in (3e-3, 3e-2, 3e-1)}
    assert err[3e-2] < 1e-6
    assert err[3e-1] > err[3e-2]                          # truncation
    C, C2 = _c_fd(w, 0.3), _c_fd(w, 0.15)
    CR = (4 * C2 - C) / 3
    assert np.max(np.abs(Di @ (CR @ KT - np.eye(6)) @ D)) < 1e-6
    # the compliance itself (dominated by the soft tilt modes) agrees to 1e-8
    assert _norm(C2 - np.linalg.inv(KT), Di) / _norm(np.linalg.inv(KT), Di) < 1e-8


def test_small_load_displacement_is_the_linear_one():
    w = np.array([0.02, 0.0, -0.05, 0.0, 0.0, 0.0])
    x = pl.equilibrium(M, HOME, w).x
    lin = M.displacement(HOME, w)
    assert np.max(np.abs(x - lin)) / np.max(np.abs(lin)) < 1e-3


def test_beyond_the_limit_load_is_an_error_naming_the_factor():
    """f_x tilts the plate (the machine's soft tilt modes): a fold at about 1.7 kN."""
    w = np.array([2000.0, 0, 0, 0, 0, 0])
    with pytest.raises(LimitLoadError, match=r"wrench = .*load factor") as exc:
        pl.equilibrium(M, HOME, w)
    f = exc.value.factor
    assert 0.5 < f < 1.0
    eq = pl.equilibrium(M, HOME, 0.98 * f * w, steps=8)             # just before: nearly singular
    K0 = M.stiffness(HOME)
    assert np.linalg.eigvalsh(D @ eq.tangent @ D).min() < 0.2 * np.linalg.eigvalsh(D @ K0 @ D).min()
    assert pl.limit_load_factor(M, HOME, w) == pytest.approx(f * 1.0, rel=1e-3)


def test_upward_limit_load_is_the_linear_buckling_estimate():
    """Lifting the plate compresses the legs: the tilt modes soften to a bifurcation. The classical linearised
    estimate det(K0 + F G) = 0 (G the geometric stiffness per newton at a small load) is within 5 %: the
    soft tilt stiffness is a near-cancellation of K_xx K_thth - K_xth^2, so the small change of the
    geometry on the way (not in the linear estimate) moves it by a few per cent."""
    up = np.array([0, 0, 1.0, 0, 0, 0])
    F_lim = pl.limit_load_factor(M, HOME, 1e3 * up) * 1e3
    K0 = M.stiffness(HOME)
    G = (pl.tangent_stiffness(M, HOME, 10.0 * up) - K0) / 10.0
    lam = scipy.linalg.eigvals(D @ K0 @ D, -(D @ G @ D))
    lam = lam.real[(np.abs(lam.imag) < 1e-9 * np.abs(lam)) & (lam.real > 0)]
    assert F_lim == pytest.approx(lam.min(), rel=5e-2)
    KT = pl.tangent_stiffness(M, HOME, 0.999 * F_lim * up)
    assert np.linalg.eigvalsh(D @ KT @ D).min() < 0.01 * np.linalg.eigvalsh(D @ K0 @ D).min()
    with pytest.raises(LimitLoadError):
        pl.equilibrium(M, HOME, 1.001 * F_lim * up)


@pytest.mark.parametrize("wrench, match", [
    ([1.0, 2.0, 3.0], "six finite numbers"),
    (np.full(6, np.nan), "six finite numbers"),
    ([1.0, 0, 0, 0, 0, np.inf], "six finite numbers"),
    ("load", "six finite numbers"),
    (np.zeros((2, 6)), "six finite numbers"),
])
def test_bad_wrench_names_the_parameter(wrench, match):
    with pytest.raises(InvalidParameterError, match=r"^wrench = .*" + match):
        pl.equilibrium(M, HOME, wrench)
    with pytest.raises(InvalidParameterError, match=r"^wrench"):
        pl.tangent_stiffness(M, HOME, wrench)


def test_other_bad_input():
    with pytest.raises(InvalidParameterError, match=r"^model"):
        pl.equilibrium("PUU3", HOME, np.zeros(6))
    with pytest.raises(ShapeError, match=r"^pose"):
        pl.equilibrium(M, HOME[:2], np.zeros(6))
    with pytest.raises(InvalidParameterError, match=r"^pose"):
        pl.equilibrium(M, [0.0, np.nan, -0.2], np.zeros(6))
    for name, kw in (("steps", dict(steps=0)), ("max_iter", dict(max_iter=1.5)), ("steps", dict(steps=True))):
        with pytest.raises(InvalidParameterError, match=rf"^{name}"):
            pl.equilibrium(M, HOME, np.zeros(6), **kw)


def test_unreachable_pose_raises_the_models_error():
    for p in ([0.0, 0.0, 0.5], [0.3, 0.0, -0.2]):
        with pytest.raises(UnreachableError, match=r"^p = "):
            pl.equilibrium(M, p, np.zeros(6))
        with pytest.raises(UnreachableError):
            pl.tangent_stiffness(M, p)


def test_newton_that_cannot_converge_is_a_convergence_error():
    with pytest.raises(ConvergenceError, match=r"^wrench = .*did not converge.*max_iter = 1"):
        pl.equilibrium(M, HOME, [20.0, 0, 0, 0, 0, 0], max_iter=1)


def test_no_limit_point_within_max_factor_is_said():
    with pytest.raises(InvalidParameterError, match="meets no limit point up to 2 times"):
        pl.limit_load_factor(M, HOME, [0, 0, -20.0, 0, 0, 0], max_factor=2.0)


def test_joint_space_forces_balance_the_load():
    """J(x)^T tau = w at the equilibrium (the statics of eq. (21) in the deformed geometry)."""
    w = LOADS["mixed wrench"]
    eq = pl.equilibrium(M, HOME, w)
    st = pl.energy(M, HOME, eq.x)
    assert np.max(np.abs(st["jacobian"].T @ eq.tau - w)) < 1e-9 * np.abs(w).max()
    np.testing.assert_allclose(eq.plate_centre, HOME + eq.x[:3])
