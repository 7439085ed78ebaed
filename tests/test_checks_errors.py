"""The validators and the error hierarchy."""
import math

import numpy as np
import pytest
import sympy as sp

import stiffkit
from stiffkit.checks import (
    check_array,
    check_compliance,
    check_nonnegative,
    check_positive,
    check_real,
    check_stiffness,
    is_infinite,
    is_symbolic,
)
from stiffkit.errors import (
    InvalidParameterError,
    ShapeError,
    SingularStiffnessError,
    StiffkitError,
    UnreachableError,
)


def test_version():
    assert isinstance(stiffkit.__version__, str) and stiffkit.__version__.count(".") == 2


@pytest.mark.parametrize("cls", [InvalidParameterError, ShapeError, SingularStiffnessError, UnreachableError])
def test_every_error_is_a_stiffkit_error(cls):
    assert issubclass(cls, StiffkitError)


def test_messages_name_parameter_and_value():
    err = InvalidParameterError("E", -3.0, "must be > 0")
    assert str(err) == "E = -3.0: must be > 0" and err.name == "E" and err.value == -3.0
    assert "p = " in str(UnreachableError("p", [0, 0, 1]))
    assert str(SingularStiffnessError("K", "rank 2")).startswith("K = 'rank 2'")
    err = ShapeError("p", np.zeros((2, 2)), "(..., 3)")
    assert "(2, 2)" in str(err) and "(..., 3)" in str(err)


@pytest.mark.parametrize("value", [-1.0, 0.0, math.inf, math.nan, True, "1", None, 1j, sp.Symbol("x", negative=True)])
def test_check_positive_rejects(value):
    with pytest.raises(InvalidParameterError, match="^L = "):
        check_positive("L", value)


def test_check_positive_accepts_numbers_and_symbols():
    assert check_positive("L", 2) == 2.0 and isinstance(check_positive("L", np.float32(2)), float)
    L = sp.Symbol("L", positive=True)
    assert check_positive("L", L) is L
    assert check_positive("L", sp.Rational(1, 2)) == 0.5


def test_stiffness_compliance_ranges():
    assert check_stiffness("k", 0) == 0.0
    assert check_stiffness("k", math.inf) == math.inf and check_stiffness("k", sp.oo) == sp.oo
    assert check_compliance("c", 0) == 0.0
    for bad in (-1e-9, math.nan):
        with pytest.raises(InvalidParameterError):
            check_stiffness("k", bad)
    with pytest.raises(InvalidParameterError):
        check_compliance("c", math.inf)
    assert check_nonnegative("x", 0) == 0.0 and check_real("x", -2) == -2.0
    with pytest.raises(InvalidParameterError):
        check_real("x", math.inf)


def test_symbolic_and_infinite_predicates():
    assert is_symbolic(sp.Symbol("k")) and not is_symbolic(sp.Integer(2)) and not is_symbolic(2.0)
    assert is_infinite(math.inf) and is_infinite(sp.oo) and not is_infinite(1e308)


def test_check_array_shapes():
    assert check_array("p", [1, 2, 3], (3,)).shape == (3,)
    assert check_array("p", np.zeros((4, 5, 3)), (3,), allow_batch=True).shape == (4, 5, 3)
    with pytest.raises(ShapeError, match=r"^p = array of shape \(2,\): expected shape \(3,\)"):
        check_array("p", [1, 2], (3,))
    with pytest.raises(ShapeError):
        check_array("K", np.zeros((6, 5)), (6, 6))
    with pytest.raises(InvalidParameterError, match="NaN"):
        check_array("p", [1, np.nan, 3], (3,))
    with pytest.raises(InvalidParameterError, match="real numbers"):
        check_array("p", ["a", "b", "c"], (3,))


def test_check_instances_names_the_item():
    from stiffkit.checks import check_instances

    assert check_instances("xs", (1, 2), int) == [1, 2]
    with pytest.raises(InvalidParameterError, match=r"^xs\[1\] = 'a': must be of type int"):
        check_instances("xs", [1, "a"], int)
    for bad in ([], 3, "ab"):
        with pytest.raises(InvalidParameterError, match="^xs = .*non-empty sequence of int"):
            check_instances("xs", bad, int)
