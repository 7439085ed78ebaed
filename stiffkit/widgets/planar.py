"""Slider panel for the Fig. 5 mechanism of Nagai & Liu (chapter 2).

Thin: it builds the mechanism with :func:`stiffkit.papers.nagai_liu.fig5_mechanism`,
asks the planar engine for its stiffness and draws with
:mod:`stiffkit.plotting.planar`.
"""
from __future__ import annotations

import math

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..errors import SingularStiffnessError
from ..papers import nagai_liu as nl
from ..planar import Beam
from ..plotting.planar import draw_compliance_ellipse, draw_mechanism, ellipse_axes, matrix_text

__all__ = ["DEFAULTS", "fig5_model", "fig5_figure", "fig5_panel"]

#: default slider values: lengths and section in mm, joint stiffnesses in N*m/rad
#: (0 = passive).  Fig. 5 with active joints 11 and 21, section of case I.
DEFAULTS = dict(L11=100.0, L12=120.0, L21=100.0, L22=120.0, height=16.0, width=12.0,
                K11=2.0e4, K12=0.0, K13=0.0, K21=2.0e4, K22=0.0, K23=0.0)


def fig5_model(L11, L12, L21, L22, height, width, K11, K12, K13, K21, K22, K23):
    """The Fig. 5 mechanism for slider values (mm, N*m/rad; E of Table I)."""
    beam = Beam.rectangular(nl.E, height * 1e-3, width * 1e-3)
    lengths = (L11 * 1e-3, L12 * 1e-3, L21 * 1e-3, L22 * 1e-3)
    return nl.fig5_mechanism(beam, [K11, K12, K13, K21, K22, K23], lengths)


def fig5_figure(**values):
    """Mechanism with its compliance ellipse at P, and the stiffness matrix as text.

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
    mech = fig5_model(**v)
    K = mech.stiffness()
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.5, 4.2),
                                      gridspec_kw=dict(width_ratios=[1.25, 1]))
    draw_mechanism(mech, ax=left, legend=True)
    right.axis("off")
    text = "stiffness K at P (N/m, N, N m/rad):\n" + matrix_text(K)
    try:
        Ct = mech.translational_compliance()
        w, _ = ellipse_axes(Ct)
        scale = 0.35 * mech.size() / w[0]
        draw_compliance_ellipse(Ct, center=mech.point, scale=scale, ax=left, ec="tab:purple",
                                label=f"compliance ellipse (x{scale:.2g} N)")
        left.legend(fontsize=7, loc="best", framealpha=0.85)
        text += ("\n\ntranslational compliance at P (m/N):\n" + matrix_text(Ct)
                 + f"\nsemi-axes: {w[0]:.4g}, {w[1]:.4g} m/N")
    except SingularStiffnessError:
        text += "\n\nno translational compliance: a force at P meets no stiffness"
    try:
        C = mech.compliance()
        text += "\n\ncompliance C at P:\n" + matrix_text(C)
    except SingularStiffnessError:
        text += "\n\nK is singular: the plate turns freely\n(no 3x3 compliance)"
    right.text(0.0, 1.0, text, family="monospace", fontsize=8, va="top", transform=right.transAxes)
    fig.tight_layout()
    return fig


def _show(**values):
    fig5_figure(**values)
    plt.show()


def fig5_panel() -> widgets.interactive:
    """Sliders for link lengths, section height and width and the six joint stiffnesses.

    Moving a joint stiffness to 0 makes the joint passive.  Returns an
    ``ipywidgets.interactive`` (``.kwargs`` holds the values; calling
    ``.update()`` redraws), so it can be tested without a kernel.
    """
    def length(name):
        return widgets.FloatSlider(value=DEFAULTS[name], min=40.0, max=200.0, step=5.0,
                                   description=f"{name} (mm)", continuous_update=False)

    def dim(name, lo, hi):
        return widgets.FloatSlider(value=DEFAULTS[name], min=lo, max=hi, step=0.5,
                                   description=f"{name} (mm)", continuous_update=False)

    def joint(name):
        return widgets.FloatSlider(value=DEFAULTS[name], min=0.0, max=1.0e5, step=1.0e3,
                                   description=f"{name} (Nm/rad)", continuous_update=False,
                                   readout_format=".0f")

    kw = {n: length(n) for n in ("L11", "L12", "L21", "L22")}
    kw["height"] = dim("height", 2.0, 30.0)
    kw["width"] = dim("width", 2.0, 30.0)
    kw.update({n: joint(n) for n in ("K11", "K12", "K13", "K21", "K22", "K23")})
    return widgets.interactive(_show, **kw)
