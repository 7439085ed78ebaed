"""Figures of the 3-PUU chapter (Li & Xu 2008): the machine in 3-D, its workspace
(Fig. 4), the compliant displacements (Figs. 5-6), the eigenvalue maps (Fig. 7)
and the design sweeps (Fig. 8).

The functions only draw what :mod:`stiffkit.puu` and :mod:`stiffkit.indices`
compute.  Lengths are drawn in mm, stiffnesses in the units of K.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np

from ..errors import InvalidParameterError

# subscript and superscript digits for labels: plain text, no mathtext (whose parser costs a process
# about 0.2 s to build the first time a figure uses it: a report's first figure)
_SUB = "₀₁₂₃₄₅₆₇₈₉"
from ..display import _SUP  # noqa: E402  (superscript digits, the one table of stiffkit.display)

__all__ = ["draw_machine", "machine_geometry", "machine_view", "eigenvalue_label", "plot_workspace_3d", "plot_workspace_sections", "plot_eigen_maps",
           "plot_sweeps", "plot_trajectory", "plot_displacements"]

_LEG_COLOURS = ("tab:red", "tab:green", "tab:blue")


def eigenvalue_label(name: str, scale: float = 1.0) -> str:
    """Axis label of an eigenvalue of the 3-PUU's K drawn divided by ``scale`` (a power of ten).

    K mixes N/m and N m/rad, so its eigenvalues have no single unit: they are given in SI units (of the
    entries), in multiples of the power of ten, never as a formatter's offset text.

    >>> eigenvalue_label("maximum", 1e8)
    'maximum eigenvalue of K (10⁸ SI units)'
    >>> eigenvalue_label("minimum")
    'minimum eigenvalue of K (SI units)'
    """
    k = round(math.log10(scale))
    if scale <= 0 or not math.isclose(scale, 10.0 ** k):
        raise InvalidParameterError("scale", scale, "must be a power of ten")
    return f"{name} eigenvalue of K (SI units)" if k == 0 else f"{name} eigenvalue of K (10{str(k).translate(_SUP)} SI units)"


def plain_ticks(axis: Any) -> None:
    """Plain tick labels on ``axis`` (no offset, no scientific multiplier): the label carries the scale."""
    from matplotlib.ticker import ScalarFormatter
    f = ScalarFormatter(useOffset=False)
    f.set_scientific(False)
    axis.set_major_formatter(f)


def _ax3d(ax: Any, figsize=(6, 5.5)) -> Any:
    import matplotlib.pyplot as plt
    if ax is None:
        fig = plt.figure(figsize=figsize, layout="constrained")
        ax = fig.add_subplot(projection="3d")
    return ax


def draw_machine(model: Any, p: Any | None = None, ax: Any = None, title: str | None = None,
                 show_frames: bool = True) -> Any:
    """The machine at pose p in 3-D: base circle, rails (full stroke), sliders, legs, platform.

    Parameters
    ----------
    model : stiffkit.puu.PUU3
    p : array_like, shape (3,), optional
        Platform centre (m); home by default.  Must be reachable.
    ax : 3-D Axes, optional
    title : str, optional
    show_frames : bool
        Draw the base frame O{x, y, z} and the platform frame at P.

    Returns
    -------
    matplotlib 3-D Axes
    """
    ax = _ax3d(ax)
    g = machine_geometry(model, p)
    ax.plot(*g["circle"], color="0.6", lw=0.8)
    ax.plot(*g["base"].T, color="0.3", lw=1.5, label="base A₁A₂A₃")
    for i in range(3):
        c = _LEG_COLOURS[i]
        ax.plot(*g["rails"][i].T, color="0.45", lw=4, alpha=0.5, solid_capstyle="butt")
        ax.plot(*g["legs"][i].T, color=c, lw=2.5, label=g["leg_labels"][i])
        ax.scatter(*g["legs"][i][0], color=c, s=30, depthshade=False)
        ax.scatter(*g["legs"][i][1], color=c, s=18, depthshade=False)
        ax.text(*g["A_labels"][i], f"A{_SUB[i + 1]}", fontsize=8)
    ax.plot(*g["platform"].T, color="k", lw=1.8)
    ax.plot_trisurf(*g["plate"].T, color="0.8", alpha=0.5)
    ax.scatter(*g["P"], color="k", s=25, marker="x", depthshade=False)
    ax.text(*(g["P"] + [0, 0, -25]), "P", fontsize=9)
    if show_frames:
        s = 0.6 * model.b * 1e3
        for origin in (np.zeros(3), g["P"]):
            for e, col in zip(np.eye(3), ("r", "g", "b")):
                ax.quiver(*origin, *(s * e), color=col, lw=1, arrow_length_ratio=0.15)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    _machine_limits(ax, g)
    ax.legend(loc="upper left", fontsize=7)
    ax.set_title(title or g["title"])
    return ax


def machine_geometry(model: Any, p: Any | None = None) -> dict:
    """What :func:`draw_machine` draws, in mm: the lines, points and labels of the machine at pose p.

    Returns
    -------
    dict
        ``circle`` (3, 121) the base circle; ``base`` (4, 3) and ``platform`` (4, 3) closed triangles;
        ``plate`` (3, 3) the platform's joints B_i; ``rails`` and ``legs`` (3, 2, 3) end points (a
        leg from its slider C_i to B_i); ``A_labels`` (3, 3) where ``A_i`` is written; ``P`` (3,);
        ``leg_labels`` (legend, with the strokes d_i); ``lim``, ``zlo`` the limits; ``title``.
        Raises what ``model.ik`` raises out of reach.
    """
    p = model.home() if p is None else np.asarray(p, float)
    d = model.ik(p)                              # raises if out of reach
    L = model.legs(p)
    mm = 1e3
    t = np.linspace(0, 2 * np.pi, 121)
    A = L["A"]
    rails = np.array([[(A[i] - model.stroke * model.h[i]) * mm, (A[i] + model.stroke * model.h[i]) * mm]
                      for i in range(3)])
    # (rounded, + 0.0: a stroke that rounds to zero reads "0.0 mm", never "-0.0 mm")
    labels = [f"leg {i + 1} (d{_SUB[i + 1]} = {round(d[i] * mm, 1) + 0.0:.1f} mm)" for i in range(3)]
    return dict(circle=np.array([model.a * np.cos(t) * mm, model.a * np.sin(t) * mm, 0 * t]),
                base=np.vstack([A, A[:1]]) * mm, rails=rails,
                legs=np.stack([L["C"] * mm, L["B"] * mm], axis=1), leg_labels=labels,
                A_labels=A * mm * 1.08, platform=np.vstack([L["B"], L["B"][:1]]) * mm, plate=L["B"] * mm,
                P=p * mm, lim=1.1 * model.a * mm,
                zlo=min(p[2] * mm - 30, float(np.min(L["C"][:, 2])) * mm - 30),
                title=f"3-PUU at P = ({p[0] * mm:.0f}, {p[1] * mm:.0f}, {p[2] * mm:.0f}) mm")


def _machine_limits(ax, g):
    lim, zlo = g["lim"], g["zlo"]
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(zlo, 40)
    ax.set_box_aspect((2 * lim, 2 * lim, 40 - zlo))


def machine_view(ax: Any, box_aspect: Sequence[float] | None = None) -> Any:
    """:func:`draw_machine` (without frames) built once in the 3-D axes ``ax``, redrawn in place.

    Returns
    -------
    callable
        ``update(model, p=None, title=None)`` moves every artist to the machine at pose p (the
        artists are kept: no clearing). ``box_aspect`` replaces the machine's box aspect if given.
    """
    circle, = ax.plot([], [], [], color="0.6", lw=0.8)
    base, = ax.plot([], [], [], color="0.3", lw=1.5, label="base A₁A₂A₃")
    legs = []
    for i in range(3):
        c = _LEG_COLOURS[i]
        legs.append((ax.plot([], [], [], color="0.45", lw=4, alpha=0.5, solid_capstyle="butt")[0],
                     ax.plot([], [], [], color=c, lw=2.5, label=f"leg {i + 1}")[0],
                     ax.plot([], [], [], "o", color=c, ms=30 ** 0.5, mew=1.5, ls="none")[0],   # scatter s=30
                     ax.plot([], [], [], "o", color=c, ms=18 ** 0.5, mew=1.5, ls="none")[0],   # s=18
                     ax.text(0.0, 0.0, 0.0, f"A{_SUB[i + 1]}", fontsize=8)))
    platform, = ax.plot([], [], [], color="k", lw=1.8)
    plate = [None]
    p_mark, = ax.plot([], [], [], "x", color="k", ms=5.0, mew=1.5, ls="none")                  # s=25
    p_text = ax.text(0.0, 0.0, 0.0, "P", fontsize=9)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    legend = ax.legend(loc="upper left", fontsize=7)
    texts = legend.get_texts()
    title_artist = ax.set_title("")

    def update(model: Any, p: Any | None = None, title: str | None = None) -> None:
        g = machine_geometry(model, p)
        circle.set_data_3d(*g["circle"])
        base.set_data_3d(*g["base"].T)
        for i, (rail, leg, c_dot, b_dot, a_text) in enumerate(legs):
            rail.set_data_3d(*g["rails"][i].T)
            leg.set_data_3d(*g["legs"][i].T)
            c_dot.set_data_3d(*g["legs"][i][:1].T)
            b_dot.set_data_3d(*g["legs"][i][1:].T)
            a_text.set_position_3d(g["A_labels"][i])
            texts[1 + i].set_text(g["leg_labels"][i])
        platform.set_data_3d(*g["platform"].T)
        if plate[0] is not None:
            plate[0].remove()
        plate[0] = ax.plot_trisurf(*g["plate"].T, color="0.8", alpha=0.5)
        p_mark.set_data_3d(*g["P"][:, None])
        p_text.set_position_3d(g["P"] + [0, 0, -25])
        _machine_limits(ax, g)
        if box_aspect is not None:
            ax.set_box_aspect(box_aspect)
        title_artist.set_text(title or g["title"])
    return update


def plot_workspace_3d(points: np.ndarray, ax: Any = None, cube: np.ndarray | None = None,
                      title: str = "Reachable workspace", max_points: int = 6000) -> Any:
    """Scatter of the boundary of a reachable set (Fig. 4).

    Parameters
    ----------
    points : ndarray, shape (n, 3)
        Reachable poses (m); typically the boundary cells of the grid mask.
    cube : ndarray, shape (2, 3), optional
        Lower and upper corner of the usable cube to outline (m).
    max_points : int
        Subsample (seeded) to keep the figure light.
    """
    ax = _ax3d(ax)
    pts = np.asarray(points, float)
    if len(pts) > max_points:
        pts = pts[np.random.default_rng(0).choice(len(pts), max_points, replace=False)]
    mm = 1e3
    sc = ax.scatter(pts[:, 0] * mm, pts[:, 1] * mm, pts[:, 2] * mm, c=pts[:, 2] * mm, s=2,
                    cmap="viridis", alpha=0.6, depthshade=False)
    if cube is not None:
        lo, hi = np.asarray(cube, float) * mm
        import itertools
        corners = np.array(list(itertools.product(*zip(lo, hi))))
        for i, j in itertools.combinations(range(8), 2):
            if np.sum(corners[i] != corners[j]) == 1:
                ax.plot(*zip(corners[i], corners[j]), color="k", lw=1)
    ax.figure.colorbar(sc, ax=ax, shrink=0.6, label="z (mm)")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title(title)
    ax.set_box_aspect(np.ptp(pts, axis=0) + 1e-9)
    return ax


def plot_workspace_sections(model: Any, z_values: Sequence[float], half: float = 0.15,
                            n: int = 121, xz_range: tuple[float, float] = (-0.4, 0.0),
                            axes: Any = None) -> Any:
    """Sections of the reachable workspace: x-y planes at heights z and the x-z plane y = 0.

    Returns
    -------
    ndarray of Axes
    """
    import matplotlib.pyplot as plt
    from ..indices import section_grid
    nz = len(z_values)
    if axes is None:
        _, axes = plt.subplots(1, nz + 1, figsize=(3.2 * (nz + 1), 3.4), layout="constrained")
    mm = 1e3
    for ax, z in zip(axes[:nz], z_values):
        G = section_grid(z, half, n)
        ok = model.within_limits(G)
        ax.contourf(G[..., 0] * mm, G[..., 1] * mm, ok.astype(float), levels=[0.5, 1.5], colors=["tab:blue"],
                    alpha=0.5)
        ax.contour(G[..., 0] * mm, G[..., 1] * mm, ok.astype(float), levels=[0.5], colors="tab:blue")
        ax.set_aspect("equal")
        ax.set_title(f"z = {z * mm:.0f} mm", fontsize=9)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
    ax = axes[nz]
    xs = np.linspace(-half, half, n)
    zs = np.linspace(*xz_range, n)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    G = np.stack([X, 0 * X, Z], axis=-1)
    ok = model.within_limits(G)
    ax.contourf(X * mm, Z * mm, ok.astype(float), levels=[0.5, 1.5], colors=["tab:orange"], alpha=0.5)
    ax.contour(X * mm, Z * mm, ok.astype(float), levels=[0.5], colors="tab:orange")
    h = model.home()
    ax.plot(h[0] * mm, h[2] * mm, "k+")
    ax.set_aspect("equal")
    ax.set_title("plane y = 0", fontsize=9)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    return axes


def plot_eigen_maps(emap: Mapping[str, Any], axes: Any = None, units: str = "N/m",
                    scale: Sequence[float] = (1.0, 1e8), levels: int = 15) -> Any:
    """Maps of the minimum and maximum eigenvalue over a section (Fig. 7).

    Parameters
    ----------
    emap : dict
        As returned by :func:`stiffkit.indices.eigen_map`.
    scale : (float, float)
        Divisors of the min and max maps in the colour bars.
    """
    import matplotlib.pyplot as plt
    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    mm = 1e3
    for ax, key, s, name in zip(axes, ("min", "max"), scale, ("minimum", "maximum")):
        V = emap[key] / s
        if np.all(np.isnan(V)):
            ax.set_title(f"{name}: no reachable pose")
            continue
        cs = ax.contourf(emap["X"] * mm, emap["Y"] * mm, V, levels=levels, cmap="viridis")
        ax.contour(emap["X"] * mm, emap["Y"] * mm, V, levels=cs.levels, colors="k", linewidths=0.3)
        cb = ax.figure.colorbar(cs, ax=ax, label=eigenvalue_label(name, s))
        plain_ticks(cb.ax.yaxis)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{name} stiffness, z = {emap['z'] * mm:.0f} mm")
    return axes


def plot_sweeps(sweeps: Mapping[str, tuple[np.ndarray, np.ndarray]], design: Mapping[str, float],
                axes: Any = None, labels: Mapping[str, str] | None = None,
                scale: Sequence[float] = (1.0, 1e8)) -> Any:
    """Global minimum and maximum stiffness versus design parameters (Fig. 8).

    Parameters
    ----------
    sweeps : dict
        ``name -> (values, E)`` with E of shape (n, 2) from
        :func:`stiffkit.indices.design_sweep`; angles in rad are drawn in deg.
    design : dict
        ``name -> value`` of the design point (Table 1), marked on each panel.
    """
    import matplotlib.pyplot as plt
    names = list(sweeps)
    if axes is None:
        nc = 2 if len(names) > 2 else len(names)
        nr = -(-len(names) // nc)
        _, axes = plt.subplots(nr, nc, figsize=(5.2 * nc, 3.4 * nr), layout="constrained", squeeze=False)
        axes = axes.ravel()
    labels = dict(labels or {})
    for ax, name in zip(axes, names):
        vals, E = sweeps[name]
        angle = name in ("alpha", "theta")
        x = np.degrees(vals) if angle else np.asarray(vals) * 1e3
        xd = np.degrees(design[name]) if angle else design[name] * 1e3
        l1, = ax.plot(x, E[:, 0] / scale[0], "-", color="tab:blue", label="global min")
        ax.set_ylabel(eigenvalue_label("global minimum", scale[0]), color="tab:blue")
        plain_ticks(ax.yaxis)
        ax2 = ax.twinx()
        l2, = ax2.plot(x, E[:, 1] / scale[1], "--", color="tab:red", label="global max")
        ax2.set_ylabel(eigenvalue_label("global maximum", scale[1]), color="tab:red")
        plain_ticks(ax2.yaxis)
        j = int(np.argmin(np.abs(x - xd)))
        ax.plot(x[j], E[j, 0] / scale[0], "o", color="tab:blue", mfc="w", ms=7)
        ax2.plot(x[j], E[j, 1] / scale[1], "s", color="tab:red", mfc="w", ms=7)
        ax.axvline(xd, color="0.6", lw=0.8, ls=":")
        ax.set_xlabel(labels.get(name, f"{name} ({'deg' if angle else 'mm'})"))
        ax.legend([l1, l2], ["global min", "global max"], fontsize=7, loc="best")
    return axes


def plot_trajectory(traj: np.ndarray, model: Any, ax: Any = None, n: int = 161) -> Any:
    """A trajectory in the plane x = 0 over the reachable section of that plane (Fig. 5)."""
    import matplotlib.pyplot as plt
    if ax is None:
        _, ax = plt.subplots(figsize=(4.5, 4), layout="constrained")
    mm = 1e3
    ys = np.linspace(-0.15, 0.15, n)
    zs = np.linspace(-0.4, 0.0, n)
    Y, Z = np.meshgrid(ys, zs, indexing="ij")
    ok = model.within_limits(np.stack([0 * Y, Y, Z], axis=-1))
    ax.contourf(Y * mm, Z * mm, ok.astype(float), levels=[0.5, 1.5], colors=["0.85"])
    ax.plot(traj[:, 1] * mm, traj[:, 2] * mm, "-", color="tab:purple", lw=2, label="trajectory")
    ax.plot(traj[0, 1] * mm, traj[0, 2] * mm, "o", color="tab:purple", label="start")
    h = model.home()
    ax.plot(h[1] * mm, h[2] * mm, "k+", label="home")
    ax.set_aspect("equal")
    ax.set_xlabel("y (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title("trajectory in the plane x = 0 (grey: reachable)")
    ax.legend(fontsize=7)
    return ax


def plot_displacements(t: np.ndarray, dX: np.ndarray, axes: Any = None) -> Any:
    """Compliant translations (mm) and rotations (mrad) along a trajectory (Fig. 6)."""
    import matplotlib.pyplot as plt
    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(10, 3.6), layout="constrained")
    for j, name in enumerate(("x", "y", "z")):
        axes[0].plot(t, dX[:, j] * 1e3, label=f"$\\Delta {name}$")
        axes[1].plot(t, dX[:, 3 + j] * 1e3, label=f"$\\Delta\\theta_{name}$")
    axes[0].set_ylabel("translation (mm)")
    axes[1].set_ylabel("rotation (mrad)")
    for ax in axes:
        ax.set_xlabel("trajectory parameter t")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_title("(a) compliant translations")
    axes[1].set_title("(b) compliant rotations")
    return axes
