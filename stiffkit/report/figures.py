"""What the report notebook draws: the mechanism, the compliance ellipse, the eigenscrew springs, the 3-PUU maps.

Each ``draw_*`` makes one matplotlib figure (the notebook's inline backend
shows it; the cell ends with ``plt.show()``) from the model and the numbers of
:mod:`.analysis`; the drawing itself is :mod:`stiffkit.plotting`'s.  The
figures have fixed layouts (``_PLANAR_AXES`` and the others) instead of
matplotlib's constrained layout.  The names are also importable from
:mod:`.display`, the module the template's cells call them from (``rd``).
"""
from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["draw_planar", "draw_planar_ellipse", "draw_spatial", "draw_springs", "draw_puu", "draw_puu_maps",
           "png_once", "draw_once"]


from ..display import _SUP  # noqa: E402  (10⁸ in plain text, no mathtext: stiffkit.display's table)


def _legend_outside(ax) -> None:
    """Move an axes' legend below the plot, where it covers no joint."""
    leg = ax.get_legend()
    if leg is None:
        return
    handles, labels = ax.get_legend_handles_labels()
    leg.remove()
    ax.legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14),
              ncol=min(3, max(1, len(labels))), frameon=False)


#: Fixed axes rectangles (figure fractions: left, bottom, width, height) of the report's figures, those that
#: matplotlib's constrained layout gives on the examples (measured, rounded).  Constrained layout measures
#: every text of a figure once more before it is drawn: 0.05-0.25 s per figure, a tenth of a report.  The
#: page's figures are cropped to what is drawn (the inline backend's ``bbox_inches="tight"``), so a longer
#: legend or wider tick labels than the examples' make the image larger and nothing is cut off.
_PLANAR_AXES = (0.118, 0.218, 0.875, 0.565)
_ELLIPSE_AXES = ((0.078, 0.201, 0.409, 0.647), (0.599, 0.099, 0.386, 0.85))
_MAP_AXES = ((0.066, 0.117, 0.326, 0.815), (0.567, 0.117, 0.326, 0.815))
_MAP_COLORBARS = ((0.421, 0.091, 0.049, 0.868), (0.922, 0.091, 0.049, 0.868))
#: one 3-PUU pose: 5.2 in wide, the axes 0.6 in from its left edge, 3.75 in wide (figure height 5 in)
_PUU_POSE = (5.2, 0.6, 3.75, 0.2, 0.75)


def draw_planar(model: Any):
    import matplotlib.pyplot as plt
    from ..plotting.planar import draw_mechanism
    fig = plt.figure(figsize=(6.5, 5.4))
    ax = fig.add_axes(_PLANAR_AXES)
    draw_mechanism(model, ax)
    ax.set_title("The mechanism (base frame)")
    _legend_outside(ax)
    return ax


def draw_planar_ellipse(model: Any, res: dict):
    """The compliance ellipse at P on the mechanism and on its own; None (nothing drawn) when it does not exist."""
    import matplotlib.pyplot as plt
    from ..plotting.planar import draw_compliance_ellipse, draw_ellipses, draw_mechanism
    e = res.get("ellipse")
    if e is None:
        return None
    fig = plt.figure(figsize=(11, 5))
    a1, a2 = (fig.add_axes(r) for r in _ELLIPSE_AXES)
    draw_mechanism(model, a1, frames=False, labels=False)
    P = np.asarray(res["point"], float)
    size = model.size() or 1.0
    scale = 0.3 * size / e["semi_axes"][0]
    draw_compliance_ellipse(res["translational_compliance"], P, scale, a1, ec="tab:purple",
                            label=f"deflection of P under {scale:.3g} N (true scale)")
    a1.legend(fontsize=7)
    _legend_outside(a1)
    a1.set_title("compliance ellipse at P")
    unit = 10.0 ** np.floor(np.log10(e["semi_axes"][0]))
    draw_ellipses({"P": res["translational_compliance"]}, a2, unit=unit)
    a2.set_title("compliance ellipse (deflection per N)")
    return fig


def draw_spatial(model: Any):
    import matplotlib.pyplot as plt
    from ..plotting.spatial import draw_mechanism_3d
    fig = plt.figure(figsize=(8, 5.5))
    ax = fig.add_subplot(projection="3d")
    pts = np.concatenate([np.array([np.asarray(p, float) for p in a.points]) for a in model.arms])
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    draw_mechanism_3d(model, ax, axis_length=0.08 * span, title="The mechanism (base frame)")
    return ax


def draw_springs(K: Any, origin: Any):
    import matplotlib.pyplot as plt
    from ..plotting.screws import draw_screw_springs
    from .analysis import eigenscrew_rows
    if eigenscrew_rows(K) is None:
        return None
    # the axes of a default 9 x 5.4 in subplot (left 1.125 in, 6.975 in wide), on a canvas wide enough for the
    # legend that draw_screw_springs puts to its right: all of it inside, so png_once crops it in one drawing
    fig = plt.figure(figsize=(11.5, 5.4))
    ax = fig.add_axes((1.125 / 11.5, 0.11, 6.975 / 11.5, 0.77), projection="3d")
    draw_screw_springs(np.asarray(K, float), origin=np.asarray(origin, float), ax=ax,
                       title="Eigenscrew springs about the reference point")
    return ax


