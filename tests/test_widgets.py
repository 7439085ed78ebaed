"""Every chapter's slider panel: constructs without a kernel, responds, full labels, frame budget per page."""
import dataclasses
import json
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

from stiffkit.player import frame_grid  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
#: budget of precomputed frames per chapter page (issue 12 item 4)
BUDGET = 3_000_000


def _panels():
    from stiffkit.widgets import fea, planar, puu, redundancy, report, screws, spatial, springs
    return {
        "01": [springs.two_arm_panel],
        "02": [planar.fig5_panel],
        "03": [fea.section_panel],
        "04": [redundancy.fig7_panel],
        "05": [puu.map_panel],
        "06": [screws.screw_panel],
        "07": [spatial.models_panel],
        "08": [lambda: report.section_panel(str(ROOT / "examples" / "fig5-nagai-liu.yaml"))],
    }


PANELS = [(ch, k) for ch, fs in _panels().items() for k in range(len(fs))]


@pytest.fixture(scope="module")
def built():
    """Each panel once, with its player (the expensive part: rendered once for all tests)."""
    return {(ch, k): f() for ch, fs in _panels().items() for k, f in enumerate(fs)}


@pytest.mark.parametrize("key", PANELS, ids=[f"ch{c}-{k}" for c, k in PANELS])
def test_panel_starts_at_defaults_and_responds(built, key):
    panel = built[key]
    assert panel.kwargs == {c.name: c.default for c in panel.controls}
    before = panel._image.value
    first = panel.controls[0]
    values = first.player_values()
    other = values[-1] if values[-1] != first.default else values[0]
    panel.children[0].value = other                       # moving the first control redraws
    assert panel.kwargs[first.name] == other
    assert panel._image.value != before
    panel.children[0].value = first.default
    assert panel._image.value == before                   # and the default comes back identically


@pytest.mark.parametrize("key", PANELS, ids=[f"ch{c}-{k}" for c, k in PANELS])
def test_labels_in_full_with_units(built, key):
    panel = built[key]
    for w, c in zip(panel.children, panel.controls):
        assert w.description == c.label
        if c.options is None or tuple(c.options) != (False, True):
            assert w.style.description_width == "initial"  # ipywidgets shows the whole label
        if c.options is None and not c.is_int:              # a count (elements) has no unit
            assert re.search(r"\((mm|m|deg|N/m|m/N|N m/rad)[;)]", c.label), c.label


def _coarse(panel):
    """The panel's controls with each slider at its default and its farthest end only (one choice besides the
    default), and the grid limit that keeps the panel's mode: the same frame logic, a few frames."""
    controls = []
    for c in panel.controls:
        if c.options is not None:
            other = next(o for o in reversed(c.options) if o != c.default)
            controls.append(dataclasses.replace(c, options=(c.default, other)))
        else:
            far = c.max if abs(c.max - c.default) >= abs(c.min - c.default) else c.min
            controls.append(dataclasses.replace(c, frames=(far,)))
    one = frame_grid(panel.controls, panel.grid_limit).mode == "one-at-a-time"
    return tuple(controls), (1 if one else panel.grid_limit)


def _frame_bytes(html):
    return [len(m) for m in re.findall(r'"data:image/[a-z]+;base64,[^"]*"', html)]


def test_players_render_offline_every_slider_moves_and_budget_estimate(built):
    """Each chapter's player rendered for real (player format and resolution) on a coarse grid: every slider
    at its farthest end changes the frame or its numbers; the page's full player, estimated from its largest
    rendered frame, stays within the budget.  The budget is checked exactly on the built pages by the browser
    check (rule ``budget`` of tools/browser/rules.mjs), which sees every player of the page."""
    pages = {}
    for (ch, k), panel in built.items():
        full = frame_grid(panel.controls, panel.grid_limit)
        saved = panel.controls, panel.grid_limit, panel._player
        panel.controls, panel.grid_limit = _coarse(panel)
        try:
            grid = frame_grid(panel.controls, panel.grid_limit)
            assert grid.mode == full.mode
            html = panel.player()
        finally:
            panel.controls, panel.grid_limit, panel._player = saved
        assert f"Precomputed: {len(grid.frames)} frames" in html
        assert not re.search(r"https?://", html)
        assert html.count('type="range"') == len(panel.controls)
        d = json.loads(re.search(r"D=(\{.*?\});\n", html, re.S).group(1))
        f0 = grid.frames.index(grid.defaults)
        for i, c in enumerate(panel.controls):             # each slider (or choice) alone at its other value
            f = list(grid.defaults)
            f[i] = 1 - grid.defaults[i]
            m = d["key"][",".join(map(str, f))]
            moved = d["frame_image"][m] != d["frame_image"][f0] or (
                d["numbers"] is not None and d["numbers"][m] != d["numbers"][f0])
            assert moved, f"chapter {ch}: {c.name} at {grid.values[i][f[i]]} changes neither the frame nor the numbers"
        frames = _frame_bytes(html)
        pages[ch] = pages.get(ch, 0) + max(frames) * (len(full.frames) + 1)   # + the <img> of the default frame
    assert panel.kwargs == {c.name: c.default for c in panel.controls}        # the live state is back
    for ch, size in pages.items():
        assert size <= BUDGET, f"chapter {ch}: about {size} bytes of frames"


def test_static_figures_still_work():
    import matplotlib.pyplot as plt
    from stiffkit.widgets import fea, planar, puu, redundancy, screws, spatial, springs
    figs = [springs.two_arm_figure(**springs.DEFAULTS), planar.fig5_figure(), fea.section_figure(),
            redundancy.fig7_figure(), puu.map_figure(n=11), screws.screw_figure(None), spatial.models_figure(n=5)]
    assert all(len(f.axes) >= 1 for f in figs)
    assert "alpha" in puu.map_figure(alpha=0.0, n=11).axes[0].texts[0].get_text()   # invalid design
    plt.close("all")


def test_spatial_panel_uses_the_engine_result():
    import numpy as np
    from stiffkit.papers.li_xu_spatial import spatial_stiffness
    from stiffkit.spatial import Beam
    from stiffkit.widgets.spatial import models_state
    s = models_state(20.0, 0.35, n=3)
    m = s["machine"]
    p = np.array([s["x"][0], s["y"][2], s["home"][2]])
    K = spatial_stiffness(m, p, beam=Beam.circular(m.E, m.G, 0.020))
    assert s["spatial"][0, 2] == pytest.approx(np.linalg.eigvalsh(K)[0], rel=1e-9)


def test_puu_panel_global_indices_over_the_full_cube():
    from stiffkit.indices import global_extremes
    from stiffkit.puu import PUU3
    from stiffkit.widgets.puu import CUBE_STEP, map_state
    assert round(0.1 / CUBE_STEP) + 1 == 51                # 51^3 poses
    st = map_state(n=5)
    assert st["global"] == global_extremes(PUU3(), step=0.002)
