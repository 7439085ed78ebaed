"""Bad input to the planar engine: each raises a named stiffkit error."""
import math

import numpy as np
import pytest
import sympy as sp

from stiffkit.errors import InvalidParameterError, SingularStiffnessError, StiffkitError
from stiffkit.planar import Arm, Beam, Mechanism, link_compliance

b = Beam.rectangular(2e11, 0.016, 0.012)


@pytest.mark.parametrize("kwargs, name", [
    (dict(E=0, A=1e-4, I=1e-9), "E"), (dict(E=-2e11, A=1e-4, I=1e-9), "E"),
    (dict(E=2e11, A=0.0, I=1e-9), "A"), (dict(E=2e11, A=-1e-4, I=1e-9), "A"),
    (dict(E=2e11, A=1e-4, I=0), "I"), (dict(E=2e11, A=1e-4, I=-1e-9), "I"),
    (dict(E=2e11, A=1e-4, I=math.inf), "I"),
])
def test_non_positive_section(kwargs, name):
    with pytest.raises(InvalidParameterError, match=rf"^{name} = "):
        Beam(**kwargs)


def test_non_positive_symbolic_section():
    with pytest.raises(InvalidParameterError, match="^E = "):
        Beam(-sp.Symbol("E", positive=True), 1, 1)


@pytest.mark.parametrize("height, width, name", [(0, 0.01, "height"), (0.01, -0.01, "width")])
def test_non_positive_rectangle(height, width, name):
    with pytest.raises(InvalidParameterError, match=rf"^{name} = "):
        Beam.rectangular(2e11, height, width)


def test_non_positive_link_length():
    with pytest.raises(InvalidParameterError, match="^length = "):
        link_compliance(b, 0.0)
    with pytest.raises(InvalidParameterError, match="^length = "):
        link_compliance(b, -0.1)


def test_coincident_consecutive_points():
    with pytest.raises(InvalidParameterError, match=r"points\[1\].*coincides with points\[0\]"):
        Arm([(0, 0), (0, 0), (1, 1)], [1, 1, 1], [b, b])
    x = sp.Symbol("x")
    with pytest.raises(InvalidParameterError, match=r"points\[2\]"):
        Arm([(0, 0), (x, 1), (x, 1)], [1, 1, 1], [b, b])


@pytest.mark.parametrize("points, joints, links, name", [
    ([(0, 0), (1, 0)], [1], [b], "joints"),
    ([(0, 0), (1, 0)], [1, 1, 1], [b], "joints"),
    ([(0, 0), (1, 0)], [1, 1], [], "links"),
    ([(0, 0), (1, 0)], [1, 1], [b, b], "links"),
    ([], [], [], "points"),
])
def test_list_lengths_that_do_not_match(points, joints, links, name):
    with pytest.raises(InvalidParameterError, match=rf"^{name} = "):
        Arm(points, joints, links)


@pytest.mark.parametrize("points, joints, links, name", [
    ([(0, 0), ("a", 0)], [1, 1], [b], r"points\[1\]\[0\]"),
    ([(0, 0), (1, 0, 0)], [1, 1], [b], r"points\[1\]"),
    ([(0, 0), (1, 0)], [1, "stiff"], [b], r"joints\[1\]"),
    ([(0, 0), (1, 0)], [1, -3.0], [b], r"joints\[1\]"),
    ([(0, 0), (1, 0)], [1, float("nan")], [b], r"joints\[1\]"),
    ([(0, 0), (1, 0)], [1, True], [b], r"joints\[1\]"),
    ([(0, 0), (1, 0)], [1, 1], [5.0], r"links\[0\]"),
    ([(0, 0), (1, math.inf)], [1, 1], [b], r"points\[1\]\[1\]"),
])
def test_non_numeric_or_invalid_values(points, joints, links, name):
    with pytest.raises(InvalidParameterError, match=rf"^{name} = "):
        Arm(points, joints, links)


def test_non_numeric_section():
    with pytest.raises(InvalidParameterError, match="^E = "):
        Beam("steel", 1e-4, 1e-9)


def test_mechanism_arguments():
    arm = Arm([(0, 0), (1, 0)], [1, 1], [b])
    with pytest.raises(InvalidParameterError, match="^arms = "):
        Mechanism([])
    with pytest.raises(InvalidParameterError, match=r"^arms\[1\] = "):
        Mechanism([arm, "arm"])
    with pytest.raises(InvalidParameterError, match=r"^point\[0\] = "):
        Mechanism([arm], point=("x", 0))
    with pytest.raises(InvalidParameterError, match="^point = "):
        Mechanism([arm], point=(0, 0, 0))
    with pytest.raises(InvalidParameterError, match="^arm = "):
        Mechanism([arm]).arm_stiffness(3)
    with pytest.raises(InvalidParameterError, match="^link = "):
        Mechanism([arm]).link_compliance(0, 1)


def test_compliance_of_a_singular_mechanism():
    """Fig. 5 with its passive joints: the plate turns freely about P."""
    arm1 = Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [2e4, 0, 0], [b, b])
    arm2 = Arm([(0.22, 0.02), (0.22, 0.12), (0.1, 0.12)], [3e4, 0, 0], [b, b])
    m = Mechanism([arm1, arm2])
    with pytest.raises(SingularStiffnessError, match="^stiffness of Mechanism = "):
        m.compliance()
    L1, L2, k1, k2 = sp.symbols("L1 L2 k1 k2", positive=True)
    ms = Mechanism([Arm([(0, 0), (L1, 0), (L1, L2)], [k1, 0, 0], [None, None]),
                    Arm([(L1 + L2, L2 - L1), (L1 + L2, L2), (L1, L2)], [k2, 0, 0], [None, None])])
    with pytest.raises(SingularStiffnessError, match="^stiffness of Mechanism = "):
        ms.compliance()


def test_a_rigid_arm_has_infinite_stiffness():
    arm = Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [math.inf, math.inf, 1e3], [None, None])
    with pytest.raises(SingularStiffnessError, match=r"(?s)arms\[0\].*rigid along a direction"):
        Mechanism([arm]).stiffness()


def test_errors_are_stiffkit_errors():
    with pytest.raises(StiffkitError):
        Beam(0, 1, 1)
    with pytest.raises(ValueError):
        Beam(0, 1, 1)
