"""Slider panel: where the centre of stiffness of the 3-PUU goes (chapter 6).

Thin: it calls :meth:`stiffkit.puu.PUU3.stiffness`,
:func:`stiffkit.screws.eigenscrews`, :func:`stiffkit.screws.centre_of_stiffness`,
:func:`stiffkit.screws.compliant_axes` and the drawing of
:mod:`stiffkit.plotting.screws` (its geometry, drawn in place: the artists are built once
and moved at each step).
"""
from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.ticker import MaxNLocator

from .. import display
from ..errors import StiffkitError
from ..player import Control, Panel
from ..plotting.screws import SPRING_COLOURS, screw_spring_geometry
from ..screws import centre_of_stiffness, compliant_axes, eigenscrews
from ._base import view_figure

__all__ = ["DEFAULTS", "CONTROLS", "screw_state", "screw_figure", "screw_panel"]

#: default slider values: platform offset from home (m)
DEFAULTS = dict(dx=0.0, dy=0.0, dz=0.0)
#: half range of each slider (m): the usable cube of Li & Xu §4.1 has edge 0.1 m
HALF_RANGE = 0.05
#: the sliders, with full labels and units
CONTROLS = tuple(Control(n, f"platform offset {n} from home (m)", DEFAULTS[n], -HALF_RANGE, HALF_RANGE, 0.005,
                         fmt=".3f", frames=(-0.05, -0.025, 0.0, 0.025, 0.05)) for n in ("dx", "dy", "dz"))
FIGSIZE = (9.5, 4.2)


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


def _view(machine):
    """The panel's figure, built once; the update moves the springs, points and texts (no clearing)."""
    m = _machine(machine)

    def view(fig):
        ax3, top = fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2)
        outline3, = ax3.plot([], [], [], color="0.55", lw=1.5)
        springs = []
        for col in SPRING_COLOURS:                   # as draw_screw_springs: axis, helix, r_i
            springs.append((ax3.plot([], [], [], color=col, lw=1.2, alpha=0.8)[0],
                            ax3.plot([], [], [], color=col, lw=2.2)[0],
                            ax3.plot([], [], [], "o", color=col, ms=14 ** 0.5, mew=1.5, ls="none")[0]))
        p_dot, = ax3.plot([], [], [], "o", color="k", ms=30 ** 0.5, mew=1.5, ls="none")
        p_text = ax3.text(0.0, 0.0, 0.0, "  P", color="k")
        c_dot, = ax3.plot([], [], [], "*", color="k", ms=8.0, mew=1.0, ls="none")   # as scatter s=120
        c_text = ax3.text(0.0, 0.0, 0.0, "  centre", color="k")
        ax3.set_box_aspect((1, 1, 1))
        ax3.set_xlabel("x (m)")
        ax3.set_ylabel("y (m)")
        ax3.set_zlabel("z (m)")
        ax3.tick_params(labelsize=7)
        for axis in (ax3.xaxis, ax3.yaxis, ax3.zaxis):
            axis.set_major_locator(MaxNLocator(4))
        outline, = top.plot([], [], color="0.55", lw=1.5, label="platform $B_1B_2B_3$")
        p_top, = top.plot([], [], "ko", label="platform centre P")
        c_top, = top.plot([], [], "k*", ms=12, label="centre of stiffness")
        top.plot([0], [0], "+", color="0.3", ms=12, label="z-axis")
        lim = 0.12 + HALF_RANGE
        top.set_xlim(-lim, lim)
        top.set_ylim(-lim, lim)
        top.set_aspect("equal")
        top.set_xlabel("x (m)")
        top.set_ylabel("y (m)")
        top.legend(loc="lower left", fontsize=8)
        title = top.set_title("", fontsize=10)
        message = top.text(0.5, 0.5, "", ha="center", va="center", wrap=True, transform=top.transAxes,
                           visible=False)
        drawn = [outline3, p_dot, p_text, c_dot, c_text, *(a for sp in springs for a in sp)]

        def update(dx, dy, dz):
            try:
                st = screw_state(m, dx, dy, dz)
            except StiffkitError as exc:
                ax3.set_axis_off()
                top.set_axis_off()
                for a in [*drawn, *top.lines, top.get_legend(), title]:
                    a.set_visible(False)
                message.set_text(f"no stiffness at this pose:\n{exc}")
                message.set_visible(True)
                return f"<p>no stiffness at this pose: {display.label_html(str(exc))}</p>"
            ax3.set_axis_on()
            top.set_axis_on()
            for a in [*drawn, *top.lines, top.get_legend(), title]:
                a.set_visible(True)
            message.set_visible(False)
            p, c = st["p"], st["centre"]
            g = screw_spring_geometry(st["screws"], origin=p, half_length=0.07, outlines=[st["platform"]])
            outline3.set_data_3d(*g["outlines"][0].T)
            for (line, glyph, dot), ax_, gl, r in zip(springs, g["axes"], g["glyphs"], g["points"]):
                line.set_data_3d(*ax_.T)
                glyph.set_data_3d(*gl.T)
                dot.set_data_3d([r[0]], [r[1]], [r[2]])
            p_dot.set_data_3d([p[0]], [p[1]], [p[2]])
            p_text.set_position_3d(p)
            cc = g["centre"]
            c_dot.set_data_3d([cc[0]], [cc[1]], [cc[2]])
            c_text.set_position_3d(cc)
            mid, half = g["mid"], g["half"]
            ax3.set_xlim(mid[0] - half, mid[0] + half)
            ax3.set_ylim(mid[1] - half, mid[1] + half)
            ax3.set_zlim(mid[2] - half, mid[2] + half)
            B = np.vstack([st["platform"], st["platform"][:1]])
            outline.set_data(B[:, 0], B[:, 1])
            p_top.set_data([p[0]], [p[1]])
            c_top.set_data([p[0] + c[0]], [p[1] + c[1]])
            n_axes = len(st["axes"])
            vertical = any(abs(a.direction[2]) > 1 - 1e-9 for a in st["axes"])
            cm = np.round(1e3 * c, 2) + 0.0
            title.set_text(f"centre - P = ({cm[0]:+.2f}, {cm[1]:+.2f}, {cm[2]:+.2f}) mm\n"
                           f"compliant-axis directions found: {n_axes}"
                           + (" (incl. vertical)" if vertical else ""))
            return None
        return update
    return view


def screw_figure(machine: Any = None, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0):
    """The six screw springs at a pose (3-D) and the centre of stiffness seen from above.

    Returns
    -------
    matplotlib Figure
    """
    return view_figure(_view(machine), FIGSIZE, dict(dx=dx, dy=dy, dz=dz))


def screw_panel(machine: Any = None) -> Panel:
    """Sliders for the platform offset (dx, dy, dz) from home, redrawing :func:`screw_figure`.

    The sliders start at :data:`DEFAULTS` and span the usable cube
    (+-0.05 m, Li & Xu §4.1).

    Returns
    -------
    stiffkit.player.Panel
        Display it in a notebook; ``.kwargs`` holds the current values.
    """
    return Panel(_view(machine), CONTROLS, figsize=FIGSIZE,
                 title="3-PUU: screw springs and the centre of stiffness")
