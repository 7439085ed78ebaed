"""Workspace grids and stiffness indices of the 3-PUU machine (Li & Xu 2008, section 4.1).

The paper partitions a covering volume into small cells, keeps those the
inverse kinematics and the joint limits accept, and stores the minimum and
maximum eigenvalue of K in each; the global indices of Fig. 8 are the minimum
of the minima and the maximum of the maxima over the *usable workspace*, a
cube of edge 0.1 m centred at home, sampled every 0.002 m (51^3 poses).

Three variants of "K" are offered, because the paper's matrix mixes units:

- ``"K"``: K = J^T chi J as in eq. (21), rows and columns in N/m, N/rad,
  N m/rad (what eq. (22) prints and what Figs. 7-8 use);
- ``"homogenized"``: with the homogenised J_a W of eq. (9);
- ``"translational"``: the 3x3 translational block K[:3, :3] (N/m only):
  the stiffness felt when the platform's rotations are held at zero;
- ``"force"``: the inverse of the translational block of the compliance
  K^-1 (N/m only), i.e. the Schur complement K_tt - K_tr K_rr^-1 K_rt: the
  stiffness felt under a pure force, with the rotations left free.

    >>> from stiffkit.puu import PUU3
    >>> from stiffkit.indices import global_extremes
    >>> lo, hi = global_extremes(PUU3(), step=0.01)
    >>> bool(0 < lo < hi)
    True
"""
from __future__ import annotations

import time
from typing import Any, Callable, Iterable

import numpy as np

from .checks import check_positive, check_real
from .errors import InvalidParameterError
from .puu import PUU3

__all__ = [
    "VARIANTS",
    "extremes",
    "section_grid",
    "box_grid",
    "reachable",
    "eigen_map",
    "global_extremes",
    "design_sweep",
    "SWEEP_RANGES",
    "workspace",
    "plane_trajectory",
]

VARIANTS = ("K", "homogenized", "translational", "force")

#: Ranges of Fig. 8 (rad for angles, m for lengths).
SWEEP_RANGES = {
    "alpha": (np.radians(1.0), np.radians(89.0)),
    "theta": (np.radians(-60.0), np.radians(60.0)),
    "b": (0.05, 0.2),
    "l": (0.25, 0.5),
}


def _check_variant(variant: str) -> str:
    if variant not in VARIANTS:
        raise InvalidParameterError("variant", variant, f"must be one of {VARIANTS}")
    return variant


def extremes(model: PUU3, P: Any, variant: str = "K") -> np.ndarray:
    """Minimum and maximum eigenvalue at poses P, shape (..., 2), NaN out of reach.

    Parameters
    ----------
    model : PUU3
    P : array_like, shape (..., 3)
        Poses (m).
    variant : {"K", "homogenized", "translational", "force"}
        Which matrix (see the module docstring).
    """
    _check_variant(variant)
    if variant in ("translational", "force"):
        P = np.asarray(P, dtype=float)
        K = model.stiffness(P) if P.ndim > 1 else model.stiffness(P[None])
        out = np.full(K.shape[:-2] + (2,), np.nan)
        good = np.isfinite(K).all(axis=(-1, -2))
        if np.any(good):
            Kg = K[good]
            if variant == "translational":
                B = Kg[:, :3, :3]
            else:
                B = Kg[:, :3, :3] - Kg[:, :3, 3:] @ np.linalg.solve(Kg[:, 3:, 3:], Kg[:, 3:, :3])
                B = 0.5 * (B + np.swapaxes(B, -1, -2))
            w = np.linalg.eigvalsh(B)
            out[good] = w[:, [0, -1]]
        return out if P.ndim > 1 else out[0]
    return model.eigen_extremes(P, homogenize=(variant == "homogenized"))


def section_grid(z: float, half: float = 0.15, n: int = 121, centre: Iterable[float] = (0.0, 0.0)) -> np.ndarray:
    """Poses on the horizontal plane of height z, shape (n, n, 3), axis 0 along x."""
    z = check_real("z", z)
    half = check_positive("half", half)
    if int(n) < 2:
        raise InvalidParameterError("n", n, "must be >= 2")
    cx, cy = centre
    xs = np.linspace(cx - half, cx + half, int(n))
    ys = np.linspace(cy - half, cy + half, int(n))
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([X, Y, np.full_like(X, z)], axis=-1)


