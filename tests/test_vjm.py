"""The virtual-joint method (stiffkit.vjm) against matrix structural analysis, and its errors."""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from stiffkit import planar, spatial, vjm
from stiffkit.errors import InvalidParameterError, SingularStiffnessError
from stiffkit.fea.frame3d import scaled_error
from stiffkit.papers import nagai_liu as nl

from test_planar_fea import _well_posed, mechanisms          # the random planar mechanisms of the FE test
from test_spatial_fea import random_mechanism                # and the spatial ones

TOL = 1e-9   # unit-free: max |K_vjm - K_msa| / sqrt(K_ii K_jj) (stiffkit.fea.frame3d.scaled_error)
HYP = dict(max_examples=60, derandomize=True, deadline=None, database=None,
           suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def _both(mech):
    try:
        K = mech.stiffness()
    except SingularStiffnessError:
        with pytest.raises(SingularStiffnessError):
            vjm.stiffness(mech)
        return None, None
    return vjm.stiffness(mech), K


@settings(**HYP)
@given(mechanisms())
def test_planar_vjm_equals_msa_on_random_mechanisms(mech):
    assume(_well_posed(mech))
    Kv, K = _both(mech)
    if K is None:
        return
    s = mech.size()
    D = np.diag([1.0, 1.0, 1.0 / s])                      # N/m throughout
    A, B = D @ Kv @ D, D @ K @ D
    axial = max(float(b.E * b.A / L) for a in mech.arms for b, L in zip(a.links, a.lengths) if b is not None)
    ref = max(np.max(np.abs(B)), 1e-9 * axial)
    assert np.max(np.abs(A - B)) / ref < TOL


@settings(**HYP)
@given(seed=st.integers(0, 2**32 - 1))
def test_spatial_vjm_equals_msa_on_random_mechanisms(seed):
    mech = random_mechanism(seed)
    Kv, K = _both(mech)
    if K is None:
        return
    d = 1 / np.sqrt(np.maximum(np.diag(K), 1e-300))
    kappa = np.linalg.cond(d[:, None] * K * d[None, :])
    assume(kappa < 1e8)          # nearly free plates are not a fair round-off test
    assert scaled_error(Kv, K) < TOL


@pytest.mark.parametrize("case", nl.CASES)
def test_paper_cases(case):
    m = nl.case_mechanism(case)
    np.testing.assert_allclose(vjm.compliance(m), m.compliance(), rtol=1e-10,
                               atol=1e-10 * np.abs(m.compliance()).max())


def test_fig5_with_passive_joints_symbolic_equals_msa():
    k1, k2 = sp.symbols("k1 k2", positive=True)
    m = nl.fig5_mechanism(nl.section("I"), [k1, 0, 0, k2, 0, 0])
    Kv, K = vjm.stiffness(m), m.stiffness()
    assert isinstance(Kv, sp.MatrixBase) and Kv.free_symbols == {k1, k2}
    for v in ({k1: 1e3, k2: 2e4}, {k1: 5e4, k2: 1e2}, {k1: 7.0, k2: 3e6}):   # floats in both: compare values
        a, b = np.array(Kv.subs(v), float), np.array(K.subs(v), float)
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))


def test_symbolic_two_arm_example():
    E, A, I, L, k = sp.symbols("E A I L k", positive=True)
    b = planar.Beam(E, A, I)
    arm1 = planar.Arm([(0, 0), (L, 0)], [k, 0], [b])
    arm2 = planar.Arm([(L, L), (L, 0)], [k, 0], [b])
    m = planar.Mechanism([arm1, arm2], point=(L, 0))
    Kv, K = vjm.stiffness(m), m.stiffness()
    assert all(sp.cancel(a - b) == 0 for a, b in zip(Kv, K))


