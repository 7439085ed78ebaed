"""Drawings for the force-redundant mechanism (Nagai & Liu §V, Fig. 7; chapter 4).

* :func:`draw_fig7` -- the mechanism (via :func:`stiffkit.plotting.planar.draw_mechanism`)
  with the plate drawn as a bar, its length ``L_T`` and the joint angles.
* :func:`stiffness_ellipse_axes`, :func:`draw_stiffness_ellipse` -- the
  translational stiffness ellipse of the plate: the forces ``K_tt d`` needed
  for unit displacements ``|d| = 1`` of ``P`` with the plate rotation held
  (``K_tt`` = the 2x2 translational block of the 3x3 stiffness); semi-axes are
  the eigenvalues of ``K_tt`` (N/m).
* :func:`draw_pose_ellipses` -- those ellipses at several plate poses.
* :func:`plot_redistribution`, :func:`plot_internal_force` -- the redundancy
  study and the internal-force illustration.

Figures never compute stiffness themselves; they take matrices or call the package.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Ellipse

from ..errors import InvalidParameterError
from .planar import draw_mechanism

__all__ = ["draw_fig7", "stiffness_ellipse_axes", "draw_stiffness_ellipse", "draw_pose_ellipses",
           "plot_redistribution", "plot_internal_force", "matrix_lines"]


def draw_fig7(mechanism: Any, ax: plt.Axes | None = None, *, angles: bool = True,
              frames: bool = False, legend: bool = True, title: str | None = None) -> plt.Axes:
    """Draw a numeric Fig. 7 mechanism: arms, joints by kind, the plate bar, ``P``, ``L_T``, ``theta_ij``.

    Parameters
    ----------
    mechanism : Mechanism
        From :func:`stiffkit.papers.nagai_liu_redundant.fig7_mechanism` (two arms of three joints).
    angles : bool
        Annotate the relative joint angles and the plate angle.
    frames : bool
        Draw the D-H frames (passed to ``draw_mechanism``).
    """
    from ..papers.nagai_liu_redundant import pose_angles

    if mechanism.symbolic:
        raise InvalidParameterError("mechanism", mechanism, "must be numeric to be drawn")
    if len(mechanism.arms) != 2 or any(a.m != 3 for a in mechanism.arms):
        raise InvalidParameterError("mechanism", mechanism, "must have two arms of three joints")
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5))
    draw_mechanism(mechanism, ax=ax, frames=frames, legend=False)
    b1 = np.array([float(v) for v in mechanism.arms[0].points[-1]])
    b2 = np.array([float(v) for v in mechanism.arms[1].points[-1]])
    ax.plot(*np.transpose([b1, b2]), color="tab:orange", lw=7, solid_capstyle="butt", zorder=3,
            alpha=0.8)
    size = mechanism.size()
    LT = float(np.linalg.norm(b1 - b2))
    d = (b1 - b2) / LT if LT > 0 else np.array([1.0, 0.0])
    n = np.array([-d[1], d[0]])
    mid = 0.5 * (b1 + b2) + 0.09 * size * n
    if LT > 0:
        ax.text(*mid, r"$L_T$", color="tab:orange", ha="center", va="center", fontsize=10)
    if angles:
        a = pose_angles(mechanism)
        txt = "\n".join([
            rf"$\theta_{{11}}={math.degrees(a['theta11']):.1f}^\circ$, "
            rf"$\theta_{{12}}={math.degrees(a['theta12']):.1f}^\circ$",
            rf"$\theta_{{21}}={math.degrees(a['theta21']):.1f}^\circ$, "
            rf"$\theta_{{22}}={math.degrees(a['theta22']):.1f}^\circ$",
            rf"$\varphi={math.degrees(a['phi']):.1f}^\circ$ (relative D-H angles)"])
        ax.text(0.02, 0.02, txt, transform=ax.transAxes, fontsize=8, va="bottom",
                bbox=dict(fc="white", ec="0.8", alpha=0.9))
    if legend:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), framealpha=0.85)
    if title:
        ax.set_title(title)
    return ax


def stiffness_ellipse_axes(K: Any) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (descending, N/m) and eigenvectors (columns) of the translational block ``K[:2, :2]``."""
    K = np.asarray(K, float)
    if K.shape not in ((2, 2), (3, 3)):
        raise InvalidParameterError("K", K, "must be a 2x2 or 3x3 stiffness")
    Ktt = K[:2, :2]
    w, V = np.linalg.eigh(0.5 * (Ktt + Ktt.T))
    order = np.argsort(w)[::-1]
    return w[order], V[:, order]


