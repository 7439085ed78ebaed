"""Slider panel for the two-arm spring model (chapter 1)."""
from __future__ import annotations

import ipywidgets as widgets
import matplotlib.pyplot as plt

from ..plotting.springs import draw_contributions, draw_two_arm_model

__all__ = ["DEFAULTS", "two_arm_figure", "two_arm_panel"]

#: default slider values (N/m for joints, m/N for links)
DEFAULTS = dict(k11=2.0, c12=0.5, k21=1.0, c22=0.25)


def two_arm_figure(k11: float, c12: float, k21: float, c22: float):
    """The spring model and the stiffness contributions side by side.

    Returns
    -------
    matplotlib Figure
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.5, 3.6), gridspec_kw=dict(width_ratios=[1.1, 1]))
    draw_two_arm_model(k11, c12, k21, c22, ax=left)
    draw_contributions(k11, c12, k21, c22, ax=right)
    fig.tight_layout()
    return fig


def _show(k11, c12, k21, c22):
    two_arm_figure(k11, c12, k21, c22)
    plt.show()


def two_arm_panel() -> widgets.interactive:
    """Sliders for k11, c12, k21, c22 redrawing the model and K.

    The sliders start at :data:`DEFAULTS`; moving a joint stiffness to 0
    makes that joint passive, moving a link compliance to 0 makes that link
    rigid.

    Returns
    -------
    ipywidgets.interactive
        Display it in a notebook; ``.kwargs`` holds the current values.
    """
    def slider(name, maximum, step):
        return widgets.FloatSlider(value=DEFAULTS[name], min=0.0, max=maximum, step=step,
                                   description=name, continuous_update=False, readout_format=".2f")
    return widgets.interactive(_show, k11=slider("k11", 5.0, 0.1), c12=slider("c12", 2.0, 0.05),
                               k21=slider("k21", 5.0, 0.1), c22=slider("c22", 2.0, 0.05))
