"""What every panel of :mod:`stiffkit.widgets` shares.

Two ways to draw a panel:

* in place (the fast one): a view ``view(fig) -> update`` builds its axes and
  artists once and ``update(**values) -> str | None`` changes their data and
  texts per step (``set_data``, ``set_text``, ...); :func:`view_figure` draws it
  once in a pyplot figure;
* cleared and refilled: a pair ``make_axes(fig) -> axes`` (run once) and
  ``draw(axes, **values) -> str | None`` (run per step, on axes that were
  cleared); :func:`axes_view` turns the pair into a view, :func:`static_figure`
  draws it once in a pyplot figure (the ``*_figure`` functions of the chapters).
"""
from __future__ import annotations

from typing import Callable

import matplotlib.pyplot as plt

__all__ = ["axes_view", "static_figure", "view_figure", "numbers_html", "legend_beside"]


def axes_view(make_axes: Callable, draw: Callable) -> Callable:
    """A :class:`~stiffkit.player.Panel` view: axes built once, cleared and redrawn per step."""
    def view(fig):
        axes = make_axes(fig)

        def update(**values):
            for ax in axes:
                ax.cla()
            return draw(axes, **values)
        return update
    return view


def static_figure(make_axes: Callable, draw: Callable, figsize, values: dict, layout="constrained"):
    """The panel's figure at ``values`` in a new pyplot figure (shown by ``plt.show()``)."""
    fig = plt.figure(figsize=figsize, layout=layout)
    draw(make_axes(fig), **values)
    return fig


def view_figure(view: Callable, figsize, values: dict, layout="constrained"):
    """The figure of an in-place view at ``values`` in a new pyplot figure (shown by ``plt.show()``)."""
    fig = plt.figure(figsize=figsize, layout=layout)
    view(fig)(**values)
    return fig


def numbers_html(tables, note: str = "") -> str:
    """HTML tables (bare ``<table>`` strings) side by side, wrapping, and a note under them."""
    cells = "".join(f'<div style="overflow-x:auto;max-width:100%">{t}</div>' for t in tables)
    out = f'<div style="display:flex;flex-wrap:wrap;gap:0.4em 1.5em;align-items:flex-start">{cells}</div>'
    if note:
        out += f'<p style="margin:0.2em 0">{note}</p>'
    return out


def legend_beside(ax, legend_ax, fontsize: float = 8, **kwargs) -> None:
    """The legend of ``ax`` drawn in its own (blank) axes ``legend_ax``: no search for a free corner."""
    legend_ax.set_axis_off()
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        legend_ax.legend(handles, labels, loc="upper left", fontsize=fontsize, frameon=False,
                         borderaxespad=0.0, **kwargs)
