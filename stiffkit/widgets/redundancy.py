"""Slider panel for the force-redundant mechanism of Nagai & Liu §V (Fig. 7, chapter 4).

Thin: it builds the mechanism with
:func:`stiffkit.papers.nagai_liu_redundant.fig7_mechanism_at`, asks the planar
engine (flexible links) or the joint-space method (rigid links) for the
stiffness and draws with :mod:`stiffkit.plotting.redundancy`.
"""
from __future__ import annotations

import math

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from .. import jointspace
from ..errors import SingularStiffnessError, UnreachableError
from ..papers import nagai_liu_redundant as nr
from ..plotting.redundancy import draw_fig7, draw_stiffness_ellipse, matrix_lines, stiffness_ellipse_axes

__all__ = ["DEFAULTS", "fig7_model", "fig7_figure", "fig7_panel"]

#: default slider values: actuator stiffnesses N*m/rad, L_T and plate position mm, phi deg.
DEFAULTS = dict(K11=2.0e4, K12=2.0e4, K21=2.0e4, K22=2.0e4, LT=80.0, x=0.0, y=0.0, phi=0.0,
                flexible=False)


def fig7_model(K11, K12, K21, K22, LT, x, y, phi, flexible):
    """The Fig. 7 mechanism for slider values (bases fixed at the paper's pose for this ``L_T``)."""
    links = nr.nominal_beam() if flexible else None
    return nr.fig7_mechanism_at((x * 1e-3, y * 1e-3), math.radians(phi),
                                lengths=(nr.NOMINAL["L1"], nr.NOMINAL["L2"], LT * 1e-3),
                                joints=(K11, K12, K21, K22), links=links)


def fig7_figure(**values):
    """Mechanism with its stiffness ellipse at ``P``, and the stiffness matrix as text.

    Parameters
    ----------
    **values
        Any of :data:`DEFAULTS` (missing ones take the default).

    Returns
    -------
    matplotlib Figure
    """
    v = dict(DEFAULTS)
    v.update(values)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.4),
                                      gridspec_kw=dict(width_ratios=[1.2, 1]))
    right.axis("off")
    try:
        mech = fig7_model(**v)
    except UnreachableError as exc:
        left.axis("off")
        right.text(0.0, 1.0, f"pose out of reach:\n{exc}", fontsize=9, va="top", wrap=True,
                   transform=right.transAxes)
        return fig
    draw_fig7(mech, ax=left, legend=False)
    K = mech.stiffness() if v["flexible"] else jointspace.stiffness(mech)
    how = ("planar engine, flexible links (16 x 12 mm steel)" if v["flexible"]
           else "K = J^T K_q J, rigid links")
    text = f"stiffness K at P ({how}):\n" + matrix_lines(K)
    w, _ = stiffness_ellipse_axes(K)
    if w[0] > 0:
        scale = 0.3 * mech.size() / w[0]
        draw_stiffness_ellipse(K, center=mech.point, scale=scale, ax=left, axes_lines=True,
                               label="stiffness ellipse of $K_{tt}$")
        left.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), framealpha=0.85)
    text += f"\n\neigenvalues of K_tt: {w[0]:.4g}, {w[1]:.4g} N/m"
    try:
        C = jointspace.compliance(mech) if not v["flexible"] else mech.compliance()
        text += f"\ncompliance C_33: {C[2, 2]:.4g} rad/(N m)"
    except SingularStiffnessError:
        text += "\nK is singular: the plate has a free motion"
    right.text(0.0, 0.62, text, family="monospace", fontsize=8, va="top", transform=right.transAxes)
    fig.tight_layout()
    return fig


def _show(**values):
    fig7_figure(**values)
    plt.show()


def fig7_panel() -> widgets.interactive:
    """Sliders for the four actuator stiffnesses, ``L_T`` and the plate pose; a checkbox for flexible links.

    Returns an ``ipywidgets.interactive`` (``.kwargs`` holds the values;
    ``.update()`` redraws), testable without a kernel.
    """
    def joint(name):
        return widgets.FloatSlider(value=DEFAULTS[name], min=0.0, max=1.0e5, step=1.0e3,
                                   description=f"{name} (Nm/rad)", continuous_update=False,
                                   readout_format=".0f")

    kw = {n: joint(n) for n in ("K11", "K12", "K21", "K22")}
    kw["LT"] = widgets.FloatSlider(value=DEFAULTS["LT"], min=0.0, max=160.0, step=5.0,
                                   description="L_T (mm)", continuous_update=False)
    kw["x"] = widgets.FloatSlider(value=DEFAULTS["x"], min=-40.0, max=40.0, step=2.0,
                                  description="x_P (mm)", continuous_update=False)
    kw["y"] = widgets.FloatSlider(value=DEFAULTS["y"], min=-40.0, max=40.0, step=2.0,
                                  description="y_P (mm)", continuous_update=False)
    kw["phi"] = widgets.FloatSlider(value=DEFAULTS["phi"], min=-45.0, max=45.0, step=1.0,
                                    description="phi (deg)", continuous_update=False)
    kw["flexible"] = widgets.Checkbox(value=DEFAULTS["flexible"], description="flexible links")
    return widgets.interactive(_show, **kw)
