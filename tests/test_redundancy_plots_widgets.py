"""Smoke tests of the chapter 4 drawings and slider panel (no kernel needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from stiffkit import jointspace as js  # noqa: E402
from stiffkit.errors import InvalidParameterError  # noqa: E402
from stiffkit.papers import nagai_liu_redundant as nr  # noqa: E402
from stiffkit.plotting import redundancy as pr  # noqa: E402
from stiffkit.widgets import redundancy as wr  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_draw_fig7_and_ellipses():
    m = nr.fig7_mechanism()
    ax = pr.draw_fig7(m, frames=True, title="t")
    assert ax.get_title() == "t"
    items = [(mm, js.stiffness(mm)) for mm in (nr.fig7_mechanism_at((x, 0.0)) for x in (-0.01, 0.0, 0.01))]
    pr.draw_pose_ellipses(items, base_mechanism=m)
    w, V = pr.stiffness_ellipse_axes(js.stiffness(m))
    np.testing.assert_allclose(w, [8e6, 20000.0 / 0.12**2 * 2], rtol=1e-9)
    pr.plot_redistribution([-1, 0, 1], {"a": [1, 2, 3]}, unit="N/m")
    pr.plot_internal_force([1, 10], {"a": [1, 10]})
    assert "N m/rad" in pr.matrix_lines(np.eye(3))
    with pytest.raises(InvalidParameterError):
        pr.draw_fig7(nr.closed_form(flexible=False)["mechanism"])
    with pytest.raises(InvalidParameterError):
        pr.stiffness_ellipse_axes(np.eye(4))


def test_widget_figure_and_panel():
    fig = wr.fig7_figure()
    assert len(fig.axes) == 2
    wr.fig7_figure(flexible=True, x=10.0, phi=15.0)
    wr.fig7_figure(x=40.0, y=40.0)          # out of reach: message, no exception
    wr.fig7_figure(LT=0.0)                   # singular: message, no exception
    panel = wr.fig7_panel()
    assert set(panel.kwargs) == set(wr.DEFAULTS)
    panel.children[0].value = 5e4
    panel.update()