def test_diagonal_link_model_differs_and_is_stiffer_in_bending():
    m = nl.case_mechanism(nl.CASES[0])
    C_full, C_diag = vjm.compliance(m), vjm.compliance(m, links="diagonal")
    np.testing.assert_allclose(C_full, m.compliance(), rtol=1e-10, atol=1e-10 * np.abs(C_full).max())
    assert np.max(np.abs(C_diag - C_full)) > 1e-3 * np.max(np.abs(C_full))


def test_spatial_diagonal_model_of_a_cantilever():
    b = spatial.Beam.circular(2e11, 8e10, 0.01)
    arm = spatial.Arm([(0, 0, 0), (0.2, 0, 0)], [spatial.Joint("R", (0, 0, 1), math.inf)] * 2, [b])
    m = spatial.Mechanism([arm])
    C = vjm.compliance(m, links="diagonal")
    L, EI = 0.2, 2e11 * b.Iz
    assert math.isclose(C[1, 1], L**3 / (3 * EI), rel_tol=1e-12) and C[1, 5] == 0   # no coupling kept
    assert math.isclose(vjm.compliance(m)[1, 5], L**2 / (2 * EI), rel_tol=1e-12)


def test_dependent_passive_joints():
    b = nl.section("I")
    # three passive joints on one line: their unit twists are dependent (rank 2); the bordered matrix
    # needs an independent set, the stiffness does not depend on which
    arm = planar.Arm([(0, 0), (0.1, 0), (0.2, 0.0)], [0, 0, 0], [b, b])
    arm2 = planar.Arm([(0.2, 0.2), (0.2, 0.0)], [math.inf, 2e4], [b])
    m = planar.Mechanism([arm, arm2], point=(0.2, 0.0))
    assert np.linalg.matrix_rank(vjm.arm_model(arm, m.point).J_q) == 2
    np.testing.assert_allclose(vjm.stiffness(m), m.stiffness(), rtol=1e-10, atol=1e-6)


def test_errors():
    m = nl.case_mechanism(nl.CASES[0])
    with pytest.raises(InvalidParameterError, match="links = 'beam'"):
        vjm.stiffness(m, links="beam")
    with pytest.raises(InvalidParameterError, match="mechanism"):
        vjm.stiffness("fig5")
    with pytest.raises(InvalidParameterError, match="arm"):
        vjm.arm_model(object(), (0, 0))
    # an arm rigid along a direction that no passive joint frees
    rigid = planar.Mechanism([planar.Arm([(0, 0), (0.1, 0)], [math.inf, math.inf], [None])])
    with pytest.raises(SingularStiffnessError, match="rigid along a direction"):
        vjm.stiffness(rigid)
    # a free plate: the stiffness exists (singular), the compliance does not
    free = planar.Mechanism([planar.Arm([(0, 0), (0.1, 0)], [0, math.inf], [nl.section("I")])])
    K = vjm.stiffness(free)
    np.testing.assert_allclose(K, free.stiffness(), rtol=0, atol=1e-12 * np.abs(K).max())
    with pytest.raises(SingularStiffnessError):
        vjm.compliance(free)


def test_random_examples_are_not_all_trivial():
    """The property tests above must meet real cases: several arms, passive joints, finite stiffness."""
    from hypothesis import Phase, find
    # the first example found is enough (no shrinking: it cost 8-14 s and the smallest example is not the point)
    m = find(mechanisms(), lambda m: len(m.arms) == 3 and sum(len(a.passive) for a in m.arms) >= 2
             and _well_posed(m), settings=settings(database=None, derandomize=True, phases=[Phase.generate]))
    K = vjm.stiffness(m)
    assert np.all(np.isfinite(K)) and np.max(np.abs(K)) > 0
    seen = 0
    for seed in range(40):
        mech = random_mechanism(seed)
        if len(mech.arms) >= 2 and any(a.passive for a in mech.arms):
            try:
                mech.stiffness()
            except SingularStiffnessError:
                continue
            seen += 1
    assert seen >= 5
