"""Slider panel for a planar description file (chapter 8).

The sliders change every section of a planar description (its height and
width) the way an engineer would by editing the file, and redraw what the
report shows: the compliance ellipse at the plate point and the deflections
under the file's load cases.  Nothing is computed here: the panel calls the
report's own validation, model building and analysis.
"""
from __future__ import annotations

import copy
import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Ellipse

from .. import display
from ..errors import InvalidParameterError
from ..report import analysis, build, schema
from ..player import Control, Panel
from ..plotting.planar import draw_mechanism, ellipse_axes
from ..report.display import draw_planar_ellipse
from ._base import numbers_html

__all__ = ["with_sections", "section_study", "section_figure", "section_panel"]


def with_sections(desc: dict, height: float, width: float) -> dict:
    """A copy of a validated planar description with every section resized.

    Parameters
    ----------
    desc : dict
        A planar description as returned by :func:`stiffkit.report.schema.load`.
    height, width : float
        New section height (in the plane) and width (out of the plane), m.

    Returns
    -------
    dict
    """
    if desc.get("kind") != "planar":
        raise InvalidParameterError("desc.kind", desc.get("kind"), "must be 'planar' for the section study")
    out = copy.deepcopy(desc)
    for section in out.get("sections", {}).values():
        section.update(height=height, width=width)
    for arm in out["arms"]:
        for link in arm["links"]:
            if isinstance(link, dict) and "height" in link:
                link.update(height=height, width=width)
    return out


def section_study(desc: dict, height: float, width: float) -> tuple:
    """Model and report results of ``desc`` with resized sections.

    Returns
    -------
    model : stiffkit.planar.Mechanism
    results : dict
        As :func:`stiffkit.report.analysis.planar`.
    """
    resized = with_sections(desc, height, width)
    model = build.build(resized)
    return model, analysis.planar(model, resized)


def section_figure(desc: dict, height_mm: float, width_mm: float):
    """Compliance ellipse and deflections of ``desc`` with the given section (mm).

    Returns
    -------
    matplotlib Figure
    """
    model, res = section_study(desc, height_mm * 1e-3, width_mm * 1e-3)
    fig = draw_planar_ellipse(model, res)
    fig.suptitle(f"section {height_mm:.0f} mm (in plane) x {width_mm:.0f} mm", fontsize=10)
    names = [d["name"] for d in res["deflections"]]
    twists = np.array([d["twist"] for d in res["deflections"]], float)
    fig2, ax = plt.subplots(figsize=(7, 2.6), layout="constrained")
    x = np.arange(len(names))
    for k, (label, scale, unit) in enumerate((("x", 1e6, "um"), ("y", 1e6, "um"), ("theta", 1e6, "urad"))):
        ax.bar(x + (k - 1) * 0.25, twists[:, k] * scale, width=0.25, label=f"{label} ({unit})")
    ax.set_xticks(x, names)
    ax.axhline(0, color="k", lw=0.6)
    ax.legend(fontsize=8)
    ax.set_title("deflection of the plate point under each load case of the file", fontsize=10)
    return fig, fig2


def _view(desc):
    """The panel's figure, built once at the file's own section: the mechanism (its links' width follows
    the section height), the ellipse and the bars are changed in place."""
    def view(fig):
        ax, bars = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        first = next(iter(desc["sections"].values())) if desc.get("sections") else desc["arms"][0]["links"][0]
        model, res = section_study(desc, float(first["height"]), float(first["width"]))
        before = set(ax.lines)
        draw_mechanism(model, ax, frames=False, labels=False, legend=False)
        links = [ln for ln in ax.lines if ln not in before and ln.get_zorder() == 1]   # the flexible links
        ax.set_adjustable("datalim")          # the axes box stays where the layout put it
        P = np.asarray(res["point"], float)
        ellipse = Ellipse(tuple(P), 0.0, 0.0, fill=False, lw=1.8, ec="tab:purple", label="deflection")
        ax.add_patch(ellipse)
        legend = ax.legend(fontsize=7, loc="upper left")
        key = legend.get_texts()[-1]                 # the ellipse: added last
        title = ax.set_title("", fontsize=10)
        names = [d["name"] for d in res["deflections"]]
        x = np.arange(len(names))
        groups = [bars.bar(x + (k - 1) * 0.25, np.zeros(len(names)), width=0.25, label=f"{label} ({unit})")
                  for k, (label, unit) in enumerate((("x", "µm"), ("y", "µm"), ("θ", "µrad")))]
        bars.set_xticks(x, names)
        bars.axhline(0, color="k", lw=0.6)
        bars.legend(fontsize=8)
        bars.set_title("deflection of P under each load case of the file", fontsize=10)

        def update(height_mm, width_mm):
            model, res = section_study(desc, height_mm * 1e-3, width_mm * 1e-3)
            for ln in links:                  # as draw_mechanism: width from the section height
                ln.set_linewidth(min(4 + 250 * height_mm * 1e-3, 12))
            e = res.get("ellipse")
            ellipse.set_visible(e is not None)
            legend.set_visible(e is not None)
            if e is not None:
                scale = 0.3 * (model.size() or 1.0) / e["semi_axes"][0]
                w, V = ellipse_axes(res["translational_compliance"])
                ellipse.set_width(2 * scale * w[0])
                ellipse.set_height(2 * scale * w[1])
                ellipse.set_angle(math.degrees(math.atan2(V[1, 0], V[0, 0])))
                key.set_text(f"deflection of P under {scale:.3g} N")
            ax.relim()
            ax.autoscale_view()
            title.set_text(f"compliance ellipse at P; section {height_mm:.0f} mm x {width_mm:.0f} mm")
            twists = np.array([d["twist"] for d in res["deflections"]], float)
            for k, group in enumerate(groups):
                for rect, v in zip(group, twists[:, k] * 1e6):
                    rect.set_height(v)
            bars.relim()
            bars.autoscale_view()
            tables = []
            if res["compliance"] is not None:
                tables.append(display.matrix(res["compliance"], kind="compliance", digits=4,
                                             caption="compliance C at P").html)
            rows = [[n] + list(t * 1e6) for n, t in zip(names, twists)]
            tables.append(display.table(rows, ["load case", "x", "y", "θ"], units=["", "µm", "µm", "µrad"],
                                        digits=4, caption="deflection of P").html)
            return numbers_html(tables)
        return update
    return view


def section_panel(path: str) -> Panel:
    """Sliders for the section of the planar description file at ``path``.

    Returns
    -------
    stiffkit.player.Panel
        ``.kwargs`` holds the current values (mm).
    """
    desc = schema.load(path)
    first = next(iter(desc["sections"].values())) if desc.get("sections") else desc["arms"][0]["links"][0]

    def control(name, label, value):
        return Control(name, label, float(value), 2.0, 30.0, 1.0, fmt=".0f",
                       frames=(4.0, 8.0, 12.0, 16.0, 22.0, 30.0))
    controls = (control("height_mm", "section height, in the plane (mm)", round(first["height"] * 1e3)),
                control("width_mm", "section width, out of the plane (mm)", round(first["width"] * 1e3)))
    return Panel(_view(desc), controls, figsize=(9.0, 3.6),
                 title="Section study of the description file")
