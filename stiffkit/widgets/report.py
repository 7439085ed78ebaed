"""Slider panel for a planar description file (chapter 8).

The sliders change every section of a planar description (its height and
width) the way an engineer would by editing the file, and redraw what the
report shows: the compliance ellipse at the plate point and the deflections
under the file's load cases.  Nothing is computed here: the panel calls the
report's own validation, model building and analysis.
"""
from __future__ import annotations

import copy

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..errors import InvalidParameterError
from ..report import analysis, build, schema
from ..report.display import draw_planar_ellipse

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


def section_panel(path: str) -> widgets.interactive:
    """Sliders for the section of the planar description file at ``path``.

    Returns
    -------
    ipywidgets.interactive
    """
    desc = schema.load(path)
    first = next(iter(desc["sections"].values())) if desc.get("sections") else desc["arms"][0]["links"][0]

    def show(height_mm, width_mm):
        section_figure(desc, height_mm, width_mm)
        plt.show()

    def slider(name, value):
        return widgets.FloatSlider(value=value, min=2.0, max=30.0, step=1.0, description=name,
                                   continuous_update=False, readout_format=".0f")
    return widgets.interactive(show, height_mm=slider("height (mm)", round(first["height"] * 1e3)),
                               width_mm=slider("width (mm)", round(first["width"] * 1e3)))
