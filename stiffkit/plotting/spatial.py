"""Drawings for the spatial-procedure chapter: a mechanism in 3-D and side-by-side stiffness maps."""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize

__all__ = ["draw_mechanism_3d", "plot_side_by_side_maps"]

_JOINT_STYLE = {"passive": dict(color="tab:red", marker="o"),
                "spring": dict(color="tab:green", marker="s"),
                "rigid": dict(color="0.3", marker="^")}


def draw_mechanism_3d(mechanism: Any, ax: Any = None, axis_length: float = 0.05,
                      title: str | None = None, view: tuple[float, float] = (22.0, -35.0)) -> Any:
    """Beams as lines, joints as markers (red passive, green spring, grey rigid) with their axes.

    The rigid top plate is drawn as the grey polygon through the arms' last points.

    Parameters
    ----------
    mechanism : stiffkit.spatial.Mechanism
        Numeric.
    ax : matplotlib 3-D Axes, optional
    axis_length : float
        Length of the drawn joint axes (m).
    view : (elev, azim)
        Camera angles in degrees.

    Returns
    -------
    Axes
    """
    if ax is None:
        fig = plt.figure(figsize=(6, 5))
        ax = fig.add_subplot(projection="3d")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    seen = set()
    for i, arm in enumerate(mechanism.arms):
        pts = np.array([np.asarray(p, float) for p in arm.points])
        labelled = False
        for j, b in enumerate(arm.links):
            seg = pts[j:j + 2]
            if np.allclose(seg[0], seg[1]):
                continue
            ls = "-" if b is not None else ":"
            ax.plot(*seg.T, ls, color=colours[i % len(colours)], lw=2.5 if b is not None else 1.0,
                    label=None if labelled else f"arm {i + 1}")
            labelled = True
        for j, jt in enumerate(arm.joints):
            kind = "passive" if jt.passive else "rigid" if jt.rigid else "spring"
            st = _JOINT_STYLE[kind]
            p = pts[j]
            ax.scatter(*p, color=st["color"], marker=st["marker"], s=30, depthshade=False,
                       label=f"{kind} joint" if kind not in seen else None)
            seen.add(kind)
            if kind != "rigid":
                a = np.asarray(jt.axis, float) * axis_length
                ls = "-" if jt.kind == "R" else "--"
                ax.plot(*np.stack([p - a, p + a]).T, ls, color=st["color"], lw=1.2)
        ax.scatter(*pts[0], color="k", marker="x", s=40)
    T = np.asarray(mechanism.point, float)
    ends = np.array([np.asarray(a.points[-1], float) for a in mechanism.arms])
    if len(ends) > 2 and np.ptp(ends, axis=0).max() > 0:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
        ax.add_collection3d(Poly3DCollection([ends], facecolor="0.6", alpha=0.35, edgecolor="0.3"))
    ax.scatter(*T, color="k", marker="*", s=120, label="reference point $O_T$")
    allp = np.concatenate([np.array([np.asarray(p, float) for p in a.points]) for a in mechanism.arms])
    c = 0.5 * (allp.max(0) + allp.min(0))
    r = 0.55 * (allp.max(0) - allp.min(0)).max()
    ax.set(xlim=(c[0] - r, c[0] + r), ylim=(c[1] - r, c[1] + r), zlim=(c[2] - r, c[2] + r),
           xlabel="x (m)", ylabel="y (m)", zlabel="z (m)")
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=view[0], azim=view[1])
    if title:
        ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.05, 1.0), fontsize=8)
    return ax


def plot_side_by_side_maps(x: np.ndarray, y: np.ndarray, maps: Mapping[str, np.ndarray],
                           axes: Sequence[Any] | None = None, label: str = "", cmap: str = "viridis",
                           shared: bool = True, fmt: str = "{:.4g}") -> Sequence[Any]:
    """Filled contour maps of several fields over one (x, y) grid, one colour scale if ``shared``.

    Parameters
    ----------
    x, y : 1-D arrays
        Grid coordinates (m); the maps are indexed ``[ix, iy]``.
    maps : mapping title -> 2-D array (NaN outside the workspace)
    label : str
        Colour-bar label (quantity and unit).

    Returns
    -------
    list of Axes
    """
    n = len(maps)
    if axes is None:
        fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), constrained_layout=True)
    axes = np.atleast_1d(axes)
    vals = np.concatenate([np.asarray(v)[np.isfinite(v)].ravel() for v in maps.values()])
    norm = Normalize(vals.min(), vals.max()) if shared else None
    for ax, (title, Z) in zip(axes, maps.items()):
        Z = np.asarray(Z, float)
        cs = ax.contourf(x, y, Z.T, levels=15, cmap=cmap, norm=norm)
        ax.set_aspect("equal")
        ax.set(xlabel="x (m)", ylabel="y (m)")
        finite = Z[np.isfinite(Z)]
        ax.set_title(f"{title}\nmin {fmt.format(finite.min())}, max {fmt.format(finite.max())}", fontsize=9)
        if not shared:
            ax.figure.colorbar(cs, ax=ax, label=label, shrink=0.85)
    if shared:
        sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        axes[0].figure.colorbar(sm, ax=list(axes), label=label, shrink=0.85)
    return list(axes)
