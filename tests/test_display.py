"""stiffkit.display: the one way a reader is shown a matrix, a table or a number."""
import numpy as np
import pytest
import sympy as sp

from stiffkit import display
from stiffkit.errors import InvalidParameterError, ShapeError


def test_fmt_zero_sign_exponent_and_nonfinite():
    assert display.fmt(-0.0) == "0"
    assert display.fmt(0.0, 3, "m") == "0 m"
    assert display.fmt(2.0105e8, 5, "N/m") == "2.0105×10⁸ N/m"
    assert display.fmt(-1.5e-7, 2) == "-1.5×10⁻⁷"
    assert display.fmt(np.float64(0.371234), 2) == "0.37"
    assert display.fmt(sp.Rational(1, 3), 3) == "0.333"
    assert display.fmt(None) == "—" and display.fmt(float("nan")) == "—"
    assert display.fmt(float("inf")) == "∞"
    assert display.fmt(2.5, 2, sign=True) == "+2.5"


def test_matrix_zero_roundoff_and_units():
    K = np.array([[2.0e6, 9.302e-10, 0.0], [9.302e-10, 3.0e6, -4.0e3], [0.0, -4.0e3, 40.0]])
    t = display.matrix(K, kind="stiffness", digits=3)
    rows = t.text.splitlines()[1:]  # the first line is the caption (the ≈ 0 note)
    assert "≈ 0" in rows[1] and rows[1].split()[-1] == "0"  # round-off next to 2e6, then an exact zero
    assert "9.302e-10" in t.html and 'title="' in t.html  # the value stays in the tooltip
    assert "N/m" in t.html and "N·m/rad" in t.html and "f<sub>x</sub>" in t.html
    assert t._repr_html_().startswith('<div class="sk-scroll" style="overflow-x:auto')
    # a real small value is not hidden: -4e3 next to sqrt(3e6*40) ~ 1e4
    assert "-4×10<sup>3</sup>" in t.html


def test_matrix_scale_and_errors():
    C = np.diag([1.1517e-7, 1.5632e-7, 322.14e-7])
    t = display.matrix(C, kind="compliance", scale=1e-7, digits=5)
    assert "1.1517 m/N" in t.text and "322.14" in t.text and t.text.splitlines()[0] == "entries ×10⁻⁷"
    t = display.matrix(C, kind="compliance", scale=2.5e-7, entry_units=False, caption="C")
    assert t.text.splitlines()[0].startswith("C (entries ×2.5×10⁻⁷; the unit of an entry is its row's")
    assert "m/N" not in t.text.splitlines()[2] and "x (m)" in t.text and "f_x (N)" in t.text
    with pytest.raises(ShapeError, match="3x3"):
        display.matrix(np.eye(4), kind="stiffness")
    with pytest.raises(InvalidParameterError, match="kind"):
        display.matrix(np.eye(3), kind="stiff")
    with pytest.raises(InvalidParameterError, match="latex_matrix"):
        display.matrix(sp.Matrix([[sp.Symbol("k")]]))


def test_compare_relative_and_missing():
    t = display.compare({"K11": 1.0001, "K22": 5.0}, {"K11": 1.0, "K22": None}, rtol=1e-3)
    lines = t.text.splitlines()
    assert "+0.01 %" in lines[2] and lines[2].rstrip().endswith("yes")
    assert "—" in lines[3]
    with pytest.raises(ShapeError):
        display.compare([1, 2, 3], [1, 2])


def test_table_units_and_shape_check():
    t = display.table([["C_xx", 1.23456e-7], ["C_yy", 0.0]], ["entry", "value"], units=["", "m/N"], digits=3)
    assert "value (m/N)" in t.text and "C<sub>xx</sub>" in t.html and "1.23×10<sup>-7</sup>" in t.html
    with pytest.raises(ShapeError, match="rows"):
        display.table([[1, 2, 3]], ["a", "b"])


def test_latex_matrix_numeric_and_symbolic():
    m = display.latex_matrix(np.array([[1.0, 1e-20], [1e-20, 2.0e-7]]), digits=3, name="C")
    assert r"\approx 0" in m.data and r"2\times 10^{-7}" in m.data and m.data.startswith("C = ")
    k = sp.Symbol("k", positive=True)
    assert r"\frac{1}{k}" in display.latex_matrix(sp.Matrix([[1 / k]])).data


def test_show_error_one_line():
    e = InvalidParameterError("k11", -2.0, "must be >= 0")
    assert display.show_error(e) == "InvalidParameterError: k11 = -2.0: must be >= 0"


def test_matrix6_headers_carry_units():
    K = np.diag([2.0e7, 3.0e7, 4.0e7, 1.0e4, 2.0e4, 3.0e4])
    K[0, 4] = K[4, 0] = 5.0e5
    t = display.matrix6(K, scale=1e7, digits=5, caption="K at home")
    lines = t.text.splitlines()
    assert lines[1].split() == ["x", "(m)", "y", "(m)", "z", "(m)", "θ_x", "(rad)", "θ_y", "(rad)", "θ_z", "(rad)"]
    assert [line.split()[0] for line in lines[2:]] == ["f_x", "f_y", "f_z", "m_x", "m_y", "m_z"]
    assert t.text.startswith("K at home; entry unit = row unit / column unit (entries ×10⁷)")
    assert "N/m" not in t.html                       # the cells are numbers only
    c = display.matrix6(np.linalg.inv(K), kind="compliance", caption="C")
    rows = [line.split()[0] for line in c.text.splitlines()[2:]]
    assert rows == ["x", "y", "z", "θ_x", "θ_y", "θ_z"]
    with pytest.raises(InvalidParameterError, match="kind"):
        display.matrix6(K, kind="mass")
    with pytest.raises(ShapeError):
        display.matrix6(np.eye(3))
