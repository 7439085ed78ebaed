"""stiffkit.assembly: arm sum (eq. 20), parallel sum (eq. 21), passive limit (eq. 22)."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from stiffkit.assembly import (arm_sum, invert, joint_compliance, parallel_sum, passive_limit,
                               passive_limit_substitute)
from stiffkit.errors import InvalidParameterError, ShapeError, SingularStiffnessError


def spd(rng, n):
    A = rng.normal(size=(n, n))
    return A @ A.T + n * np.eye(n)


@pytest.mark.parametrize("n", [3, 6])
def test_arm_sum_and_parallel_sum_numeric(n):
    rng = np.random.default_rng(0)
    C = [spd(rng, n) for _ in range(3)]
    np.testing.assert_allclose(arm_sum(C), C[0] + C[1] + C[2])
    K = parallel_sum(C)
    np.testing.assert_allclose(K, sum(np.linalg.inv(c) for c in C), rtol=1e-12)


def test_arm_sum_mixed_numeric_symbolic_gives_sympy():
    c = sp.Symbol("c", positive=True)
    out = arm_sum([np.eye(3), sp.diag(c, 0, 0)])
    assert isinstance(out, sp.MatrixBase)
    assert float(out[0, 0] - c) == 1.0


def test_parallel_sum_symbolic_one_dimensional_springs():
    k1, k2, c1, c2 = sp.symbols("k1 k2 c1 c2", positive=True)
    K = parallel_sum([sp.Matrix([[1 / k1 + c1]]), sp.Matrix([[1 / k2 + c2]])])
    expected = k1 / (1 + k1 * c1) + k2 / (1 + k2 * c2)          # Nagai & Liu eq. (3)
    assert sp.cancel(K[0, 0] - expected) == 0


def test_joint_compliance_rigid_and_passive():
    u = np.array([-0.12, 0.1, 1.0])
    np.testing.assert_array_equal(joint_compliance(u, np.inf), np.zeros((3, 3)))
    np.testing.assert_allclose(joint_compliance(u, 4.0), np.outer(u, u) / 4)
    assert joint_compliance(sp.Matrix(u), sp.oo) == sp.zeros(3, 3)
    with pytest.raises(InvalidParameterError, match="k"):
        joint_compliance(u, 0)


@pytest.mark.parametrize("n", [3, 6])
def test_passive_limit_equals_limit_of_small_stiffness(n):
    rng = np.random.default_rng(1)
    C0 = spd(rng, n)
    U = [rng.normal(size=n) for _ in range(2)]
    K = passive_limit(C0, U)
    # (C0 + sum u u^T / k)^-1 -> K with error O(k)
    for k in (1e-4, 1e-7):
        Ck = C0 + sum(np.outer(u, u) for u in U) / k
        err = np.max(np.abs(np.linalg.inv(Ck) - K)) / np.max(np.abs(K))
        assert err < 100 * k
    for u in U:  # a passive direction carries no load
        np.testing.assert_allclose(K @ u, 0, atol=1e-12 * np.max(np.abs(K)))


def test_passive_limit_symbolic_equals_substitution():
    a, b, c, k = sp.symbols("a b c k", positive=True)
    C0 = sp.Matrix([[a, 0, 0], [0, b, c], [0, c, b + c]])
    u = sp.Matrix([1, 1, 0])
    by_projection = passive_limit(C0, [u])
    star = invert(C0 + u * u.T / k)
    by_substitution = passive_limit_substitute(star, [k])
    assert (by_projection - by_substitution).applyfunc(sp.cancel) == sp.zeros(3, 3)


def test_passive_limit_no_directions_is_inverse_and_full_span_is_zero():
    C0 = np.diag([1.0, 2.0, 4.0])
    np.testing.assert_allclose(passive_limit(C0, []), np.diag([1, 0.5, 0.25]))
    np.testing.assert_array_equal(passive_limit(C0, list(np.eye(3))), np.zeros((3, 3)))


def test_passive_limit_substitute_double_limit():
    k1, k2 = sp.symbols("k1 k2", positive=True)
    K = sp.Matrix([[k1 * k2 / (k1 + k2)]])                       # two springs in series
    assert passive_limit_substitute(K, [k1, k2]) == sp.Matrix([[0]])


def test_singular_arm_compliance_raises():
    with pytest.raises(SingularStiffnessError, match=r"compliances\[1\]"):
        parallel_sum([np.eye(3), np.diag([1.0, 1.0, 0.0])])
    with pytest.raises(SingularStiffnessError, match="rigid along a direction"):
        passive_limit(np.diag([1.0, 0.0, 0.0]), [np.array([0.0, 1.0, 1.0])])
    c = sp.Symbol("c", positive=True)
    with pytest.raises(SingularStiffnessError):
        invert(sp.Matrix([[c, c], [c, c]]), "K")


def test_shape_and_value_errors():
    with pytest.raises(ShapeError, match=r"modules\[1\]"):
        arm_sum([np.eye(3), np.eye(2)])
    with pytest.raises(InvalidParameterError, match="modules"):
        arm_sum([])
    with pytest.raises(ShapeError, match=r"directions\[0\]"):
        passive_limit(np.eye(3), [np.ones(2)])
    with pytest.raises(InvalidParameterError, match=r"compliances\[0\]"):
        parallel_sum([[["a", 1], [1, 1]]])


@settings(max_examples=50, derandomize=True, deadline=None, database=None)
@given(st.integers(0, 10_000), st.integers(1, 3))
def test_passive_limit_basis_invariance(seed, p):
    """The limit does not depend on the scaling of the passive directions."""
    rng = np.random.default_rng(seed)
    C0 = spd(rng, 6)
    U = [rng.normal(size=6) for _ in range(p)]
    K1 = passive_limit(C0, U)
    K2 = passive_limit(C0, [3.0 * u for u in U])
    np.testing.assert_allclose(K1, K2, atol=1e-10 * np.max(np.abs(K1)))
