"""Slider panel over the load: the Fig. 5 mechanism of Nagai & Liu under a growing force at P (chapter 10).

Thin: it builds Fig. 5 as drawn (joints 11 and 21 driven, the other four passive) with
:func:`stiffkit.papers.nagai_liu.fig5_mechanism`, asks :func:`stiffkit.loaded.equilibrium` and
:func:`stiffkit.loaded.tangent_stiffness` for the deformed state and its stiffness, and draws the
undeformed and the deformed mechanism at true scale. Past the first limit load the panel says so
(the :class:`~stiffkit.errors.LimitLoadError` with its load factor) instead of a drawing.
"""
from __future__ import annotations

import html
import math

import numpy as np

from .. import display, loaded
from ..errors import ConvergenceError, LimitLoadError
from ..papers import nagai_liu as nl
from ..player import Control, Panel
from ._base import axes_view, legend_beside, numbers_html, static_figure

__all__ = ["DEFAULTS", "CONTROLS", "load_model", "load_wrench", "load_state", "load_figure", "load_panel"]

#: default slider values: force in kN, its direction in deg (from +x, counter-clockwise), the section
#: case of Table I, the drive stiffness of joints 11 and 21 in N*m/rad
DEFAULTS = dict(force=2.0, direction=-90.0, case="I", drive=2.0e4)

#: the controls, with full labels and units
CONTROLS = (
    Control("force", "force at P, |f| (kN)", DEFAULTS["force"], 0.0, 40.0, 0.5, fmt=".1f",
            frames=(0.0, 0.02, 0.2, 2.0, 10.0, 20.0, 30.0, 40.0)),
    Control("direction", "direction of the force (deg; from +x, counter-clockwise)", DEFAULTS["direction"], -180.0, 180.0, 15.0,
            fmt=".0f", frames=(-180.0, -135.0, -90.0, -45.0, 0.0, 90.0)),
    Control("case", "link section (Table I case)", DEFAULTS["case"], options=("I", "II", "III")),
    Control("drive", "drive stiffness of joints 11, 21 (N m/rad)", DEFAULTS["drive"], 5.0e3, 1.0e5, 5.0e3,
            fmt=".3g", frames=(5.0e3, 2.0e4, 1.0e5)),
)
FIGSIZE = (8.5, 4.0)


def load_model(case: str = "I", drive: float = 2.0e4):
    """Fig. 5 as drawn: joints 11 and 21 with stiffness ``drive`` (N m/rad), joints 12, 13, 22, 23 passive."""
    return nl.fig5_mechanism(nl.section(case), [drive, 0, 0, drive, 0, 0])


def load_wrench(force: float, direction: float) -> np.ndarray:
    """The wrench ``(f_x, f_y, m_z)`` in N, N, N m for a force in kN at ``direction`` deg from +x."""
    a = math.radians(direction)
    return np.array([1e3 * force * math.cos(a), 1e3 * force * math.sin(a), 0.0])


def load_state(force: float, direction: float, case: str = "I", drive: float = 2.0e4) -> dict:
    """The loaded state the panel shows.

    Returns
    -------
    dict
        ``mechanism``, ``wrench`` (N), ``K0`` (unloaded stiffness), ``KT`` (tangent stiffness, or None past
        the limit), ``equilibrium`` (or None), ``change`` (relative change of the translational block,
        spectral norm), ``error`` (the message past the limit, else None).
    """
    mech = load_model(case, drive)
    w = load_wrench(force, direction)
    K0 = mech.stiffness()
    out = dict(mechanism=mech, wrench=w, K0=K0, KT=None, equilibrium=None, change=None, error=None)
    try:
        eq = loaded.equilibrium(mech, w)
        KT = eq.tangent()                  # at the same equilibrium: no second solve
    except (LimitLoadError, ConvergenceError) as exc:
        out["error"] = display.show_error(exc)
        return out
    out.update(KT=KT, equilibrium=eq,
               change=float(np.linalg.norm(KT[:2, :2] - K0[:2, :2], 2) / np.linalg.norm(K0[:2, :2], 2)))
    return out


