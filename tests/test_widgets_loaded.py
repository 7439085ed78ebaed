"""The load panel of chapter 10 (stiffkit.widgets.loaded): responds, full labels, the loaded engine's numbers."""
import re

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from stiffkit import loaded  # noqa: E402
from stiffkit.widgets import loaded as wl  # noqa: E402


@pytest.fixture(scope="module")
def panel():
    return wl.load_panel()


def test_panel_starts_at_defaults_and_responds(panel):
    assert panel.kwargs == {c.name: c.default for c in panel.controls}
    before = panel._image.value
    panel.children[0].value = 20.0                        # the force slider redraws
    assert panel.kwargs["force"] == 20.0
    assert panel._image.value != before
    panel.children[0].value = wl.DEFAULTS["force"]
    assert panel._image.value == before


def test_labels_in_full_with_units(panel):
    for w, c in zip(panel.children, panel.controls):
        assert w.description == c.label
        if c.options is None:
            assert re.search(r"\((kN|deg|N m/rad)[;)]", c.label), c.label


def test_state_is_the_loaded_engines():
    s = wl.load_state(2.0, -90.0)
    m = wl.load_model()
    w = np.array([0.0, -2000.0, 0.0])
    np.testing.assert_allclose(s["wrench"], w, atol=1e-9)
    KT = loaded.tangent_stiffness(m, w)
    np.testing.assert_allclose(s["KT"], KT, rtol=0, atol=1e-9 * np.abs(KT).max())
    assert 0.01 < s["change"] < 0.05                      # 2 kN changes K_tt by a few per cent
    zero = wl.load_state(0.0, -90.0)
    assert zero["change"] < 1e-9                          # no load: the linear stiffness


def test_free_plate_rotation_is_shown_as_exact_zeros():
    """The plate turns freely on the passive joints at P: K_T's third row and column are exact zeros (not
    round-off of the condensation), so the panel's table shows 0, not -5e-9 N m/rad."""
    from stiffkit import display
    for force in (0.0, 0.02, 2.0, 20.0):
        KT = wl.load_state(force, -90.0)["KT"]
        assert np.all(KT[2, :] == 0.0) and np.all(KT[:, 2] == 0.0)
        rows = [r.split() for r in display.matrix(KT, kind="stiffness", digits=4).text.splitlines()
                if r.startswith(("f_x", "f_y", "m_z"))]
        assert [r[-1] for r in rows] == ["0", "0", "0"] and rows[2][-3:] == ["0", "0", "0"], rows


def test_past_the_limit_load_says_so():
    s = wl.load_state(2.0, -90.0, case="II")              # the slender links fold near 1.5 kN
    assert s["KT"] is None and s["error"].startswith("LimitLoadError:") and "fold" in s["error"]
    html = wl._view(matplotlib.pyplot.figure())(force=2.0, case="II")
    assert "LimitLoadError" in html
    matplotlib.pyplot.close("all")


def test_a_force_past_a_known_limit_is_reported_as_the_solver_reports_it():
    """Past a limit load already found on the same ray the panel answers without a new solve: the same
    error, its load factor rescaled to the new force (the limit load itself is the same)."""
    wl._LIMITS.clear()
    first = wl.load_state(2.0, -90.0, case="III")             # solved: a fold
    f2 = float(re.search(r"load factor ([0-9.]+)", first["error"]).group(1))
    again = wl.load_state(4.0, -90.0, case="III")             # past the same limit: from the cache
    f4 = float(re.search(r"load factor ([0-9.]+)", again["error"]).group(1))
    assert again["KT"] is None and again["error"].startswith("LimitLoadError:") and "fold" in again["error"]
    assert abs(4.0 * f4 - 2.0 * f2) < 1e-3 * 2.0 * f2
    with pytest.raises(loaded.LimitLoadError) as exc:         # what a direct solve says at 4 kN
        loaded.equilibrium(wl.load_model("III"), wl.load_wrench(4.0, -90.0))
    assert abs(exc.value.factor - f4) < 2e-3 * f4
    below = wl.load_state(0.5 * 2.0 * f2, -90.0, case="III")  # below the limit: solved, an equilibrium
    assert below["error"] is None and below["KT"] is not None


def test_player_is_offline_and_has_every_slider(panel):
    html = panel.player()
    assert not re.search(r"https?://", html)
    assert html.count('type="range"') == len(panel.controls)
