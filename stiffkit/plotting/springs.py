"""Drawings of the two-arm spring model (Nagai & Liu, Fig. 2)."""
from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from ..springs import arm_stiffness, reciprocal

__all__ = ["zigzag", "draw_two_arm_model", "draw_contributions"]


def zigzag(y0: float, y1: float, x: float = 0.0, turns: int = 6, width: float = 0.12):
    """Points of a spring symbol from ``(x, y0)`` to ``(x, y1)``.

    Returns
    -------
    xs, ys : ndarray, shape (2 * turns + 4,)
    """
    lead = 0.15 * (y1 - y0)
    ys = np.concatenate([[y0, y0 + lead], np.linspace(y0 + lead, y1 - lead, 2 * turns + 1)[1:-1], [y1 - lead, y1]])
    xs = np.full_like(ys, x)
    xs[2:-2] += width * np.where(np.arange(len(ys) - 4) % 2 == 0, 1.0, -1.0)
    return xs, ys


def _element(ax, x, y0, y1, kind, label, color):
    """One element of an arm: 'spring', 'free' (passive) or 'rigid'."""
    if kind == "rigid":
        ax.plot([x, x], [y0, y1], color=color, lw=5, solid_capstyle="butt")
    elif kind == "free":
        ax.plot([x, x], [y0, y0 + 0.3 * (y1 - y0)], color=color, lw=1.5)
        ax.plot([x, x], [y1 - 0.3 * (y1 - y0), y1], color=color, lw=1.5)
        ax.add_patch(plt.Circle((x, 0.5 * (y0 + y1)), 0.07, fill=False, ec=color, lw=1.5))
    else:
        ax.plot(*zigzag(y0, y1, x), color=color, lw=1.5)
    ax.text(x + 0.2, 0.5 * (y0 + y1), label, va="center", fontsize=10)


def _kind_of_joint(k):
    return "free" if k == 0 else ("rigid" if math.isinf(k) else "spring")


def _kind_of_link(c):
    return "rigid" if c == 0 else "spring"


def draw_two_arm_model(k11: float, c12: float, k21: float, c22: float, ax=None):
    """Draw the spring model of Fig. 2 for the given values.

    Passive joints (k = 0) are drawn as a free gap, rigid elements (k = inf
    or c = 0) as a solid bar, elastic ones as springs.

    Parameters
    ----------
    k11, k21 : float
        Joint stiffnesses (N/m).
    c12, c22 : float
        Link compliances (m/N).
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib Axes
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(4, 4))
    colors = ("tab:blue", "tab:orange")
    for x, k, c, i, color in ((-0.6, k11, c12, 1, colors[0]), (0.6, k21, c22, 2, colors[1])):
        _element(ax, x, 0.0, 1.0, _kind_of_joint(k), f"$k_{{{i}1}}$ = {k:.3g}", color)
        ax.plot([x - 0.1, x + 0.1], [1.0, 1.0], color="k", lw=1)
        _element(ax, x, 1.0, 2.0, _kind_of_link(c), f"$c_{{{i}2}}$ = {c:.3g}", color)
    ax.fill_between([-1.0, 1.0], -0.12, 0.0, color="0.8", hatch="///", edgecolor="0.4")
    ax.plot([-0.9, 0.9], [2.0, 2.0], color="k", lw=6, solid_capstyle="butt")
    ax.annotate("", xy=(0.0, 2.6), xytext=(0.0, 2.05), arrowprops=dict(arrowstyle="->", lw=1.5))
    ax.text(0.08, 2.4, "$F$, $\\delta x$", fontsize=10)
    ax.text(-0.95, 2.12, "top plate", fontsize=9)
    ax.text(-0.95, -0.3, "base", fontsize=9)
    ax.set_xlim(-1.2, 1.6)
    ax.set_ylim(-0.45, 2.7)
    ax.set_aspect("equal")
    ax.axis("off")
    return ax


def draw_contributions(k11: float, c12: float, k21: float, c22: float, ax=None):
    """Bar chart of the arm stiffnesses K_1, K_2 and their sum K (eq. (2)).

    Returns
    -------
    matplotlib Axes
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(4, 3))
    K1, K2 = arm_stiffness(k11, c12), arm_stiffness(k21, c22)
    values = [K1, K2, K1 + K2]
    bars = ax.bar(["$K_1$", "$K_2$", "$K = K_1 + K_2$"], values, color=["tab:blue", "tab:orange", "0.4"])
    for bar, v in zip(bars, values):
        ax.text(bar.get_x() + bar.get_width() / 2, v, f"{v:.3g}", ha="center", va="bottom", fontsize=9)
    limits = [reciprocal(c12), reciprocal(c22)]
    for x, lim in zip((0, 1), limits):
        if math.isfinite(lim):
            ax.plot([x - 0.4, x + 0.4], [lim, lim], "k--", lw=1)
    ax.set_ylabel("stiffness (N/m)")
    ax.set_ylim(0, 1.2 * max(max(values), 1e-300))
    ax.set_title("dashed: the link alone, $1/c_{i2}$", fontsize=9)
    return ax
