"""Drawings of planar mechanisms (chapter 2): links, joints, D-H frames, P, compliance ellipses."""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Ellipse, Polygon

from ..checks import is_infinite
from ..errors import InvalidParameterError

__all__ = ["draw_mechanism", "ellipse_axes", "draw_compliance_ellipse", "draw_ellipses",
           "matrix_text", "JOINT_STYLE"]

#: marker style of each joint kind
JOINT_STYLE = {
    "active": dict(marker="o", ms=9, mfc="tab:red", mec="k", label="active joint (finite K)"),
    "passive": dict(marker="o", ms=9, mfc="white", mec="k", label="passive joint (K = 0)"),
    "rigid": dict(marker="s", ms=8, mfc="k", mec="k", label="rigid joint (K = inf)"),
}


def _kind(k: Any) -> str:
    if is_infinite(k):
        return "rigid"
    return "passive" if float(k) == 0.0 else "active"


def _numeric(mechanism) -> None:
    if mechanism.symbolic:
        raise InvalidParameterError("mechanism", mechanism, "must be numeric to be drawn")


def draw_mechanism(mechanism: Any, ax: plt.Axes | None = None, *, frames: bool = True,
                   labels: bool = True, frame_size: float | None = None,
                   legend: bool = True) -> plt.Axes:
    """Draw a numeric planar :class:`~stiffkit.planar.Mechanism`.

    Flexible links are drawn as thick grey bars (width proportional to the
    section height when known), rigid links as black double lines; joints by
    kind (:data:`JOINT_STYLE`); base joints get a ground hatch; the D-H frames
    ``Sigma_ij`` (x red, y green; x along the outgoing link) and the point
    ``P`` (origin of ``Sigma_T``) are marked.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
    ax : Axes, optional
    frames : bool
        Draw the D-H frames.
    labels : bool
        Label joints ``ij`` and links ``L_ij``.
    frame_size : float, optional
        Arrow length of the frames (m); default 18 % of the shortest link.
    legend : bool
        Add a legend of the joint kinds.

    Returns
    -------
    Axes
    """
    _numeric(mechanism)
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4))
    lengths = [float(L) for a in mechanism.arms for L in a.lengths] or [0.1]
    size = frame_size if frame_size is not None else 0.18 * min(lengths)
    P = np.array([float(v) for v in mechanism.point])
    used = set()
    plate = []
    for i, arm in enumerate(mechanism.arms):
        pts = np.array([[float(x), float(y)] for x, y in arm.points])
        plate.append(pts[-1])
        for j, link in enumerate(arm.links):
            a, b = pts[j], pts[j + 1]
            if link is None:
                d = (b - a) / np.linalg.norm(b - a)
                n = np.array([-d[1], d[0]]) * 0.012 * max(lengths)
                for s in (1, -1):
                    ax.plot(*np.transpose([a + s * n, b + s * n]), color="k", lw=1.2, zorder=2)
            else:
                h = getattr(link, "height", None)
                lw = 4 + 250 * float(h) if h is not None else 6
                ax.plot(*np.transpose([a, b]), color="0.6", lw=min(lw, 12),
                        solid_capstyle="round", zorder=1)
            if labels:
                mid = 0.5 * (a + b)
                d = (b - a) / np.linalg.norm(b - a)
                off = np.array([-d[1], d[0]]) * 0.06 * max(lengths)
                ax.text(*(mid + off), f"$L_{{{i + 1}{j + 1}}}$", ha="center", va="center",
                        fontsize=9, color="0.25")
        # ground at the base joint
        g = pts[0]
        w = 0.06 * max(lengths)
        ax.plot([g[0] - w, g[0] + w], [g[1] - 0.6 * w, g[1] - 0.6 * w], color="k", lw=1.5)
        for t in np.linspace(-w, w, 5):
            ax.plot([g[0] + t, g[0] + t - 0.4 * w], [g[1] - 0.6 * w, g[1] - w], color="k", lw=0.8)
        ax.plot([g[0], g[0]], [g[1], g[1] - 0.6 * w], color="k", lw=1.5)
        for j, k in enumerate(arm.joints):
            kind = _kind(k)
            style = dict(JOINT_STYLE[kind])
            lab = style.pop("label")
            ax.plot(*pts[j], ls="none", zorder=4, label=None if kind in used else lab, **style)
            used.add(kind)
            if labels:
                ax.text(pts[j][0] + 0.035 * max(lengths), pts[j][1] - 0.06 * max(lengths),
                        f"{i + 1}{j + 1}", fontsize=8, color="tab:blue")
        if frames:
            for j in range(arm.m):
                (x0, y0), (c, s) = arm.frame(j)
                o = np.array([float(x0), float(y0)])
                c, s = float(c), float(s)
                ax.annotate("", o + size * np.array([c, s]), o,
                            arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.2), zorder=5)
                ax.annotate("", o + size * np.array([-s, c]), o,
                            arrowprops=dict(arrowstyle="->", color="tab:green", lw=1.2), zorder=5)
    plate = np.array(plate)
    distinct = np.unique(np.round(plate, 12), axis=0)
    if len(distinct) >= 2:
        hull = np.vstack([distinct, P[None]])
        centre = hull.mean(axis=0)
        order = np.argsort(np.arctan2(hull[:, 1] - centre[1], hull[:, 0] - centre[0]))
        ax.add_patch(Polygon(hull[order], closed=True, fc="tab:orange", alpha=0.25, ec="tab:orange",
                             zorder=0, label="top plate"))
    ax.plot(*P, marker="*", ms=15, color="tab:orange", mec="k", ls="none", zorder=6,
            label=r"$P$ (origin of $\Sigma_T$)")
    if frames:
        ax.plot([], [], color="tab:red", label=r"$x_{ij}$ (D-H, along the outgoing link)")
        ax.plot([], [], color="tab:green", label=r"$y_{ij}$")
    ax.set_aspect("equal")
    ax.margins(0.15)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if legend:
        ax.legend(fontsize=7, loc="best", framealpha=0.85)
    return ax


