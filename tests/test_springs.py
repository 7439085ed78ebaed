"""Chapter 1: the two-arm spring model (Nagai & Liu eqs. (1)-(3))."""
import math

import pytest
import sympy as sp

from stiffkit import InvalidParameterError
from stiffkit.springs import (
    arm_stiffness,
    parallel_stiffness,
    reciprocal,
    series_compliance,
    substitute_limit,
    two_arm_stiffness,
)

k11, c12, k21, c22 = sp.symbols("k11 c12 k21 c22", nonnegative=True)


def test_eq3_closed_form_is_derived_not_typed():
    K = two_arm_stiffness(k11, c12, k21, c22)
    printed_eq3 = k11 / (1 + k11 * c12) + k21 / (1 + k21 * c22)
    assert sp.cancel(K - printed_eq3) == 0


def test_rigid_link_limit():
    K = two_arm_stiffness(k11, c12, k21, c22)
    assert sp.cancel(substitute_limit(K, c12=0) - (k11 + k21 / (1 + k21 * c22))) == 0


def test_passive_joint_limit():
    K = two_arm_stiffness(k11, c12, k21, c22)
    assert sp.cancel(substitute_limit(K, k21=0) - k11 / (1 + k11 * c12)) == 0


def test_rigid_joint_limit_is_link_stiffness():
    K = two_arm_stiffness(k11, c12, k21, c22)
    assert sp.cancel(substitute_limit(K, k11=sp.oo) - (1 / c12 + k21 / (1 + k21 * c22))) == 0


def test_numeric_equals_symbolic():
    values = {k11: 3.0, c12: 0.2, k21: 5.0, c22: 0.1}
    K = two_arm_stiffness(k11, c12, k21, c22)
    assert two_arm_stiffness(3.0, 0.2, 5.0, 0.1) == pytest.approx(float(K.subs(values)), rel=1e-15)


@pytest.mark.parametrize(
    "k, c, expected",
    [(0.0, 0.3, 0.0), (2.0, 0.0, 2.0), (math.inf, 0.25, 4.0), (math.inf, 0.0, math.inf), (0.0, 0.0, 0.0)],
)
def test_numeric_limits_are_exact(k, c, expected):
    assert arm_stiffness(k, c) == expected


def test_series_and_parallel_rules():
    assert series_compliance(0.1, 0.2, 0.3) == pytest.approx(0.6)
    assert parallel_stiffness(1.0, 2.0) == 3.0
    assert reciprocal(sp.S(0)) == sp.oo and reciprocal(sp.oo) == 0


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"k11": -1.0, "c12": 0.1, "k21": 1.0, "c22": 0.1}, "k11"),
        ({"k11": 1.0, "c12": -0.1, "k21": 1.0, "c22": 0.1}, "c12"),
        ({"k11": 1.0, "c12": 0.1, "k21": "stiff", "c22": 0.1}, "k21"),
        ({"k11": 1.0, "c12": 0.1, "k21": 1.0, "c22": math.nan}, "c22"),
        ({"k11": 1.0, "c12": math.inf, "k21": 1.0, "c22": 0.1}, "c12"),
        ({"k11": 1.0, "c12": 0.1, "k21": -sp.Symbol("k", positive=True), "c22": 0.1}, "k21"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(InvalidParameterError, match=rf"^{name} = "):
        two_arm_stiffness(**kwargs)


def test_substitute_unknown_symbol():
    with pytest.raises(InvalidParameterError, match="k99"):
        substitute_limit(two_arm_stiffness(k11, c12, k21, c22), k99=0)
