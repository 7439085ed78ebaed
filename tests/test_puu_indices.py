"""Tests of stiffkit.indices, stiffkit.plotting.puu and stiffkit.widgets.puu (3-PUU chapter)."""
import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from stiffkit import indices as ix  # noqa: E402
from stiffkit.errors import InvalidParameterError, UnreachableError  # noqa: E402
from stiffkit.puu import PUU3  # noqa: E402

M = PUU3()


def test_usable_cube_is_51_cubed_centred_at_home():
    C = M.usable_cube()
    assert C.shape == (51, 51, 51, 3)
    np.testing.assert_allclose(C[25, 25, 25], M.home(), atol=1e-15)
    np.testing.assert_allclose(C[1, 0, 0] - C[0, 0, 0], [0.002, 0, 0], atol=1e-15)
    assert M.within_limits(C).all()


def test_extremes_variants():
    P = M.usable_cube(0.1, 0.025).reshape(-1, 3)
    K = M.stiffness(P)
    np.testing.assert_allclose(ix.extremes(M, P, "translational"),
                               np.linalg.eigvalsh(K[:, :3, :3])[:, [0, -1]], rtol=1e-12)
    np.testing.assert_allclose(ix.extremes(M, P, "K"), np.linalg.eigvalsh(K)[:, [0, -1]], rtol=1e-9)
    C = np.linalg.inv(K)[:, :3, :3]
    np.testing.assert_allclose(ix.extremes(M, P, "force"), 1 / np.linalg.eigvalsh(C)[:, [-1, 0]], rtol=1e-8)
    with pytest.raises(InvalidParameterError, match="^variant = "):
        ix.extremes(M, P, "full")


def test_eigen_map_nan_outside_and_symmetric():
    em = ix.eigen_map(M, M.home()[2], half=0.15, n=41)
    assert em["min"].shape == (41, 41)
    ok = M.within_limits(ix.section_grid(M.home()[2], 0.15, 41))
    np.testing.assert_array_equal(np.isfinite(em["min"]), ok)
    # symmetric about the x-axis (y -> -y mirrors the machine for theta = 0)
    np.testing.assert_allclose(em["min"], em["min"][:, ::-1], rtol=1e-9)
    # the highest minimum stiffness is at the centre
    assert np.nanargmax(em["min"]) == np.ravel_multi_index((20, 20), (41, 41))


def test_global_extremes_and_sweep():
    lo, hi = ix.global_extremes(M, step=0.01)
    E = M.eigen_extremes(M.usable_cube(0.1, 0.01))
    assert lo == np.nanmin(E[..., 0]) and hi == np.nanmax(E[..., 1])
    vals = np.radians([0.0, 30, 45, 89.999])
    S = ix.design_sweep("alpha", vals, step=0.025, progress=False)
    assert np.isnan(S[0]).all()                  # alpha = 0 is not a valid design
    np.testing.assert_allclose(S[2], ix.global_extremes(M, step=0.025))


def test_sweep_progress_bar(capsys):
    S = ix.design_sweep("l", [0.3, 0.35], step=0.025, progress=True)
    assert S.shape == (2, 2) and np.isfinite(S).all()


def test_workspace_and_trajectory():
    W = ix.workspace(M, step=0.01)
    assert not W["touches_box"]
    assert 0.003 < W["volume"] < 0.01
    assert M.within_limits(W["boundary"]).all()
    t, P = ix.plane_trajectory(M.home(), 0.05, 41)
    assert P.shape == (41, 3) and np.allclose(P[:, 0], 0)
    np.testing.assert_allclose(np.linalg.norm(P - M.home(), axis=1), 0.05)


def test_displacement_under_fx_is_along_x_and_about_y_at_home():
    dX = M.displacement(M.home(), [20.0, 0, 0, 0, 0, 0])
    assert dX[0] > 0 and abs(dX[1]) < 1e-12 and abs(dX[2]) < 1e-12
    assert abs(dX[4]) > 10 * max(abs(dX[3]), abs(dX[5]))


def test_figures_draw():
    from stiffkit.plotting import puu as pp
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    pp.draw_machine(M, M.home() + [0.03, 0.0, 0.02], ax=ax)
    with pytest.raises(UnreachableError):
        pp.draw_machine(M, [0, 0, 1.0])
    W = ix.workspace(M, step=0.02)
    pp.plot_workspace_3d(W["boundary"], cube=np.array([M.home() - 0.05, M.home() + 0.05]))
    pp.plot_workspace_sections(M, [M.home()[2]], n=21)
    pp.plot_eigen_maps(ix.eigen_map(M, M.home()[2], n=21))
    vals = np.radians([30.0, 45, 60])
    pp.plot_sweeps({"alpha": (vals, ix.design_sweep("alpha", vals, step=0.05))}, {"alpha": M.alpha})
    t, P = ix.plane_trajectory(M.home(), 0.04, 11)
    pp.plot_trajectory(P, M, n=21)
    pp.plot_displacements(t, M.displacement(P, [20.0, 0, 0, 0, 0, 0]))
    plt.close("all")


def test_widget_panel_without_kernel():
    from stiffkit.widgets import puu as wp
    panel = wp.map_panel(n=11)
    assert set(panel.kwargs) == {"alpha", "theta", "b", "l", "dz"}
    assert panel.kwargs["alpha"] == 45.0
    st = wp.map_state(n=11, cube_step=0.05)
    assert st["map"]["min"].shape == (11, 11)
    fig = wp.map_figure(alpha=0.0, n=11)         # invalid design: a message, no exception
    assert "alpha" in fig.axes[0].texts[0].get_text()
    plt.close("all")
    panel.children[0].value = 30.0               # moving a slider recomputes
    assert panel.kwargs["alpha"] == 30.0
    plt.close("all")