def ellipse_axes(C: Any) -> tuple[np.ndarray, np.ndarray]:
    """Semi-axes (eigenvalues, descending) and directions (columns) of a 2x2 compliance.

    The ellipse is the set of deflections ``C f`` of the point under unit
    forces ``|f| = 1``; its semi-axes are the eigenvalues of ``C`` (m/N).
    """
    C = np.asarray(C, float)
    if C.shape != (2, 2):
        raise InvalidParameterError("C", C, "must be a 2x2 translational compliance")
    w, V = np.linalg.eigh(0.5 * (C + C.T))
    order = np.argsort(w)[::-1]
    return w[order], V[:, order]


def draw_compliance_ellipse(C: Any, center: Sequence[float] = (0.0, 0.0), scale: float = 1.0,
                            ax: plt.Axes | None = None, **kwargs) -> plt.Axes:
    """Draw the compliance ellipse of a 2x2 ``C`` at ``center``, magnified by ``scale``.

    ``scale`` converts m/N to drawing units (m per N of unit force), so the
    ellipse is the deflection under a force of ``scale`` newtons.
    """
    if ax is None:
        _, ax = plt.subplots()
    w, V = ellipse_axes(C)
    angle = math.degrees(math.atan2(V[1, 0], V[0, 0]))
    style = dict(fill=False, lw=1.8)
    style.update(kwargs)
    ax.add_patch(Ellipse(tuple(center), 2 * scale * w[0], 2 * scale * w[1], angle=angle, **style))
    return ax


def draw_ellipses(compliances: Mapping[str, Any], ax: plt.Axes | None = None,
                  unit: float = 1e-7) -> plt.Axes:
    """Translational compliance ellipses of several cases about one origin.

    Parameters
    ----------
    compliances : mapping label -> 2x2 compliance (m/N)
    unit : float
        Axis unit (m/N) for the labels.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(4.5, 4.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    r = 0.0
    for n, (label, C) in enumerate(compliances.items()):
        w, V = ellipse_axes(C)
        r = max(r, w[0] / unit)
        draw_compliance_ellipse(np.asarray(C) / unit, ax=ax, ec=colors[n % len(colors)], label=label)
        ax.plot(*np.transpose([-w[0] / unit * V[:, 0], w[0] / unit * V[:, 0]]),
                color=colors[n % len(colors)], lw=0.6, ls=":")
    ax.set_xlim(-1.15 * r, 1.15 * r)
    ax.set_ylim(-1.15 * r, 1.15 * r)
    ax.set_aspect("equal")
    ax.axhline(0, color="0.8", lw=0.6)
    ax.axvline(0, color="0.8", lw=0.6)
    exp = int(round(math.log10(unit)))
    ax.set_xlabel(f"deflection x per N ($10^{{{exp}}}$ m/N)")
    ax.set_ylabel(f"deflection y per N ($10^{{{exp}}}$ m/N)")
    ax.legend(fontsize=8)
    return ax


def matrix_text(M: Any, unit: float | None = None, digits: int = 4) -> str:
    """A 3x3 (or any) matrix as aligned text, optionally in units of ``unit``."""
    A = np.asarray(M, float)
    if unit is None:
        unit = 10.0 ** math.floor(math.log10(np.max(np.abs(A)))) if np.any(A) else 1.0
    B = A / unit
    rows = ["  ".join(f"{v: .{digits}g}".rjust(digits + 6) for v in row) for row in B]
    exp = int(round(math.log10(unit)))
    return "\n".join(rows) + f"\n(x 1e{exp})"
