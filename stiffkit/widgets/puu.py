"""Slider panel: the stiffness maps of the 3-PUU redrawn live (chapter 5, Li & Xu Fig. 7).

Thin: it builds a :class:`stiffkit.puu.PUU3` from the slider values and calls
:func:`stiffkit.indices.eigen_map`, :func:`stiffkit.indices.global_extremes`
and :func:`stiffkit.plotting.puu.plot_eigen_maps`.
"""
from __future__ import annotations

import math
import ipywidgets as widgets
import matplotlib.pyplot as plt

from ..errors import StiffkitError
from ..indices import eigen_map, global_extremes
from ..plotting.puu import plot_eigen_maps
from ..puu import PUU3

__all__ = ["DEFAULTS", "map_state", "map_figure", "map_panel"]

#: default slider values: Table 1 (angles in deg, lengths in m) and the plane
#: height as an offset from home (m)
DEFAULTS = dict(alpha=45.0, theta=0.0, b=0.1, l=0.3, dz=0.0)


def map_state(alpha: float = 45.0, theta: float = 0.0, b: float = 0.1, l: float = 0.3,
              dz: float = 0.0, n: int = 61, cube_step: float = 0.005) -> dict:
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
        Step of the usable cube for the global indices (m).

    Returns
    -------
    dict
        ``model`` (PUU3), ``map`` (see :func:`~stiffkit.indices.eigen_map`),
        ``global`` (min, max) over the usable cube.  Raises
        :class:`~stiffkit.errors.InvalidParameterError` for an invalid design.
    """
    m = PUU3(alpha=math.radians(alpha), theta=math.radians(theta), b=b, l=l)
    z = m.home()[2] + dz
    return dict(model=m, map=eigen_map(m, z, half=0.15, n=n), **{"global": global_extremes(m, step=cube_step)})


def map_figure(alpha: float = 45.0, theta: float = 0.0, b: float = 0.1, l: float = 0.3,
               dz: float = 0.0, n: int = 61):
    """Minimum and maximum eigenvalue maps on the plane z = z_home + dz.

    Returns
    -------
    matplotlib Figure
    """
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    try:
        st = map_state(alpha, theta, b, l, dz, n)
    except StiffkitError as exc:
        for ax in axes:
            ax.set_axis_off()
        axes[0].text(0.5, 0.5, f"invalid design:\n{exc}", ha="center", va="center", wrap=True)
        return fig
    plot_eigen_maps(st["map"], axes=axes)
    lo, hi = st["global"]
    fig.suptitle(f"alpha = {alpha:.0f} deg, theta = {theta:.0f} deg, b = {b * 1e3:.0f} mm, "
                 f"l = {l * 1e3:.0f} mm; usable cube: min {lo:.4g}, max {hi:.4g}", fontsize=10)
    return fig


def map_panel(n: int = 61) -> widgets.interactive:
    """Sliders alpha, theta, b, l and the plane height, redrawing :func:`map_figure`.

    Returns
    -------
    ipywidgets.interactive
        Display it in a notebook; ``.kwargs`` holds the current values.
    """
    def show(alpha, theta, b, l, dz):
        map_figure(alpha, theta, b, l, dz, n)
        plt.show()

    def s(name, lo, hi, step, fmt):
        return widgets.FloatSlider(value=DEFAULTS[name], min=lo, max=hi, step=step, description=name,
                                   continuous_update=False, readout_format=fmt)
    return widgets.interactive(show, alpha=s("alpha", 5, 85, 1, ".0f"), theta=s("theta", -60, 60, 1, ".0f"),
                               b=s("b", 0.05, 0.2, 0.005, ".3f"), l=s("l", 0.25, 0.5, 0.005, ".3f"),
                               dz=s("dz", -0.1, 0.1, 0.005, ".3f"))
