"""Slider panel over the load: the Fig. 5 mechanism of Nagai & Liu under a growing force at P (chapter 10).

Thin: it builds Fig. 5 as drawn (joints 11 and 21 driven, the other four passive) with
:func:`stiffkit.papers.nagai_liu.fig5_mechanism`, asks :func:`stiffkit.loaded.equilibrium` and
:func:`stiffkit.loaded.tangent_stiffness` for the deformed state and its stiffness, and draws the
undeformed and the deformed mechanism at true scale. Past the first limit load the panel says so
(the :class:`~stiffkit.errors.LimitLoadError` with its load factor) instead of a drawing.
"""
from __future__ import annotations

import functools
import html
import math

import numpy as np

from .. import display, loaded
from ..errors import ConvergenceError, LimitLoadError
from ..papers import nagai_liu as nl
from ..player import Control, Panel
from ._base import numbers_html, view_figure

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


@functools.lru_cache(maxsize=16)
def _unloaded(case: str, drive: float):
    """The mechanism, its linear stiffness and its discretisation, once per (case, drive): what every
    load on it shares."""
    mech = load_model(case, drive)
    return mech, mech.stiffness(), loaded.build(mech)


#: first limit loads found, per ray (case, drive, direction): (|f| of the solve in kN, its LimitLoadError)
_LIMITS: dict = {}


def _beyond_known_limit(case, drive, direction, force, w):
    """The LimitLoadError of a force at or past a limit load already found on its ray, else None.

    The first limit point is a property of the load path, the ray ``t f / |f|``, not of the slider
    value: a force past it on the same ray has no equilibrium either (its load factor is rescaled).
    """
    hit = _LIMITS.get((case, float(drive), float(direction)))
    if hit is None:
        return None
    f_solved, exc = hit
    limit = exc.factor * f_solved                          # kN
    if force < limit:
        return None
    factor = limit / force
    old = f"load factor {exc.factor:.4g}"
    reason = exc.reason.replace(old, f"load factor {factor:.4g}") if old in exc.reason else ""
    return LimitLoadError("wrench", w.tolist(), factor, reason)


def load_state(force: float, direction: float, case: str = "I", drive: float = 2.0e4) -> dict:
    """The loaded state the panel shows.

    The unloaded mechanism and its stiffness are computed once per (case, drive); a force at or past a
    limit load already found on the same ray (case, drive, direction) is reported past it without a new
    solve (see ``_beyond_known_limit``).

    Returns
    -------
    dict
        ``mechanism``, ``wrench`` (N), ``K0`` (unloaded stiffness), ``KT`` (tangent stiffness, or None past
        the limit), ``equilibrium`` (or None), ``change`` (relative change of the translational block,
        spectral norm), ``error`` (the message past the limit, else None), ``model`` (the discretised
        mechanism, :class:`stiffkit.corotational.Model`).
    """
    mech, K0, model = _unloaded(str(case), float(drive))
    w = load_wrench(force, direction)
    out = dict(mechanism=mech, wrench=w, K0=K0, KT=None, equilibrium=None, change=None, error=None,
               model=model)
    known = _beyond_known_limit(str(case), drive, direction, force, w)
    if known is not None:
        out["error"] = display.show_error(known)
        return out
    try:
        eq = loaded.equilibrium(mech, w)
        KT = eq.tangent()                  # at the same equilibrium: no second solve
    except LimitLoadError as exc:
        _LIMITS[(str(case), float(drive), float(direction))] = (float(force), exc)
        out["error"] = display.show_error(exc)
        return out
    except ConvergenceError as exc:
        out["error"] = display.show_error(exc)
        return out
    out.update(KT=KT, equilibrium=eq,
               change=float(np.linalg.norm(KT[:2, :2] - K0[:2, :2], 2) / np.linalg.norm(K0[:2, :2], 2)))
    return out


def _polyline(model, u):
    """The beam elements as one polyline, NaN between elements (mm)."""
    X = 1e3 * (model.X0 + u.reshape(-1, 3)[:, :2])
    e = model.elements
    pts = np.full((3 * len(e), 2), np.nan)
    pts[0::3], pts[1::3] = X[e[:, 0]], X[e[:, 1]]
    return pts[:, 0], pts[:, 1]