def box_grid(lo: Iterable[float], hi: Iterable[float], step: float) -> np.ndarray:
    """Poses on a rectangular box [lo, hi] sampled every ``step`` (m), shape (nx, ny, nz, 3)."""
    step = check_positive("step", step)
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    axes = [np.linspace(a, b, int(round((b - a) / step)) + 1) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def reachable(model: PUU3, P: Any) -> np.ndarray:
    """Boolean mask of the poses inside the joint limits (Fig. 4), shape (...,)."""
    return model.within_limits(P)


def eigen_map(model: PUU3, z: float, half: float = 0.15, n: int = 121, variant: str = "K") -> dict[str, np.ndarray]:
    """Minimum and maximum eigenvalue over a horizontal section (Fig. 7).

    Returns
    -------
    dict
        ``X``, ``Y`` (n, n) grid (m), ``min``, ``max`` (n, n) eigenvalues
        (NaN outside the reachable section), ``z`` the height.
    """
    G = section_grid(z, half, n)
    E = extremes(model, G, variant)
    return {"X": G[..., 0], "Y": G[..., 1], "min": E[..., 0], "max": E[..., 1], "z": z}


def global_extremes(model: PUU3, edge: float = 0.1, step: float = 0.002, variant: str = "K") -> tuple[float, float]:
    """Global minimum stiffness and maximum stiffness over the usable cube (Fig. 8).

    The cube (edge ``edge``, centred at home, sampled every ``step``) is
    intersected with the reachable workspace; NaN if no pose is reachable.

    Returns
    -------
    (float, float)
        min over the cube of lambda_min, max over the cube of lambda_max.
    """
    C = model.usable_cube(edge, step)
    E = extremes(model, C.reshape(-1, 3), variant)
    if np.all(np.isnan(E[:, 0])):
        return float("nan"), float("nan")
    return float(np.nanmin(E[:, 0])), float(np.nanmax(E[:, 1]))


def design_sweep(param: str, values: Any, base: dict | None = None, edge: float = 0.1,
                 step: float = 0.002, variant: str = "K", progress: bool | None = None,
                 model_factory: Callable[..., PUU3] = PUU3) -> np.ndarray:
    """Global extremes versus one design parameter (Fig. 8).

    Parameters
    ----------
    param : {"alpha", "theta", "b", "l"} or any PUU3 keyword
        The parameter swept; the others keep the values of ``base`` (Tables
        1-2 by default).
    values : array_like, shape (n,)
        Values of the parameter (rad or m).
    base : dict, optional
        Other PUU3 keyword arguments.
    edge, step : float
        Usable cube (m).
    variant : str
        See :func:`extremes`.
    progress : bool, optional
        Show a tqdm bar; by default when the sweep is predicted to take more
        than a second (timed on its first value).

    Returns
    -------
    ndarray, shape (n, 2)
        Global (min, max) for each value; NaN where the design is invalid or
        no pose of the cube is reachable.
    """
    _check_variant(variant)
    vals = np.atleast_1d(np.asarray(values, dtype=float))
    base = dict(base or {})
    out = np.full((vals.size, 2), np.nan)
    bar = None
    timed = False
    for i, v in enumerate(vals):
        t0 = time.perf_counter()
        try:
            model = model_factory(**{**base, param: float(v)})
        except InvalidParameterError:
            model = None
        if model is not None:
            out[i] = global_extremes(model, edge, step, variant)
        if bar is not None:
            bar.update(1)
        elif not timed and model is not None:
            timed = True
            predicted = (time.perf_counter() - t0) * (vals.size - i)
            if progress or (progress is None and predicted > 1.0):
                from tqdm.auto import tqdm
                bar = tqdm(total=vals.size, initial=i + 1, desc=f"sweep {param}", leave=False)
    if bar is not None:
        bar.close()
    return out


def workspace(model: PUU3, lo: Iterable[float] = (-0.16, -0.16, -0.42),
              hi: Iterable[float] = (0.16, 0.16, 0.0), step: float = 0.005) -> dict[str, np.ndarray]:
    """Reachable workspace on a grid (Fig. 4, the paper's cell-by-cell search).

    Returns
    -------
    dict
        ``grid`` (nx, ny, nz, 3) poses, ``mask`` (nx, ny, nz) reachable,
        ``boundary`` (m, 3) reachable cells with an unreachable neighbour,
        ``volume`` reachable volume (m^3, cell count times step^3),
        ``touches_box`` whether the mask reaches the grid's edge (enlarge it).
    """
    G = box_grid(lo, hi, step)
    ok = model.within_limits(G)
    pad = np.pad(ok, 1, constant_values=False)
    inner = ok.copy()
    for ax in range(3):
        for sh in (1, -1):
            inner &= np.roll(pad, sh, axis=ax)[1:-1, 1:-1, 1:-1]
    edge = ok.copy()
    edge[1:-1, 1:-1, 1:-1] = False
    return {"grid": G, "mask": ok, "boundary": G[ok & ~inner], "volume": float(ok.sum()) * step ** 3,
            "touches_box": bool(edge.any())}


def plane_trajectory(centre: Iterable[float], radius: float = 0.04, n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    """A circle of the given radius in the plane x = centre_x, run at constant speed.

    The paper does not give its Fig. 5 trajectory; this is the one the chapter
    uses.  Starts at the top (largest z) and runs towards +y.

    Returns
    -------
    t : ndarray, shape (n,)
        Parameter in [0, 1].
    P : ndarray, shape (n, 3)
        Poses (m).
    """
    radius = check_positive("radius", radius)
    c = np.asarray(centre, float)
    t = np.linspace(0.0, 1.0, int(n))
    ang = 2 * np.pi * t
    P = np.stack([np.full_like(t, c[0]), c[1] + radius * np.sin(ang), c[2] + radius * np.cos(ang)], axis=-1)
    return t, P
