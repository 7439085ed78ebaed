"""Smoke tests of the planar drawings and the slider panel (no kernel needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from stiffkit.errors import InvalidParameterError  # noqa: E402
from stiffkit.papers import nagai_liu as nl  # noqa: E402
from stiffkit.plotting.planar import (draw_ellipses, draw_mechanism, ellipse_axes,  # noqa: E402
                                      matrix_text)
from stiffkit.widgets.planar import DEFAULTS, fig5_figure, fig5_panel  # noqa: E402


def test_draw_mechanism_and_ellipses():
    ax = draw_mechanism(nl.fig5_mechanism(nl.section("I"), [2e4, 0, 0, 3e4, 0, 0]))
    assert ax.get_aspect() == 1.0
    ax = draw_ellipses({c: nl.case_mechanism(c).translational_compliance() for c in ("I", "V")})
    assert len(ax.patches) == 2
    plt.close("all")


def test_ellipse_axes_are_eigenvalues():
    w, V = ellipse_axes(np.array([[2.0, 0.0], [0.0, 1.0]]))
    np.testing.assert_allclose(w, [2.0, 1.0])
    with pytest.raises(InvalidParameterError, match="^C = "):
        ellipse_axes(np.eye(3))


def test_matrix_text():
    assert "(x 1e-7)" in matrix_text(nl.case_mechanism("I").compliance(), unit=1e-7)


def test_panel_defaults_and_redraw():
    panel = fig5_panel()
    assert panel.kwargs == DEFAULTS
    panel.children[0].value = 150.0
    assert panel.kwargs["L11"] == 150.0
    fig = fig5_figure(K12=1e4, K13=1e4, K22=1e4, K23=1e4)
    assert len(fig.axes) == 2
    plt.close("all")
