"""Slider panel over a Pareto front of 3-PUU designs (chapter 9).

Thin: one slider picks a design of a :class:`stiffkit.design.ParetoResult`;
the panel marks it on the front (:func:`stiffkit.design.figures.plot_front`),
draws the machine at home (:func:`stiffkit.plotting.puu.machine_view`: built once, moved in
place) and
lists its variables and scores (:mod:`stiffkit.display`).  Nothing is
optimised here: the front is given.
"""
from __future__ import annotations

from typing import Any

from matplotlib.ticker import MaxNLocator

from .. import display
from ..design.figures import LABELS, plot_front, shown
from ..player import Control, Panel
from ..plotting.puu import machine_view
from ..puu import PUU3
from ._base import numbers_html, view_figure

__all__ = ["front_figure", "front_panel"]

FIGSIZE = (10.0, 4.2)


def _view(front, paper, optimum):
    """The panel's figure, built once: the front with a movable mark, the machine redrawn in place."""
    def view(fig):
        gs = fig.add_gridspec(1, 2, width_ratios=[1.25, 1])
        ax, ax3 = fig.add_subplot(gs[0]), fig.add_subplot(gs[1], projection="3d")
        plot_front(front.values, paper=paper, optimum=optimum, selected=0, ax=ax)
        mark = next(line for line in ax.lines if line.get_label() == "selected design")
        title = ax.set_title("")
        machine = machine_view(ax3, box_aspect=(1.0, 1.0, 0.55))
        ax3.zaxis.set_major_locator(MaxNLocator(3))
        ax3.view_init(elev=28, azim=-60)

        def update(i):
            i = int(round(i))
            mark.set_data([front.values[i, 1]], [front.values[i, 0] / 1e3])
            title.set_text(f"design {i} of {len(front.designs) - 1}")
            machine(PUU3(**front.designs[i]), title="the selected design at home")
            rows = [[LABELS.get(n, n), float(shown(n, v))] for n, v in zip(front.variables, front.x[i])]
            rows += [["worst translational stiffness (kN/m)", front.values[i, 0] / 1e3],
                     ["moving mass (kg)", front.values[i, 1]]]
            return numbers_html([display.table(rows, ["", "value"], digits=4).html])
        return update
    return view


def front_figure(front: Any, i: int = 0, paper: Any = None, optimum: Any = None):
    """The panel's figure for design ``i`` (a pyplot figure)."""
    return view_figure(_view(front, paper, optimum), FIGSIZE, {"i": i})


def front_panel(front: Any, paper: Any = None, optimum: Any = None, frames: int = 12) -> Panel:
    """A slider along the front: the design it picks, marked on the front and drawn.

    Parameters
    ----------
    front : stiffkit.design.ParetoResult
        Designs sorted by stiffness (index 0 the softest, lightest).
    paper, optimum : (stiffness N/m, mass kg), optional
        Points marked on the front.
    frames : int
        Designs precomputed for the book's player.
    """
    n = len(front.designs)
    step = max(1, (n - 1) // max(1, frames - 1))
    marks = tuple(sorted(set(range(0, n, step)) | {n - 1}))
    c = Control("i", "design on the front (0 = lightest)", marks[len(marks) // 2], 0, n - 1, 1, fmt=".0f",
                frames=marks)
    return Panel(_view(front, paper, optimum), [c], figsize=FIGSIZE,
                 title="Pareto front: stiffness against moving mass")
