"""Slider panel: the stiffness maps of the 3-PUU redrawn live (chapter 5, Li & Xu Fig. 7).

Thin: it builds a :class:`stiffkit.puu.PUU3` from the slider values and calls
:func:`stiffkit.indices.eigen_map` and :func:`stiffkit.indices.global_extremes`
(the global indices over the full usable cube, 51^3 poses at the default
2 mm step, on the compiled path).  The two maps are images whose data are
replaced at each step (no new figure, no contouring, colour bars kept).
"""
from __future__ import annotations

import functools
import math

import numpy as np
from matplotlib.ticker import MaxNLocator

from .. import display
from ..errors import StiffkitError
from ..indices import eigen_map, global_extremes
from ..player import Control, Panel
from ..plotting.puu import eigenvalue_label, plain_ticks
from ..puu import PUU3
from ._base import static_figure

__all__ = ["DEFAULTS", "CONTROLS", "CUBE_STEP", "map_state", "map_figure", "map_panel"]

#: default slider values: Table 1 (angles in deg, lengths in m) and the plane
#: height as an offset from home (m)
DEFAULTS = dict(alpha=45.0, theta=0.0, b=0.1, l=0.3, dz=0.0)
#: step of the usable cube for the global indices (m): 51 x 51 x 51 poses over the 0.1 m cube
CUBE_STEP = 0.002

#: the sliders, with full labels and units
CONTROLS = (
    Control("alpha", "layout angle alpha (deg)", DEFAULTS["alpha"], 5.0, 85.0, 1.0, fmt=".0f",
            frames=(15.0, 30.0, 45.0, 60.0, 75.0)),
    Control("theta", "twist angle theta (deg)", DEFAULTS["theta"], -60.0, 60.0, 1.0, fmt=".0f",
            frames=(-60.0, -30.0, 0.0, 30.0, 60.0)),
    Control("b", "platform radius b (m)", DEFAULTS["b"], 0.05, 0.2, 0.005, fmt=".3f",
            frames=(0.05, 0.1, 0.15, 0.2)),
    Control("l", "leg length l (m)", DEFAULTS["l"], 0.25, 0.5, 0.005, fmt=".3f",
            frames=(0.25, 0.3, 0.4, 0.5)),
    Control("dz", "map plane above home dz (m)", DEFAULTS["dz"], -0.1, 0.1, 0.005, fmt=".3f",
            frames=(-0.1, -0.05, 0.0, 0.05, 0.1)),
)
FIGSIZE = (9.0, 3.9)
_SCALE = (1.0, 1e8)
_HALF = 0.15


@functools.lru_cache(maxsize=64)
def _global(alpha: float, theta: float, b: float, l: float, step: float) -> tuple[float, float]:
    m = PUU3(alpha=math.radians(alpha), theta=math.radians(theta), b=b, l=l)
    return global_extremes(m, step=step)


def map_state(alpha: float = 45.0, theta: float = 0.0, b: float = 0.1, l: float = 0.3,
              dz: float = 0.0, n: int = 61, cube_step: float = CUBE_STEP) -> dict:
    """Everything the panel shows for one set of slider values.

    Parameters
    ----------
    alpha, theta : float
        Layout and twist angles (deg).
    b, l : float
        Platform radius and leg length (m).
    dz : float
        Height of the map plane above the home height (m).
    n : int
        Map resolution (n x n).
    cube_step : float
        Step of the usable cube for the global indices (m); the default gives
        the full 51^3 cube.  The result is cached per design (the plane
        height does not change it).

    Returns
    -------
    dict
        ``model`` (PUU3), ``map`` (see :func:`~stiffkit.indices.eigen_map`),
        ``global`` (min, max) over the usable cube.  Raises
        :class:`~stiffkit.errors.InvalidParameterError` for an invalid design.
    """
    m = PUU3(alpha=math.radians(alpha), theta=math.radians(theta), b=b, l=l)
    z = m.home()[2] + dz
    return dict(model=m, map=eigen_map(m, z, half=_HALF, n=n),
                **{"global": _global(float(alpha), float(theta), float(b), float(l), float(cube_step))})


