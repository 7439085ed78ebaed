"""The 3-PUU of Li & Xu (2008) in the spatial engine (stiffkit.papers.li_xu_spatial)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from stiffkit.errors import InvalidParameterError, UnreachableError
from stiffkit.fea.frame3d import scaled_error
from stiffkit.papers.li_xu_spatial import (axial_torsion_stiffness, closed_form_stiffness, leg_arms,
                                           leg_beam, leg_factors, puu_mechanism, spatial_stiffness)
from stiffkit.puu import PUU3

M = PUU3()
HOME = M.home()


def _pose(u):
    return HOME + 0.05 * np.asarray(u)      # inside the 0.1 m usable cube


@settings(max_examples=30, derandomize=True, deadline=None)
@given(u=st.tuples(*[st.floats(-1, 1)] * 3), section=st.sampled_from(["paper", "solid"]))
def test_engine_equals_its_closed_form(u, section):
    p = _pose(u)
    K = spatial_stiffness(M, p, section)
    assert scaled_error(closed_form_stiffness(M, p, section), K) < 1e-10
    assert scaled_error(closed_form_stiffness(M, p, section, bending=False),
                        axial_torsion_stiffness(M, p, section)) < 1e-10


@settings(max_examples=30, derandomize=True, deadline=None)
@given(u=st.tuples(*[st.floats(-1, 1)] * 3))
def test_li_xu_structure(u):
    """J^T chi J = sum t_a t_a^T / (kh^2 (kh C_i + C_l)) + t_c t_c^T / (kr C_t): what the chapter compares."""
    p = _pose(u)
    f = leg_factors(M, p)
    ca = f["kh"] ** 2 * (f["kh"] * M.C_drive + M.C_leg)
    cc = f["kr"] * M.C_torsion
    K = sum(np.outer(f["ta"][i], f["ta"][i]) / ca[i] + np.outer(f["tc"][i], f["tc"][i]) / cc[i]
            for i in range(3))
    assert scaled_error(K, M.stiffness(p)) < 1e-12


def test_home_agreement_with_li_xu():
    K = spatial_stiffness(M, HOME)
    KL = M.stiffness(HOME)
    # same zero pattern, same entries to < 0.5 % (translational/coupling) and < 3 % (K66)
    assert scaled_error(K, KL) < 5e-3
    big = np.abs(KL) > 1e-6 * np.abs(KL).max()
    rel = np.abs(K - KL)[big] / np.abs(KL)[big]
    assert rel.max() < 0.03
    assert np.all(np.abs(K[~big]) < 1e-6 * np.abs(KL).max())


def test_arms_follow_the_puu_geometry():
    arms = leg_arms(M, HOME)
    L = M.legs(HOME)
    for i, arm in enumerate(arms):
        np.testing.assert_allclose(arm.points[0], L["C"][i])
        np.testing.assert_allclose(arm.points[3], L["B"][i])
        np.testing.assert_allclose(arm.joints[0].axis, M.h[i])
        assert [j.passive for j in arm.joints] == [False, True, True, True, True]
        s3 = arm.joints[2].axis
        assert abs(s3 @ L["k"][i]) < 1e-12 and abs(s3 @ M.s2[i]) < 1e-12
    assert puu_mechanism(M, HOME).point.tolist() == HOME.tolist()


def test_sections():
    b = leg_beam(M, "paper")
    assert b.J == M.I_p and b.Iy == M.I_p / 2
    s = leg_beam(M, "solid")
    assert math.isclose(s.Iy, M.A**2 / (4 * math.pi)) and math.isclose(s.J, 2 * s.Iy)
    assert math.isclose(s.Iy, M.I_p, rel_tol=2e-3)      # the printed I_p is pi d^4/64 of this rod
    with pytest.raises(InvalidParameterError, match="section"):
        leg_beam(M, "hollow")


def test_out_of_reach():
    with pytest.raises(UnreachableError):
        spatial_stiffness(M, HOME + np.array([0.0, 0.0, 0.5]))


def test_widget_state_and_figure():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from stiffkit.widgets.spatial import models_figure, models_panel, models_state
    s = models_state(16.0, 0.3, n=3)
    assert s["li_xu"].shape == (3, 3) and np.all(s["spatial"] <= s["li_xu"] * (1 + 1e-9))
    fig = models_figure(16.0, 0.3, n=3)
    assert len(fig.axes) >= 3
    plt.close(fig)
    panel = models_panel()
    assert set(panel.kwargs) == {"diameter_mm", "length"}
    plt.close("all")


def test_drawing():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from stiffkit.plotting.spatial import draw_mechanism_3d
    ax = draw_mechanism_3d(puu_mechanism(M, HOME))
    assert ax.get_xlabel() == "x (m)"
    plt.close("all")