def draw_stiffness_ellipse(K: Any, center: Sequence[float] = (0.0, 0.0), scale: float = 1.0,
                           ax: plt.Axes | None = None, axes_lines: bool = False,
                           **kwargs) -> plt.Axes:
    """The translational stiffness ellipse of ``K`` at ``center``, semi-axes ``scale * eig(K_tt)``.

    ``scale`` converts N/m into drawing units (m per N/m).
    """
    if ax is None:
        _, ax = plt.subplots()
    w, V = stiffness_ellipse_axes(K)
    angle = math.degrees(math.atan2(V[1, 0], V[0, 0]))
    style = dict(fill=False, lw=1.6, ec="tab:purple")
    style.update(kwargs)
    ax.add_patch(Ellipse(tuple(center), 2 * scale * w[0], 2 * scale * w[1], angle=angle, **style))
    if axes_lines:
        c = np.asarray(center, float)
        for k in range(2):
            ax.plot(*np.transpose([c - scale * w[k] * V[:, k], c + scale * w[k] * V[:, k]]),
                    color=style["ec"], lw=0.6, ls=":")
    return ax


def draw_pose_ellipses(items: Sequence[tuple[Any, Any]], ax: plt.Axes | None = None,
                       scale: float | None = None, base_mechanism: Any = None,
                       cmap: str = "viridis") -> plt.Axes:
    """Stiffness ellipses at several poses: ``items`` is a sequence of ``(mechanism, K)``.

    Each ellipse is drawn at its plate centre, coloured by its smallest
    eigenvalue; ``base_mechanism`` (optional) is drawn faintly underneath.
    ``scale`` defaults to making the largest semi-axis 40 % of the spacing.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 5))
    if base_mechanism is not None:
        draw_fig7(base_mechanism, ax=ax, angles=False, legend=False)
        for art in list(ax.lines) + list(ax.patches) + list(ax.texts):
            art.set_alpha(0.25)
            art.set_clip_on(True)       # labels stay inside when the caller zooms in
    centres = np.array([[float(v) for v in m.point] for m, _ in items])
    eig = [stiffness_ellipse_axes(K)[0] for _, K in items]
    wmax = max(e[0] for e in eig)
    wmin = np.array([e[1] for e in eig])
    if scale is None:
        if len(centres) > 1:
            dd = np.linalg.norm(centres[:, None] - centres[None], axis=-1)
            spacing = np.min(dd[dd > 0])
        else:
            spacing = 0.02
        scale = 0.45 * spacing / wmax
    norm = plt.Normalize(wmin.min(), wmin.max() if wmin.max() > wmin.min() else wmin.min() + 1)
    cm = plt.get_cmap(cmap)
    for (m, K), c, e in zip(items, centres, wmin):
        draw_stiffness_ellipse(K, c, scale, ax=ax, ec=cm(norm(e)), lw=1.4)
        ax.plot(*c, ".", color="0.3", ms=3)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cm)
    cb = plt.colorbar(sm, ax=ax, shrink=0.8)
    cb.set_label(r"smallest eigenvalue of $K_{tt}$ (N/m)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return ax


def plot_redistribution(shares: Sequence[float], entries: Mapping[str, Sequence[float]],
                        ax: plt.Axes | None = None, unit: str = "") -> plt.Axes:
    """Curves of stiffness entries (or other quantities) against the share ``s`` of ``K_J12``.

    ``entries`` maps a label to values, one per share.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4))
    for label, vals in entries.items():
        ax.plot(shares, vals, label=label, lw=1.8)
    ax.axvline(0.0, color="0.8", lw=0.8)
    ax.set_xlabel(r"share $s$: $K_{J12} = \frac{S}{2}(1+s)$, $K_{J22} = \frac{S}{2}(1-s)$")
    if unit:
        ax.set_ylabel(unit)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return ax


def plot_internal_force(stiffnesses: Sequence[float], curves: Mapping[str, Sequence[float]],
                        ax: plt.Axes | None = None, ylabel: str = "|plate force| (N)") -> plt.Axes:
    """Log-log curves of the internal force against the actuator (servo) stiffness."""
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4))
    for label, vals in curves.items():
        ax.loglog(stiffnesses, np.abs(np.asarray(vals, float)), label=label, lw=1.8, marker="o", ms=3)
    ax.set_xlabel("actuator stiffness $k$ (N m/rad)")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return ax


def matrix_lines(K: Any, names: Sequence[str] = ("x", "y", "θ")) -> str:
    """A 3x3 stiffness as text with its units (N/m, N, N m/rad), 4 significant digits."""
    K = np.array(K, float)
    K[np.abs(K) < 1e-12 * np.max(np.abs(K))] = 0.0    # rounding noise of float geometry
    rows = []
    for r in range(3):
        rows.append("  ".join(f"{K[r, c]: .4e}" for c in range(3)))
    return "\n".join(rows) + "\n(rows/cols x, y, θ: N/m, N, N m/rad)"
