"""Figures of the finite-element chapter: deformed continuum mesh, mesh convergence.

The functions only draw what :mod:`stiffkit.fea` computed.
"""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

__all__ = ["plot_deformed", "plot_convergence", "plot_mesh", "auto_scale"]

_LOADS = ("$f_x$", "$f_y$", "$m_z$")


def auto_scale(result: Any, load: int = 0, fraction: float = 0.08) -> float:
    """Displacement magnification making the largest displacement ``fraction`` of the model size."""
    p = result.mesh.p
    size = float(np.ptp(p, axis=1).max())
    U = result.displacements[:, load]
    b = result.basis
    umax = float(np.hypot(U[b.nodal_dofs[0]], U[b.nodal_dofs[1]]).max())
    return fraction * size / umax if umax > 0 else 1.0


def plot_deformed(result: Any, load: int = 0, scale: float | None = None, ax: Any = None,
                  title: str | None = None, show_undeformed: bool = True) -> Any:
    """Deformed continuum mesh under one unit load, displacements magnified.

    Parameters
    ----------
    result : stiffkit.fea.continuum.ContinuumResult
    load : int
        0, 1, 2 for the unit load f_x, f_y, m_z at P.
    scale : float, optional
        Magnification of the displacements (default: :func:`auto_scale`).
    ax : matplotlib Axes, optional
    title : str, optional
    show_undeformed : bool
        Draw the undeformed outline in grey.

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4.5), layout="constrained")
    mesh, b = result.mesh, result.basis
    U = result.displacements[:, load]
    ux, uy = U[b.nodal_dofs[0]], U[b.nodal_dofs[1]]
    if scale is None:
        scale = auto_scale(result, load)
    p = mesh.p * 1e3  # mm
    q = (mesh.p + scale * np.vstack([ux, uy])) * 1e3
    mag = np.hypot(ux, uy)
    quads = q[:, mesh.t].transpose(2, 1, 0)  # (nel, 4, 2)
    if show_undeformed:
        f = mesh.facets[:, mesh.boundary_facets()]
        segs = p[:, f].transpose(2, 1, 0)
        ax.add_collection(LineCollection(segs, colors="0.6", linewidths=0.8, linestyles="--"))
    pc = PolyCollection(quads, array=mag[mesh.t].mean(axis=0) * 1e9, cmap="viridis",
                        edgecolors="k", linewidths=0.15)
    ax.add_collection(pc)
    cb = ax.figure.colorbar(pc, ax=ax, shrink=0.8)
    cb.set_label("|u| per unit load (nm/N)" if load < 2 else "|u| per unit moment (nm/(N m))")
    pts = result.params.get("boundary_points")
    if pts is not None and len(pts):
        ax.plot(q[0, pts], q[1, pts], "o", ms=2.5, color="tab:red", label="boundary points")
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(title or f"unit {_LOADS[load]} at P, displacements x{scale:.3g}")
    if pts is not None and len(pts):
        ax.legend(loc="best", fontsize=8)
    return ax


def plot_convergence(n_thick: Sequence[int], compliances: Sequence[np.ndarray] | Mapping[str, Sequence[np.ndarray]],
                     ax: Any = None, entries: Sequence[tuple[int, int]] = ((0, 0), (1, 1), (2, 2), (0, 2)),
                     reference: str = "finest") -> Any:
    """Relative change of compliance entries against the finest mesh.

    Parameters
    ----------
    n_thick : sequence of int
        Elements across the link height, one per mesh, increasing.
    compliances : sequence of (3, 3) arrays, or mapping label -> sequence
        Compliance of each mesh (one curve per entry and per label).
    entries : sequence of (row, col)
        Entries to plot.
    reference : "finest" or "successive"
        Compare with the finest mesh, or each mesh with the next one.

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4), layout="constrained")
    series = compliances if isinstance(compliances, Mapping) else {"": compliances}
    n = np.asarray(n_thick, float)
    names = "x y θ".split()
    styles = ["-", "--", ":", "-."]
    for s, (label, Cs) in enumerate(series.items()):
        Cs = np.asarray(Cs, float)
        for k, (i, j) in enumerate(entries):
            v = Cs[:, i, j]
            if reference == "finest":
                err = np.abs(v[:-1] - v[-1]) / abs(v[-1])
                x = n[:-1]
            else:
                err = np.abs(v[:-1] - v[1:]) / np.abs(v[1:])
                x = n[:-1]
            lab = f"C[{names[i]},{names[j]}]" + (f" {label}" if label else "")
            ax.loglog(x, np.maximum(err, 1e-16) * 100, "o" + styles[s % 4], color=f"C{k}", label=lab)
    from matplotlib.ticker import NullFormatter, ScalarFormatter
    ax.set_xticks(n[:-1])
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.axhline(0.5, color="0.5", lw=0.8)
    ax.text(n[0], 0.5, " 0.5 %", va="bottom", color="0.4", fontsize=8)
    ax.set_xlabel("elements across the link height")
    ax.set_ylabel("relative change (%) " + ("vs finest mesh" if reference == "finest" else "vs next mesh"))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return ax


def plot_mesh(result: Any, ax: Any = None, title: str | None = None) -> Any:
    """The continuum mesh with the clamped faces, the rigid region and P marked.

    Parameters
    ----------
    result : stiffkit.fea.continuum.ContinuumResult
    ax : matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4), layout="constrained")
    mesh = result.mesh
    p = mesh.p * 1e3
    quads = p[:, mesh.t].transpose(2, 1, 0)
    ax.add_collection(PolyCollection(quads, facecolors="0.92", edgecolors="0.35", linewidths=0.3))
    b = result.basis
    loc = b.doflocs * 1e3
    rig = result.params.get("rigid_dofs")
    if rig is not None:
        ax.plot(loc[0, rig], loc[1, rig], "s", ms=1.8, color="tab:orange", label="rigid region (tied to P)")
    cl = result.params.get("clamped_dofs")
    if cl is not None:
        ax.plot(loc[0, cl], loc[1, cl], "|", ms=6, color="tab:blue", label="clamped")
    P = result.params.get("point")
    if P is not None:
        ax.plot(P[0] * 1e3, P[1] * 1e3, "x", color="tab:red", ms=8, mew=2, label="P")
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(title or f"{mesh.t.shape[1]} Q2 elements, {result.ndofs} unknowns")
    ax.legend(fontsize=7, loc="best")
    return ax
