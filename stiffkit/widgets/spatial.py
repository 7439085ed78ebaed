"""Slider panel: the 3-PUU by Li & Xu's K = J^T chi J and by the spatial procedure (chapter 7).

Two sliders, the leg diameter and the leg length; the panel draws, side by
side on one colour scale, the minimum eigenvalue of K over the x-y plane
through the home pose for both models, and their ratio.  The leg is a solid
round rod of the chosen diameter: Li & Xu get ``A = pi d^2/4`` and
``I_p = pi d^4/32`` (the polar moment), the spatial engine
``Beam.circular(E, G, d)`` -- the same section read two ways.
"""
from __future__ import annotations

import math
from typing import Any

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..papers.li_xu_spatial import spatial_stiffness
from ..plotting.spatial import plot_side_by_side_maps
from ..puu import PUU3
from ..spatial import Beam

__all__ = ["DEFAULTS", "models_state", "models_figure", "models_panel"]

#: default slider values: the paper's leg (A = 2.01e-4 m^2 -> d = 16 mm) and l = 0.3 m
DEFAULTS = dict(diameter_mm=16.0, length=0.3)


def models_state(diameter_mm: float = DEFAULTS["diameter_mm"], length: float = DEFAULTS["length"],
                 n: int = 9, half: float = 0.05) -> dict[str, Any]:
    """Minimum eigenvalues of both models over an ``n x n`` grid of the home plane.

    Parameters
    ----------
    diameter_mm : float
        Leg diameter (mm).
    length : float
        Leg length l (m); the machine keeps Li & Xu's a, b, alpha, theta.
    n : int
        Grid points per side of the square ``home +- half`` (m).

    Returns
    -------
    dict
        ``x``, ``y`` (grids, m), ``li_xu``, ``spatial`` (n x n, N m/rad; NaN out
        of reach), ``home`` (3,), ``machine`` (PUU3).
    """
    d = diameter_mm * 1e-3
    m = PUU3(l=length, A=math.pi * d**2 / 4, I_p=math.pi * d**4 / 32)
    beam = Beam.circular(m.E, m.G, d)
    home = m.home()
    xs = home[0] + np.linspace(-half, half, n)
    ys = home[1] + np.linspace(-half, half, n)
    lx = np.full((n, n), np.nan)
    sp_ = np.full((n, n), np.nan)
    for a, x in enumerate(xs):
        for b, y in enumerate(ys):
            p = np.array([x, y, home[2]])
            if not m.within_limits(p):
                continue
            lx[a, b] = np.linalg.eigvalsh(m.stiffness(p))[0]
            sp_[a, b] = np.linalg.eigvalsh(spatial_stiffness(m, p, beam=beam))[0]
    return dict(x=xs, y=ys, li_xu=lx, spatial=sp_, home=home, machine=m)


def models_figure(diameter_mm: float = DEFAULTS["diameter_mm"], length: float = DEFAULTS["length"],
                  n: int = 9):
    """The two minimum-stiffness maps on one scale, and their ratio.

    Returns
    -------
    matplotlib Figure
    """
    s = models_state(diameter_mm, length, n)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.9), constrained_layout=True)
    plot_side_by_side_maps(s["x"], s["y"], {"Li & Xu  $J^T\\chi J$": s["li_xu"],
                                            "spatial procedure (beam legs)": s["spatial"]},
                           axes=axes[:2], label="min eigenvalue of K (N m/rad)")
    plot_side_by_side_maps(s["x"], s["y"], {"ratio spatial / Li & Xu": s["spatial"] / s["li_xu"]},
                           axes=axes[2:], label="ratio", cmap="coolwarm", shared=False, fmt="{:.4f}")
    fig.suptitle(f"leg d = {diameter_mm:.1f} mm, l = {length:.3f} m, plane z = {s['home'][2]:.4f} m",
                 fontsize=10)
    return fig


def _show(diameter_mm, length):
    models_figure(diameter_mm, length)
    plt.show()


def models_panel() -> widgets.interactive:
    """Sliders for the leg diameter (mm) and length (m) redrawing :func:`models_figure`.

    Returns
    -------
    ipywidgets.interactive
    """
    return widgets.interactive(
        _show,
        diameter_mm=widgets.FloatSlider(value=DEFAULTS["diameter_mm"], min=8.0, max=30.0, step=1.0,
                                        description="d (mm)", continuous_update=False),
        length=widgets.FloatSlider(value=DEFAULTS["length"], min=0.25, max=0.5, step=0.01,
                                   description="l (m)", continuous_update=False, readout_format=".2f"))
