"""Drawings and the slider panel of chapter 6 (no kernel needed)."""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from stiffkit.errors import InvalidParameterError  # noqa: E402
from stiffkit.plotting.screws import draw_centre_section, draw_screw_springs, helix  # noqa: E402
from stiffkit.screws import eigenscrews  # noqa: E402
from stiffkit.widgets.screws import DEFAULTS, screw_figure, screw_panel, screw_state  # noqa: E402


@pytest.mark.parametrize("right", [True, False])
def test_helix_handedness(right):
    n = np.array([0.0, 0.0, 1.0])
    pts = helix([0, 0, 0], n, length=1.0, radius=0.1, turns=2, right_handed=right)
    d = np.diff(pts, axis=0)
    # right-handed: turning counter-clockwise about n while advancing along n
    turning = (pts[:-1, 0] * d[:, 1] - pts[:-1, 1] * d[:, 0]).sum()
    assert np.all(d[:, 2] > 0)
    assert (turning > 0) == right
    np.testing.assert_allclose(np.linalg.norm(pts[:, :2], axis=1), 0.1)


def test_helix_bad_input():
    with pytest.raises(InvalidParameterError, match="radius"):
        helix([0, 0, 0], [0, 0, 1], length=1.0, radius=-1.0)


def test_draw_screw_springs():
    K = np.diag([9e7, 9e7, 2e8, 6e2, 6e2, 1.3e3])
    ax = draw_screw_springs(eigenscrews(K), origin=[0, 0, -0.2], outlines=[np.eye(3) * 0.1])
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(labels) == 7 and "right" in labels[0] and "left" in labels[1]
    plt.close("all")
    ax = draw_screw_springs(K, legend=False, centre=False)
    assert ax.get_legend() is None
    plt.close("all")


def test_draw_centre_section():
    X, Y = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 4))
    off = np.zeros(X.shape + (2,))
    ax = draw_centre_section(X, Y, off, colour=X, colour_label="x", every=2)
    assert ax.get_xlabel() == "x (m)"
    plt.close("all")
    with pytest.raises(InvalidParameterError, match="every"):
        draw_centre_section(X, Y, off, every=0)
    plt.close("all")


def test_panel_defaults_and_state():
    w = screw_panel()
    assert w.kwargs == DEFAULTS
    st = screw_state(None, **DEFAULTS)
    np.testing.assert_allclose(st["centre"], [0, 0, -0.1118034], atol=1e-6)
    assert len(st["axes"]) == 3


def test_figure_at_and_beyond_reach():
    fig = screw_figure(None, 0.02, -0.01, 0.0)
    assert len(fig.axes) == 2
    plt.close(fig)
    fig = screw_figure(None, 0.0, 0.0, 5.0)            # far out of reach: a message, not an error
    assert "no stiffness" in fig.axes[1].texts[0].get_text()
    plt.close(fig)
