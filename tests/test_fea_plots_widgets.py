"""Smoke tests of the chapter-3 figures and widget (they only draw what stiffkit.fea computes)."""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from stiffkit.errors import InvalidParameterError  # noqa: E402
from stiffkit.fea.compare import case_with_section, claim_check, percent_difference, side_by_side  # noqa: E402
from stiffkit.fea.continuum import solve_continuum  # noqa: E402
from stiffkit.papers import nagai_liu as nl  # noqa: E402
from stiffkit.plotting.fea import auto_scale, plot_convergence, plot_deformed, plot_mesh  # noqa: E402
from stiffkit.widgets.fea import DEFAULTS, section_figure, section_panel  # noqa: E402


@pytest.fixture(scope="module")
def coarse():
    return solve_continuum(nl.case_mechanism("I"), n_thick=1)


def test_figures_draw(coarse):
    for load in range(3):
        ax = plot_deformed(coarse, load=load)
        assert auto_scale(coarse, load) > 0
        plt.close(ax.figure)
    ax = plot_mesh(coarse)
    plt.close(ax.figure)
    Cs = [solve_continuum(nl.case_mechanism("I"), n_thick=n).compliance for n in (1, 2)]
    ax = plot_convergence([1, 2], Cs)
    plt.close(ax.figure)


def test_widget_defaults_and_static_figure():
    w = section_panel()
    assert w.kwargs == DEFAULTS
    fig = section_figure(case="II", height_mm=4.0, n_thick=1)
    plt.close(fig)


def test_compare_helpers():
    a = np.array([[2.0, 0.0, -1.1], [0.0, 1.0, 0.0], [-1.1, 0.0, 5.0]])
    b = np.array([[1.0, 0.0, -1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 5.0]])
    d = percent_difference(a, b)
    assert d[0, 0] == pytest.approx(100.0) and d[0, 2] == pytest.approx(10.0) and np.isnan(d[0, 1])
    v = claim_check(a, b, limit=3.1)
    assert v["where"] == (0, 0) and not v["holds"]
    assert "x 1e+00" in side_by_side({"a": a, "b": b}, 1.0)
    with pytest.raises(InvalidParameterError, match="case"):
        case_with_section("VI")
    with pytest.raises(InvalidParameterError, match="height"):
        case_with_section("I", height=-1.0)
