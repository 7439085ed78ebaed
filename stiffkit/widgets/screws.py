"""Slider panel: where the centre of stiffness of the 3-PUU goes (chapter 6).

Thin: it calls :meth:`stiffkit.puu.PUU3.stiffness`,
:func:`stiffkit.screws.eigenscrews`, :func:`stiffkit.screws.centre_of_stiffness`,
:func:`stiffkit.screws.compliant_axes` and the drawing of
:mod:`stiffkit.plotting.screws`.
"""
from __future__ import annotations

from typing import Any

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..errors import StiffkitError
from ..plotting.screws import draw_screw_springs
from ..screws import centre_of_stiffness, compliant_axes, eigenscrews

__all__ = ["DEFAULTS", "screw_state", "screw_figure", "screw_panel"]

#: default slider values: platform offset from home (m)
DEFAULTS = dict(dx=0.0, dy=0.0, dz=0.0)
#: half range of each slider (m): the usable cube of Li & Xu §4.1 has edge 0.1 m
HALF_RANGE = 0.05


def _machine(machine: Any):
    if machine is None:
        from ..puu import PUU3
        machine = PUU3()
    return machine


def screw_state(machine: Any = None, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> dict:
    """Everything the panel shows, for a platform at ``home + (dx, dy, dz)``.

    Returns
    -------
    dict
        ``p`` (3,) platform centre (m, base frame); ``K`` (6, 6); ``screws``
        (:class:`~stiffkit.screws.Eigenscrews`); ``centre`` (3,) offset of the
        centre of stiffness from P (m); ``axes`` list of
        :class:`~stiffkit.screws.CompliantAxis`; ``platform`` (3, 3) joint
        points B_i.  Raises what ``machine.stiffness`` raises out of reach.
    """
    m = _machine(machine)
    p = m.home() + np.array([dx, dy, dz], dtype=float)
    K = m.stiffness(p)
    return dict(p=p, K=K, screws=eigenscrews(K), centre=centre_of_stiffness(K),
                axes=compliant_axes(K, detail=True), platform=m.legs(p)["B"])


def screw_figure(machine: Any = None, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0):
    """The six screw springs at a pose (3-D) and the centre of stiffness seen from above.

    Returns
    -------
    matplotlib Figure
    """
    m = _machine(machine)
    fig = plt.figure(figsize=(11.5, 4.8))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    top = fig.add_subplot(1, 2, 2)
    try:
        st = screw_state(m, dx, dy, dz)
    except StiffkitError as exc:
        ax3.set_axis_off()
        top.set_axis_off()
        top.text(0.5, 0.5, f"no stiffness at this pose:\n{exc}", ha="center", va="center", wrap=True)
        return fig
    p, c = st["p"], st["centre"]
    draw_screw_springs(st["screws"], origin=p, ax=ax3, outlines=[st["platform"]], legend=False,
                       half_length=0.07)
    B = np.vstack([st["platform"], st["platform"][:1]])
    top.plot(B[:, 0], B[:, 1], color="0.55", lw=1.5, label="platform $B_1B_2B_3$")
    top.plot(*p[:2], "ko", label="platform centre P")
    top.plot(p[0] + c[0], p[1] + c[1], "k*", ms=12, label="centre of stiffness")
    top.plot([0], [0], "+", color="0.3", ms=12, label="z-axis")
    n_axes = len(st["axes"])
    vertical = any(abs(a.direction[2]) > 1 - 1e-9 for a in st["axes"])
    cm = np.round(1e3 * c, 2) + 0.0
    top.set_title(f"centre - P = ({cm[0]:+.2f}, {cm[1]:+.2f}, {cm[2]:+.2f}) mm\n"
                  f"compliant-axis directions found: {n_axes}"
                  + (" (incl. vertical)" if vertical else ""), fontsize=10)
    lim = 0.12 + HALF_RANGE
    top.set_xlim(-lim, lim)
    top.set_ylim(-lim, lim)
    top.set_aspect("equal")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    return fig


def screw_panel(machine: Any = None) -> widgets.interactive:
    """Sliders for the platform offset (dx, dy, dz) from home, redrawing :func:`screw_figure`.

    The sliders start at :data:`DEFAULTS` and span the usable cube
    (+-0.05 m, Li & Xu §4.1).

    Returns
    -------
    ipywidgets.interactive
        Display it in a notebook; ``.kwargs`` holds the current values.
    """
    m = _machine(machine)

    def show(dx, dy, dz):
        screw_figure(m, dx, dy, dz)
        plt.show()

    def slider(name):
        return widgets.FloatSlider(value=DEFAULTS[name], min=-HALF_RANGE, max=HALF_RANGE, step=0.005,
                                   description=f"{name} (m)", continuous_update=False,
                                   readout_format=".3f")
    return widgets.interactive(show, dx=slider("dx"), dy=slider("dy"), dz=slider("dz"))