def draw_puu(model: Any, desc: dict):
    import matplotlib.pyplot as plt
    from ..plotting.puu import draw_machine
    from .build import puu_poses
    P = np.round(puu_poses(model, desc)[:4], 12) + 0.0      # no "-0" from round-off in the titles
    step, left, width, bottom, height = _PUU_POSE
    W = step * len(P)
    fig = plt.figure(figsize=(W, 5))
    for i, p in enumerate(P):
        ax = fig.add_axes(((step * i + left) / W, bottom, width / W, height), projection="3d")
        draw_machine(model, p, ax=ax)
        _legend_outside(ax)
    return fig


def draw_puu_maps(res: dict):
    import matplotlib.pyplot as plt
    m = res.get("map")
    if m is None:
        from .display import show
        show("<p><em>No map asked for (<code>map: false</code>).</em></p>")
        return None
    X, Y = np.meshgrid(np.asarray(m["x"]), np.asarray(m["y"]), indexing="ij")
    fig = plt.figure(figsize=(11, 4.4))
    axes = [fig.add_axes(r) for r in _MAP_AXES]
    for ax, cax, key, name in zip(axes, _MAP_COLORBARS, ("min", "max"), ("minimum", "maximum")):
        V = np.asarray(m[key], dtype=float)
        if not np.isfinite(V).any():
            ax.set_title(f"{name}: no reachable pose at z = {m['z'] * 1e3:.4g} mm")
            continue
        s = 10.0 ** np.floor(np.log10(np.nanmax(np.abs(V))))
        cs = ax.contourf(X * 1e3, Y * 1e3, V / s, levels=15, cmap="viridis")
        bar = fig.add_axes(cax)
        bar.set_box_aspect(20)          # the bar of ``colorbar(ax=...)``: 20 times as high as wide, at the left
        bar.set_anchor("W")
        exp = str(int(round(np.log10(s)))).translate(_SUP)
        fig.colorbar(cs, cax=bar, label=f"{name} eigenvalue of {m['variant']} (×10{exp}, SI units)")
        ax.set_aspect("equal")
        ax.set(xlabel="x (mm)", ylabel="y (mm)", title=f"{name} stiffness, z = {m['z'] * 1e3:.4g} mm")
    from .display import show, vector_table
    show(vector_table(["", "lowest", "highest"],
                      [["minimum eigenvalue over the section"] + list(m["range_min"] or [None, None]),
                       ["maximum eigenvalue over the section"] + list(m["range_max"] or [None, None])],
                      f"Map ({m['n']}×{m['n']} poses, half width {m['half'] * 1e3:.4g} mm)"))
    return fig


def png_once(fig: Any, pad_inches: float | None = None) -> bytes:
    """The PNG of ``fig`` cropped to what is drawn, as ``savefig(bbox_inches="tight")``, drawn once.

    ``savefig``'s tight crop draws a figure twice: once to find the extent of
    what is drawn, once to render that extent (0.1-0.2 s of a report figure).
    Here the figure is rendered once on its own canvas, and the rendered
    pixels are cropped to its tight bounding box (``Figure.get_tightbbox``,
    padded by ``pad_inches``, default ``rcParams["savefig.pad_inches"]``);
    padding that reaches past the canvas is filled with the figure's face
    colour.  A figure with something drawn outside its canvas (a legend past
    the edge) cannot be cropped from its own rendering: it goes through
    ``savefig`` as before.  The image is the tight crop's, give or take one
    pixel of position.

    Returns
    -------
    bytes
        The PNG file.
    """
    import io

    import matplotlib as mpl
    from PIL import Image
    pad = mpl.rcParams["savefig.pad_inches"] if pad_inches is None else pad_inches
    fig.canvas.draw()
    W, H = int(round(fig.bbox.width)), int(round(fig.bbox.height))
    tight = fig.get_tightbbox(fig.canvas.get_renderer())          # inches
    x0, y0, x1, y1 = (np.asarray(tight.extents) * fig.dpi)
    if x0 < -0.5 or y0 < -0.5 or x1 > W + 0.5 or y1 > H + 0.5:
        buf = io.BytesIO()
        fig.savefig(buf, format="png", bbox_inches="tight", pad_inches=pad, dpi=fig.dpi)
        return buf.getvalue()
    p = pad * fig.dpi
    left, right = int(np.floor(x0 - p)), int(np.ceil(x1 + p))
    top, bottom = int(np.floor(H - y1 - p)), int(np.ceil(H - y0 + p))
    rgba = np.asarray(fig.canvas.buffer_rgba())
    face = np.array(mpl.colors.to_rgba(fig.get_facecolor(), fig.get_alpha()), float) * 255
    out = np.empty((bottom - top, right - left, 4), np.uint8)
    out[...] = np.round(face).astype(np.uint8)
    r0, r1, c0, c1 = max(top, 0), min(bottom, H), max(left, 0), min(right, W)
    out[r0 - top:r1 - top, c0 - left:c1 - left] = rgba[r0:r1, c0:c1]
    buf = io.BytesIO()
    Image.fromarray(out, "RGBA").save(buf, format="png")
    return buf.getvalue()


def draw_once() -> None:
    """Show this kernel's matplotlib figures as :func:`png_once` PNGs (the report's set-up cell calls it)."""
    from IPython import get_ipython
    from matplotlib.figure import Figure
    ip = get_ipython()
    if ip is not None:
        ip.display_formatter.formatters["image/png"].for_type(Figure, png_once)