def _axes(fig):
    return tuple(fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[2.4, 1])))


def _segments(model, u):
    X = model.X0 + u.reshape(-1, 3)[:, :2]
    return [(X[a], X[b]) for a, b in model.elements]


def _draw(axes, **values):
    ax, legend_ax = axes
    v = dict(DEFAULTS)
    v.update(values)
    s = load_state(**v)
    model = loaded.build(s["mechanism"])
    for k, (p, q) in enumerate(_segments(model, np.zeros(model.ndof))):
        ax.plot([1e3 * p[0], 1e3 * q[0]], [1e3 * p[1], 1e3 * q[1]], color="0.7", lw=3, solid_capstyle="round",
                label="unloaded" if k == 0 else None)
    P = 1e3 * np.asarray(s["mechanism"].point, float)
    ax.plot(*P, "o", color="0.5", ms=5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_adjustable("datalim")
    f = s["wrench"]
    if s["error"] is not None:
        ax.set_title("past the first limit load", fontsize=10)
        ax.text(0.5, 0.5, "no equilibrium at this load:\nsee the message under the figure", ha="center",
                va="center", fontsize=10, color="tab:red", transform=ax.transAxes)
        legend_beside(ax, legend_ax)
        return numbers_html([], html.escape(s["error"]))
    eq = s["equilibrium"]
    for k, (p, q) in enumerate(_segments(eq.model, eq.u)):
        ax.plot([1e3 * p[0], 1e3 * q[0]], [1e3 * p[1], 1e3 * q[1]], color="tab:blue", lw=1.6,
                label="loaded (true scale)" if k == 0 else None)
    Pd = P + 1e3 * eq.displacement[:2]
    ax.plot(*Pd, "o", color="tab:blue", ms=5)
    fn = float(np.hypot(f[0], f[1]))
    if fn > 0:
        arrow = 0.25e3 * s["mechanism"].size() * f[:2] / fn
        ax.plot(*(Pd - 1.15 * arrow), alpha=0.0)        # the arrow's tail inside the axes' limits
        ax.annotate("", xy=Pd, xytext=Pd - arrow, arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
        ax.plot([], [], color="tab:red", label=f"force {display.fmt(fn, 3, 'N')}")
    ax.set_title(f"Fig. 5 as drawn, case {v['case']}, drives {display.fmt(v['drive'], 3, 'N m/rad')}",
                 fontsize=10)
    legend_beside(ax, legend_ax)
    tables = [display.matrix(s["KT"], kind="stiffness", digits=4, caption="tangent stiffness K_T at P").html,
              display.matrix(s["K0"], kind="stiffness", digits=4, caption="unloaded (linear) stiffness K").html]
    d = eq.displacement
    note = (f"K_T,tt differs from the linear K_tt by {display.fmt_html(100 * s['change'], 3, '%')} "
            f"(spectral norm); displacement of P: {display.fmt_html(1e3 * d[0], 4, 'mm')}, "
            f"{display.fmt_html(1e3 * d[1], 4, 'mm')}; the plate turns freely on its passive joints "
            f"(K<sub>33</sub> = 0).")
    return numbers_html(tables, note)


def load_figure(**values):
    """The unloaded and the loaded mechanism (true scale) at ``values`` (any of :data:`DEFAULTS`).

    Returns
    -------
    matplotlib Figure
    """
    return static_figure(_axes, _draw, FIGSIZE, values)


def load_panel() -> Panel:
    """Sliders for the force at P (size and direction), the section case and the drive stiffness.

    Returns
    -------
    stiffkit.player.Panel
        ``.kwargs`` holds the values; ``.update()`` redraws; testable without a kernel.
    """
    return Panel(axes_view(_axes, _draw), CONTROLS, figsize=FIGSIZE,
                 title="Fig. 5 under load: deformed equilibrium and tangent stiffness at P")