def _view(n: int):
    def view(fig):
        axes = fig.subplots(1, 2)
        message = axes[0].text(0.5, 0.5, "", ha="center", va="center", wrap=True, transform=axes[0].transAxes,
                               fontsize=9, visible=False)
        ext = np.array([-_HALF, _HALF, -_HALF, _HALF]) * 1e3
        blank = np.full((n, n), np.nan)
        images = []
        for ax, name, s in zip(axes, ("minimum", "maximum"), _SCALE):
            im = ax.imshow(blank.T, origin="lower", extent=ext, cmap="viridis", interpolation="nearest")
            cb = fig.colorbar(im, ax=ax, label=eigenvalue_label(name, s))
            cb.locator = MaxNLocator(5)
            plain_ticks(cb.ax.yaxis)                 # the label carries the scale: no offset text
            ax.set_xlabel("x (mm)")
            ax.set_ylabel("y (mm)")
            ax.set_xticks([-100, 0, 100])            # few tick labels: text is most of a redraw
            ax.set_yticks([-100, 0, 100])
            images.append(im)
        title = fig.suptitle("", fontsize=10)

        def update(alpha, theta, b, l, dz):
            try:
                st = map_state(alpha, theta, b, l, dz, n)
            except StiffkitError as exc:
                for im in images:
                    im.set_data(blank.T)
                message.set_text(f"invalid design:\n{exc}")
                message.set_visible(True)
                title.set_text("")
                return f"<p>invalid design: {display.label_html(str(exc))}</p>"
            message.set_visible(False)
            emap = st["map"]
            for ax, im, key, s, name in zip(axes, images, ("min", "max"), _SCALE, ("minimum", "maximum")):
                V = emap[key] / s
                im.set_data(V.T)                    # axis 0 of the grid is x: transpose for imshow
                if np.all(np.isnan(V)):
                    im.set_clim(0.0, 1.0)
                    ax.set_title(f"{name}: no reachable pose", fontsize=10)
                else:
                    im.set_clim(np.nanmin(V), np.nanmax(V))
                    ax.set_title(f"{name} stiffness, z = {emap['z'] * 1e3:.0f} mm", fontsize=10)
            lo, hi = st["global"]
            title.set_text(f"alpha = {alpha:.0f} deg, theta = {theta:.0f} deg, b = {b * 1e3:.0f} mm, "
                           f"l = {l * 1e3:.0f} mm; usable cube (51³ poses): min {lo:.4g}, max {hi:.4g}")
            return None
        return update
    return view


def map_figure(alpha: float = 45.0, theta: float = 0.0, b: float = 0.1, l: float = 0.3,
               dz: float = 0.0, n: int = 61):
    """Minimum and maximum eigenvalue maps on the plane z = z_home + dz.

    Returns
    -------
    matplotlib Figure
        For an invalid design the first axes carries the error message.
    """
    def make(fig):
        return (_view(n)(fig),)

    def draw(upd, **values):
        upd[0](**values)
    return static_figure(make, draw, FIGSIZE, dict(alpha=alpha, theta=theta, b=b, l=l, dz=dz))


def map_panel(n: int = 61) -> Panel:
    """Sliders alpha, theta, b, l and the plane height, redrawing :func:`map_figure`.

    Parameters
    ----------
    n : int
        Map resolution (n x n poses).

    Returns
    -------
    stiffkit.player.Panel
        Display it in a notebook; ``.kwargs`` holds the current values.
    """
    return Panel(_view(n), CONTROLS, figsize=FIGSIZE,
                 title="3-PUU: extreme eigenvalues of K on a horizontal plane (Li & Xu Fig. 7)")