def _view(fig):
    """The panel's figure, built once: undeformed and deformed mechanism, P, the force, a legend."""
    ax, legend_ax = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[2.4, 1]))
    legend_ax.set_axis_off()
    unloaded, = ax.plot([], [], color="0.7", lw=3, solid_capstyle="round", label="unloaded")
    p0, = ax.plot([], [], "o", color="0.5", ms=5)
    deformed, = ax.plot([], [], color="tab:blue", lw=1.6, label="loaded (true scale)")
    p1, = ax.plot([], [], "o", color="tab:blue", ms=5)
    tail, = ax.plot([], [], alpha=0.0)                     # the arrow's tail inside the axes' limits
    arrow = ax.annotate("", xy=(0.0, 0.0), xytext=(0.0, 0.0),
                        arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
    force_key, = ax.plot([], [], color="tab:red", label="force")
    message = ax.text(0.5, 0.5, "no equilibrium at this load:\nsee the message under the figure", ha="center",
                      va="center", fontsize=10, color="tab:red", transform=ax.transAxes, visible=False)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_adjustable("datalim")
    title = ax.set_title("", fontsize=10)
    legend = legend_ax.legend([unloaded, deformed, force_key], ["unloaded", "loaded (true scale)", "force"],
                              loc="upper left", fontsize=8, frameon=False, borderaxespad=0.0)
    keys = legend.legend_handles
    texts = legend.get_texts()

    def update(**values):
        v = dict(DEFAULTS)
        v.update(values)
        s = load_state(**v)
        model = s["model"]
        unloaded.set_data(*_polyline(model, np.zeros(model.ndof)))
        P = 1e3 * np.asarray(s["mechanism"].point, float)
        p0.set_data([P[0]], [P[1]])
        f = s["wrench"]
        fn = float(np.hypot(f[0], f[1]))
        ok = s["error"] is None
        arrow_on = ok and fn > 0
        for a in (deformed, p1):
            a.set_visible(ok)
        arrow.set_visible(arrow_on)
        message.set_visible(not ok)
        for k, (key, text) in enumerate(zip(keys, texts)):   # legend: what is drawn, in the order drawn
            on = k == 0 or (k == 1 and ok) or (k == 2 and arrow_on)
            key.set_visible(on)
            text.set_visible(on)
        if not ok:
            tail.set_data([], [])
            title.set_text("past the first limit load")
            ax.relim()
            ax.autoscale_view()
            return numbers_html([], html.escape(s["error"]))
        eq = s["equilibrium"]
        deformed.set_data(*_polyline(eq.model, eq.u))
        Pd = P + 1e3 * eq.displacement[:2]
        p1.set_data([Pd[0]], [Pd[1]])
        if arrow_on:
            a = 0.25e3 * s["mechanism"].size() * f[:2] / fn
            tail.set_data([Pd[0] - 1.15 * a[0]], [Pd[1] - 1.15 * a[1]])
            arrow.xy = tuple(Pd)
            arrow.set_position(tuple(Pd - a))
            texts[2].set_text(f"force {display.fmt(fn, 3, 'N')}")
        else:
            tail.set_data([], [])
        title.set_text(f"Fig. 5 as drawn, case {v['case']}, drives {display.fmt(v['drive'], 3, 'N m/rad')}")
        ax.relim()
        ax.autoscale_view()
        tables = [display.matrix(s["KT"], kind="stiffness", digits=4, caption="tangent stiffness K_T at P").html,
                  display.matrix(s["K0"], kind="stiffness", digits=4, caption="unloaded (linear) stiffness K").html]
        d = eq.displacement
        note = (f"K_T,tt differs from the linear K_tt by {display.fmt_html(100 * s['change'], 3, '%')} "
                f"(spectral norm); displacement of P: {display.fmt_html(1e3 * d[0], 4, 'mm')}, "
                f"{display.fmt_html(1e3 * d[1], 4, 'mm')}; the plate turns freely on its passive joints "
                f"(K<sub>33</sub> = 0).")
        return numbers_html(tables, note)
    return update


def load_figure(**values):
    """The unloaded and the loaded mechanism (true scale) at ``values`` (any of :data:`DEFAULTS`).

    Returns
    -------
    matplotlib Figure
    """
    return view_figure(_view, FIGSIZE, values)


def load_panel() -> Panel:
    """Sliders for the force at P (size and direction), the section case and the drive stiffness.

    Returns
    -------
    stiffkit.player.Panel
        ``.kwargs`` holds the values; ``.update()`` redraws; testable without a kernel.
    """
    return Panel(_view, CONTROLS, figsize=FIGSIZE,
                 title="Fig. 5 under load: deformed equilibrium and tangent stiffness at P")
