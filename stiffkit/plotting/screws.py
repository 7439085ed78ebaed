"""Drawings of the eigenscrew decomposition: six screw springs (Li & Xu Fig. 9).

Every number drawn comes from :func:`stiffkit.screws.eigenscrews`; nothing
here computes a stiffness.
"""
from __future__ import annotations

from typing import Any, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from ..checks import check_array, check_positive
from ..errors import InvalidParameterError
from .puu import _SUB  # subscript digits (plain text, no mathtext)
from ..screws import Eigenscrews, centre_of_stiffness, eigenscrews

__all__ = ["helix", "screw_spring_geometry", "draw_screw_springs", "draw_centre_section", "SPRING_COLOURS"]

#: one colour per spring s1..s6
SPRING_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b")


def _frame(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors u, v with (u, v, n) right-handed and orthonormal."""
    trial = np.eye(3)[np.argmin(np.abs(n))]
    u = np.cross(n, trial)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def helix(centre: Any, direction: Any, length: float, radius: float, turns: float = 3.0,
          right_handed: bool = True, samples: int = 200) -> np.ndarray:
    """Points of a helix glyph along an axis.

    Parameters
    ----------
    centre : array_like, shape (3,)
        Middle of the helix on its axis (m).
    direction : array_like, shape (3,)
        Axis direction (normalised here).
    length, radius : float
        Axial length and radius of the glyph (m).
    turns : float
        Number of turns.
    right_handed : bool
        Right-handed (advances along ``direction`` when turning
        counter-clockwise about it) or left-handed.

    Returns
    -------
    ndarray, shape (samples, 3)
    """
    c = check_array("centre", centre, (3,))
    n = check_array("direction", direction, (3,))
    n = n / np.linalg.norm(n)
    length = check_positive("length", length)
    radius = check_positive("radius", radius)
    u, v = _frame(n)
    s = np.linspace(0.0, 2 * np.pi * turns, samples)
    hand = 1.0 if right_handed else -1.0
    axial = (s / s[-1] - 0.5) * length
    return (c + axial[:, None] * n + radius * (np.cos(s)[:, None] * u
                                                + hand * np.sin(s)[:, None] * v))


def screw_spring_geometry(screws: Eigenscrews | Any, origin: Any = (0.0, 0.0, 0.0),
                          half_length: float | None = None, radius: float | None = None,
                          outlines: Sequence[Any] = (), centre: bool = True) -> dict:
    """What :func:`draw_screw_springs` draws, as coordinates (m, in the drawing frame).

    Returns
    -------
    dict
        ``origin`` (3,); ``axes`` (6, 2, 3) end points of each spring's axis; ``glyphs`` list of 6
        helices (samples, 3); ``points`` (6, 3) the ``r_i``; ``labels`` the six legend labels;
        ``outlines`` the closed polylines (m + 1, 3); ``centre`` (3,) the centre of stiffness (or
        None); ``mid`` (3,) and ``half`` the cube the limits span.
    """
    es = screws if isinstance(screws, Eigenscrews) else eigenscrews(screws)
    o = check_array("origin", origin, (3,))
    r = es.point + o
    spread = float(np.abs(es.point).max())
    if half_length is None:
        half_length = max(0.6 * spread, 0.02)
    half_length = check_positive("half_length", half_length)
    radius = half_length / 8 if radius is None else check_positive("radius", radius)
    pts = [o]
    closed_outlines = []
    for poly in outlines:
        poly = check_array("outlines[...]", poly, (None, 3))
        closed_outlines.append(np.vstack([poly, poly[:1]]))
        pts.append(poly)
    axes, glyphs, labels = [], [], []
    for i in range(6):
        n, h, k = es.direction[i], es.pitch[i], es.spring_constant[i]
        line = np.array([r[i] - half_length * n, r[i] + half_length * n])
        side = 1.0 if h > 0 else -1.0
        glyph = helix(r[i] + side * 0.55 * half_length * n, n, 0.6 * half_length, radius,
                      turns=3.5, right_handed=h > 0)
        axes.append(line)
        glyphs.append(glyph)
        pts += [line, glyph]
        hand = "right" if h > 0 else "left"
        labels.append(f"s{_SUB[i + 1]}: k = {k:.4g} N/m, h = {1e3 * h:+.3g} mm ({hand})")
    c = None
    if centre:
        c = centre_of_stiffness(es.stiffness()) + o
        pts.append(c)
    allp = np.vstack([np.atleast_2d(p) for p in pts])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    return dict(origin=o, axes=np.array(axes), glyphs=glyphs, points=r, labels=labels,
                outlines=closed_outlines, centre=c, mid=0.5 * (lo + hi), half=0.5 * (hi - lo).max() * 1.05)


def draw_screw_springs(screws: Eigenscrews | Any, origin: Any = (0.0, 0.0, 0.0), ax=None,
                       half_length: float | None = None, radius: float | None = None,
                       outlines: Sequence[Any] = (), centre: bool = True,
                       legend: bool = True, title: str | None = None):
    """Draw the six screw springs of a stiffness around its reference point (Fig. 9).

    Spring ``i`` is drawn as its axis, the line through ``origin + r_i``
    along ``n_i``, with a helix glyph whose handedness is the sign of the
    pitch ``h_i`` (right-handed for ``h_i > 0``).  The glyph of a spring of
    positive pitch sits on the ``+n_i`` side of ``r_i`` and that of negative
    pitch on the ``-n_i`` side, so that two collinear springs (a compliant
    axis) stay readable.  The small dot on each axis is ``r_i``.

    Parameters
    ----------
    screws : Eigenscrews or array_like (6, 6)
        A decomposition, or a stiffness to decompose.
    origin : array_like, shape (3,)
        Position of the reference point in the drawing frame (m), e.g. the
        platform centre P in the base frame.
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        Created if not given.
    half_length : float, optional
        Half length of each drawn axis (m); default from the spread of the
        ``r_i``.
    radius : float, optional
        Helix radius (m); default ``half_length / 8``.
    outlines : sequence of array_like (m, 3)
        Polylines to draw in grey for context (the platform, say).
    centre : bool
        Mark the centre of stiffness (needs the stiffness, rebuilt by eq. (25)).
    legend, title
        Decorations.

    Returns
    -------
    Axes3D
    """
    es = screws if isinstance(screws, Eigenscrews) else eigenscrews(screws)
    g = screw_spring_geometry(es, origin, half_length, radius, outlines, centre)
    if ax is None:
        fig = plt.figure(figsize=(9.0, 5.4))
        ax = fig.add_subplot(projection="3d")
    for closed in g["outlines"]:
        ax.plot(*closed.T, color="0.55", lw=1.5)
    handles = []
    for i in range(6):
        col = SPRING_COLOURS[i]
        ax.plot(*g["axes"][i].T, color=col, lw=1.2, alpha=0.8)
        ax.plot(*g["glyphs"][i].T, color=col, lw=2.2)
        ax.scatter(*g["points"][i], color=col, s=14, depthshade=False)
        handles.append(Line2D([], [], color=col, lw=2.2, label=g["labels"][i]))
    o = g["origin"]
    ax.scatter(*o, color="k", s=30, depthshade=False)
    ax.text(*o, "  P", color="k")
    if centre:
        c = g["centre"]
        ax.scatter(*c, color="k", marker="*", s=120, depthshade=False)
        ax.text(*c, "  centre", color="k")
        handles.append(Line2D([], [], color="k", marker="*", ls="", ms=10, label="centre of stiffness"))
    mid, half = g["mid"], g["half"]
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.tick_params(labelsize=7)
    if legend:
        ax.legend(handles=handles, loc="upper left", fontsize=8, bbox_to_anchor=(1.05, 1.0),
                  frameon=False)
    if title:
        ax.set_title(title, fontsize=10)
    return ax


def draw_centre_section(X: Any, Y: Any, offset: Any, ax=None, colour: Any = None,
                        colour_label: str = "", scale: float | None = None, every: int = 1,
                        xlabel: str = "x (m)", ylabel: str = "y (m)", title: str | None = None):
    """Map of where the centre of stiffness sits over a section of the workspace.

    Arrows from each platform position ``(X, Y)`` show the in-plane
    components of the centre's offset from the platform centre; the colour
    is any scalar (for example the out-of-plane offset).

    Parameters
    ----------
    X, Y : array_like, shape (m, n)
        Platform positions in the section (m); NaN offsets are skipped.
    offset : array_like, shape (m, n, 2)
        In-plane components of the centre's offset (m).
    colour : array_like, shape (m, n), optional
        Scalar for the background colour map.
    scale : float, optional
        Arrow scale (data units per m of offset); default 1 (true length).
    every : int
        Draw an arrow at every ``every``-th grid point in each direction
        (the colour map uses all of them).

    Returns
    -------
    Axes
    """
    X = np.asarray(X, dtype=float)
    Y = np.asarray(Y, dtype=float)
    off = check_array("offset", offset, (2,), allow_batch=True)
    if ax is None:
        _, ax = plt.subplots(figsize=(5.6, 4.8))
    if colour is not None:
        pc = ax.pcolormesh(X, Y, np.asarray(colour, dtype=float), shading="auto", cmap="viridis")
        plt.colorbar(pc, ax=ax, label=colour_label)
    s = 1.0 if scale is None else check_positive("scale", scale)
    if int(every) != every or every < 1:
        raise InvalidParameterError("every", every, "must be a positive integer")
    sub = (slice(None, None, int(every)), slice(None, None, int(every)))
    X, Y, off = X[sub], Y[sub], off[sub]
    ax.quiver(X, Y, off[..., 0] * s, off[..., 1] * s, angles="xy", scale_units="xy", scale=1.0,
              color="w" if colour is not None else "k", width=0.004)
    ax.set_aspect("equal")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    return ax
