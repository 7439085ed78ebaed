"""The chapter 8 slider panel: resized sections through the report's own pipeline."""
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from stiffkit import InvalidParameterError  # noqa: E402
from stiffkit.report import schema  # noqa: E402
from stiffkit.widgets.report import section_figure, section_panel, section_study, with_sections  # noqa: E402

FIG5 = Path(__file__).resolve().parents[1] / "examples" / "fig5-nagai-liu.yaml"


def test_default_section_reproduces_the_planar_engine():
    from stiffkit.papers import nagai_liu as nl

    desc = schema.load(FIG5)
    _, res = section_study(desc, 0.016, 0.012)
    C = nl.fig5_mechanism(nl.section("I")).compliance()
    np.testing.assert_allclose(res["compliance"], C, rtol=1e-9, atol=1e-12 * np.abs(C).max())


def test_compliance_scales_inversely_with_width():
    desc = schema.load(FIG5)
    _, a = section_study(desc, 0.016, 0.012)
    _, b = section_study(desc, 0.016, 0.006)
    # A = h w and I = w h^3 / 12 are both proportional to w: every link compliance, hence the
    # whole compliance of this all-rigid-joint mechanism, doubles when the width halves
    np.testing.assert_allclose(np.array(b["compliance"]), 2 * np.array(a["compliance"]), rtol=1e-9,
                               atol=1e-12 * np.abs(a["compliance"]).max())


def test_panel_and_figure():
    panel = section_panel(str(FIG5))
    assert panel.kwargs == {"height_mm": 16.0, "width_mm": 12.0}
    fig, bars = section_figure(schema.load(FIG5), 10, 12)
    assert len(fig.axes) == 2 and len(bars.axes) == 1


def test_non_planar_description_is_refused():
    with pytest.raises(InvalidParameterError, match="desc.kind"):
        with_sections({"kind": "puu3"}, 0.01, 0.01)
