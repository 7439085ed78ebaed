"""The analysis behind a report, per kind of mechanism (numbers only; no drawing).

Every number comes from the engines (:mod:`stiffkit.planar`,
:mod:`stiffkit.spatial`, :mod:`stiffkit.puu`, :mod:`stiffkit.indices`,
:mod:`stiffkit.screws`); this module only arranges them.  The results are
plain dicts of lists and floats (JSON-serialisable, NaN as ``None``), so that
the executed report notebook can carry them as a machine-readable output.

Conventions (book/conventions.md): planar displacement ``(x, y, theta)``, load
``(f_x, f_y, m_z)``; spatial twist (translation, rotation), wrench (force,
moment) about the reference point, base-frame axes; SI units.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from .. import assembly
from ..errors import InvalidParameterError, SingularStiffnessError
from .handover import handed_over

__all__ = ["eigen", "deflections", "planar",
           "spatial", "puu3", "global_indices", "jsonable", "eigenscrew_rows", "conditioning", "summary_line",
           "loaded_case", "LIMIT_SEARCH", "ROUND_OFF_COMPONENT"]

# the labels and units of the conventions page, kept once in stiffkit.display
from ..display import LABELS, compliance_units, stiffness_units  # noqa: E402


def jsonable(x: Any) -> Any:
    """Lists and floats (NaN/inf as None) from arrays, tuples and numpy scalars."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def _rank_tol(K: np.ndarray) -> float:
    return 1e-10 * float(np.max(np.abs(np.linalg.eigvalsh(K)))) if np.any(K) else 0.0


def eigen(K: Any) -> dict:
    """Eigenvalues (ascending) and unit eigenvectors (columns) of a symmetric stiffness.

    The matrix mixes units (N/m, N/rad, N·m/rad), so its eigenvalues depend on
    the unit of length; they are given in SI as the papers do.  The null
    space (free motions) is the set of eigenvectors with eigenvalue below
    ``1e-10`` of the largest.
    """
    K = np.asarray(K, float)
    K = 0.5 * (K + K.T)
    w, V = np.linalg.eigh(K)
    big = np.argmax(np.abs(V), axis=0)
    V = V * np.where(V[big, np.arange(len(w))] < 0, -1.0, 1.0) + 0.0
    tol = _rank_tol(K)
    free = [V[:, i].tolist() for i in range(len(w)) if abs(w[i]) <= tol]
    return {"values": w.tolist(), "vectors": V.tolist(), "free_motions": free}


def _compliance(K: np.ndarray, fn) -> tuple[np.ndarray | None, str]:
    try:
        return np.asarray(fn(), float), ""
    except SingularStiffnessError as exc:
        return None, exc.reason


def deflections(K: np.ndarray, C: np.ndarray | None, loads: list[dict]) -> list[dict]:
    """Deflection (twist) of the reference point under each load case: ``C w``.

    For a singular ``K`` a load that does work on a free motion has no static
    equilibrium (``twist`` None); a load that does not gets the minimum-norm
    solution of ``K t = w`` (any free motion may be added to it).
    """
    out = []
    for ld in loads:
        w = np.asarray(ld["wrench"], float)
        if C is not None:
            out.append({"name": ld["name"], "wrench": w.tolist(), "twist": (C @ w).tolist(), "note": ""})
            continue
        t, *_ = np.linalg.lstsq(K, w, rcond=1e-10)
        if np.linalg.norm(K @ t - w) > 1e-8 * max(np.linalg.norm(w), 1e-300):
            out.append({"name": ld["name"], "wrench": w.tolist(), "twist": None,
                        "note": "no static equilibrium: the load drives a free motion of the plate"})
        else:
            out.append({"name": ld["name"], "wrench": w.tolist(), "twist": t.tolist(),
                        "note": "minimum-norm deflection; any free motion may be added"})
    return out


def conditioning(K: Any, Ct: Any | None) -> dict:
    """Conditioning indices of a stiffness: one unit-free, one physical.

    Returns
    -------
    dict
        ``scaled`` -- condition number of K scaled to a unit diagonal
        (``D^-1/2 K D^-1/2``): it does not depend on the units, inf when K is
        singular; above 1e10 K is near-singular and its inverse sensitive to
        round-off.  ``translational`` -- ratio of the largest to the smallest
        stiffness of the reference point under pure forces (the moment left
        free): ``λ_max(C_t) / λ_min(C_t)`` of the translational compliance;
        1 for a point equally stiff in every direction (isotropic), None when a
        pure force meets no stiffness.  ``k_min``, ``k_max`` (N/m) and
        ``k_min_direction`` -- the smallest and largest of those stiffnesses and
        the direction of the smallest.
    """
    from .plausibility import scaled_condition
    out = {"scaled": scaled_condition(K), "translational": None, "k_min": None, "k_max": None,
           "k_min_direction": None}
    if Ct is not None:
        w, V = np.linalg.eigh(0.5 * (np.asarray(Ct, float) + np.asarray(Ct, float).T))
        if w[0] > 0:
            v = V[:, -1] * (1.0 if V[np.argmax(np.abs(V[:, -1])), -1] > 0 else -1.0) + 0.0
            out.update(translational=float(w[-1] / w[0]), k_min=float(1.0 / w[-1]), k_max=float(1.0 / w[0]),
                       k_min_direction=v.tolist())
    return out


def _internal(mech: Any, desc: dict, defl: list[dict]) -> list[dict]:
    from .internal import internal_loads
    return internal_loads(mech, desc, defl)


@handed_over("planar")
def planar(mech: Any, desc: dict) -> dict:
    """Stiffness, compliance, eigen-analysis, compliance ellipse and deflections of a planar mechanism.

    Returns
    -------
    dict
        ``stiffness`` (3x3, N/m, N/rad, N, N·m/rad), ``compliance`` (3x3 or None
        when singular, with ``singular`` the reason), ``eigen`` (of K),
        ``translational_compliance`` (2x2 m/N, the compliance of P under pure
        forces, or None), ``ellipse`` (semi-axes m/N, descending, and their
        directions as columns), ``deflections``.
    """
    from ..plotting.planar import ellipse_axes
    K = np.asarray(mech.stiffness(), float)
    C, why = _compliance(K, mech.compliance)
    try:
        Ct = np.asarray(mech.translational_compliance(), float)
        w, V = ellipse_axes(Ct)
        ell = {"semi_axes": w.tolist(), "directions": V.tolist(),
               "angle_deg": math.degrees(math.atan2(V[1, 0], V[0, 0]))}
    except SingularStiffnessError:
        Ct, ell = None, None
    defl = deflections(K, C, desc["loads"])
    return {"kind": "planar", "point": list(map(float, mech.point)), "stiffness": K.tolist(),
            "compliance": None if C is None else C.tolist(), "singular": why, "eigen": eigen(K),
            "translational_compliance": None if Ct is None else Ct.tolist(), "ellipse": ell,
            "conditioning": conditioning(K, Ct), "deflections": defl, "internal": _internal(mech, desc, defl),
            "loaded": loaded_case(mech, desc)}


#: the limit-load factor is searched up to this many times the given load (``loaded.limit_load_factor``)
LIMIT_SEARCH = 100.0


def _stiffness_ratios(K: np.ndarray, KT: np.ndarray) -> list[float] | None:
    """The generalised eigenvalues λ of ``K_T v = λ K v``, ascending (None unless K is positive definite).

    λ is the ratio of the loaded to the linear stiffness along the displacement direction v: unit-free and
    independent of the axes; ``max |λ - 1|`` is the largest relative change of the stiffness in any direction.
    """
    try:
        import scipy.linalg
        lam = scipy.linalg.eigh(0.5 * (KT + KT.T), 0.5 * (K + K.T), eigvals_only=True)
    except (np.linalg.LinAlgError, ValueError):
        return None
    return [float(x) for x in np.sort(lam)]


def _size(desc: dict) -> float:
    pts = np.concatenate([np.asarray(a["points"], float) for a in desc["arms"]] +
                         [np.asarray([desc["point"]], float)])
    return float(np.max(np.ptp(pts, axis=0)))


#: a linear displacement component below this fraction of ``‖d_lin‖_L`` is round-off: no relative difference
ROUND_OFF_COMPONENT = 1e-9


def _relative(d: np.ndarray, dl: np.ndarray, scale: np.ndarray) -> list[float | None]:
    """``(d_i - d_lin,i) / d_lin,i`` per component; None where d_lin,i is zero or round-off of the norm."""
    ref = ROUND_OFF_COMPONENT * float(np.linalg.norm(dl * scale))
    return [None if abs(dl[i] * scale[i]) <= ref else float((d[i] - dl[i]) / dl[i]) for i in range(len(dl))]


def loaded_case(mech: Any, desc: dict, limit: bool = True) -> dict | None:
    """The loaded case of a planar or 3-PUU description (key ``load``) beside the linear result.

    The deformed equilibrium and the tangent stiffness come from :mod:`stiffkit.loaded`
    (geometrically nonlinear, corotational beam elements); the linear result is ``C w`` and ``K``.

    Parameters
    ----------
    mech : stiffkit.planar.Mechanism or stiffkit.puu.PUU3
    desc : dict
        Normalised description; ``desc["load"]`` is ``{"wrench": (3,) N, N, N·m, "elements": int}`` or None.
    limit : bool
        Also search the first limit point along the load (up to :data:`LIMIT_SEARCH` times it).

    Returns
    -------
    dict or None
        None without a ``load`` block.  Otherwise ``wrench``, ``elements``, ``status`` (``"ok"``,
        ``"limit"`` -- beyond the first limit point, ``"no-convergence"`` or ``"invalid"``) and ``reason``;
        ``linear`` (3,) = C w (m, m, rad; None when K is singular and the load drives a free motion),
        ``deformed`` (3,) the plate displacement at the loaded equilibrium, ``iterations``;
        ``stiffness`` K and ``tangent`` K_T (3x3, SI); ``displacement_difference`` =
        ``‖d - d_lin‖_L / ‖d_lin‖_L`` with ``‖(x, y, θ)‖_L = √(x² + y² + (L θ)²)`` and ``L`` (``size``, m) the
        extent of the mechanism (unit-free), ``component_difference`` (3,) ``(d_i - d_lin,i) / d_lin,i``
        (None where d_lin,i is 0 or below :data:`ROUND_OFF_COMPONENT` of ``‖d_lin‖_L``: round-off);
        ``stiffness_ratios`` the generalised eigenvalues λ of ``K_T v = λ K v``
        (the loaded over the linear stiffness along v, ascending; None unless K is positive definite) and
        ``stiffness_difference`` = ``max |λ - 1|``; ``limit_factor`` -- the load
        factor of the first limit point (None when none is met up to ``limit_search`` times the load, or
        not searched) and ``limit_search``.

    Examples
    --------
    >>> from stiffkit.report.schema import loads
    >>> from stiffkit.report.build import build
    >>> d = loads("kind: planar\\narms:\\n  - points: [[0, 0], [0.5, 0]]\\n    joints: [rigid, rigid]\\n"
    ...           "    links: [{E: 200 GPa, height: 16 mm, width: 12 mm}]\\nload: {wrench: [0 N, -10 N, 0 N*m]}\\n")
    >>> r = loaded_case(build(d), d, limit=False)
    >>> r["status"], round(r["displacement_difference"], 4), [round(x, 3) for x in r["stiffness_ratios"]]
    ('ok', 0.0003, [0.927, 1.0, 1.079])

    The 0.5 mm tip deflection hardly changes the deflection, but it rotates the stiff axial direction:
    an axial push on the bent cantilever now bends it (the ratios 0.927 and 1.079).

    For a ``puu3`` description (``mech`` the :class:`~stiffkit.puu.PUU3`), ``desc["load"]`` is
    ``{"wrench": (6,) N, N·m, "pose": "home" or (3,) m}`` and the loaded case is that of
    :mod:`stiffkit.puu.loaded` (Li & Xu's joint-space springs, exact kinematics, Chen & Kao's tangent
    stiffness): the same keys with 6-vectors (twist: m, rad) and 6x6 matrices, ``pose`` (3,) m,
    ``elements`` None and ``size`` the leg length ``l`` (the length of the rotations in the norms).

    >>> from stiffkit.puu import PUU3
    >>> r = loaded_case(PUU3(), {"kind": "puu3", "load": {"wrench": [20, 0, 0, 0, 0, 0], "pose": "home"}},
    ...                 limit=False)
    >>> r["status"], round(r["stiffness_difference"], 4), round(r["displacement_difference"], 4)
    ('ok', 0.315, 0.0085)
    """
    ld = desc.get("load")
    if ld is None:
        return None
    from .. import loaded       # here: it imports scipy, which a report without a load block never needs
    if desc.get("kind") == "puu3":
        from ..puu import loaded as puu_loaded
        w = np.asarray(ld["wrench"], float)
        pose = mech.home() if ld.get("pose", "home") == "home" else np.asarray(ld["pose"], float)
        K = np.asarray(mech.stiffness(pose), float)
        C, _ = _compliance(K, lambda: assembly.invert(K, "stiffness of PUU3"))
        lin = deflections(K, C, [{"name": "load", "wrench": w.tolist()}])[0]["twist"]
        out = {"wrench": w.tolist(), "pose": pose.tolist(), "elements": None, "status": "ok", "reason": "",
               "linear": lin, "deformed": None, "iterations": None, "stiffness": K.tolist(), "tangent": None,
               "displacement_difference": None, "component_difference": None, "stiffness_ratios": None,
               "stiffness_difference": None, "size": float(mech.l), "limit_factor": None,
               "limit_search": LIMIT_SEARCH if limit else None}
        return _finish_loaded(out, K, lin, lambda: puu_loaded.equilibrium(mech, pose, w),
                              lambda eq: eq.tangent, [1.0, 1.0, 1.0] + [out["size"]] * 3,
                              (lambda: puu_loaded.limit_load_factor(mech, pose, w, max_factor=LIMIT_SEARCH))
                              if limit else None)
    w = np.asarray(ld["wrench"], float)
    n = int(ld["elements"])
    K = np.asarray(mech.stiffness(), float)
    C, _ = _compliance(K, mech.compliance)
    lin = deflections(K, C, [{"name": "load", "wrench": w.tolist()}])[0]["twist"]
    out = {"wrench": w.tolist(), "elements": n, "status": "ok", "reason": "", "linear": lin, "deformed": None,
           "iterations": None, "stiffness": K.tolist(), "tangent": None, "displacement_difference": None,
           "component_difference": None, "stiffness_ratios": None, "stiffness_difference": None,
           "size": _size(desc), "limit_factor": None,
           "limit_search": LIMIT_SEARCH if limit else None}
    return _finish_loaded(out, K, lin, lambda: loaded.equilibrium(mech, w, elements=n),
                          lambda eq: eq.tangent(), [1.0, 1.0, out["size"]],
                          (lambda: loaded.limit_load_factor(mech, w, elements=n, max_factor=LIMIT_SEARCH))
                          if limit else None)


def _finish_loaded(out: dict, K: np.ndarray, lin: Any, solve, tangent, scale, limit_factor) -> dict:
    """The loaded case's equilibrium, tangent, differences and limit factor into ``out`` (both kinds).

    ``solve()`` returns the equilibrium, ``tangent(eq)`` its tangent stiffness, ``scale`` weighs the
    displacement components (rotations times ``size``), ``limit_factor()`` (or None: not searched) the
    load factor of the first limit point.
    """
    from ..errors import ConvergenceError, LimitLoadError
    try:
        eq = solve()
        KT = np.asarray(tangent(eq), float)
    except LimitLoadError as exc:
        out.update(status="limit", limit_factor=exc.factor,
                   reason=f"the load is beyond the first limit point at load factor {exc.factor:.4g}: there "
                          "is no stable equilibrium under it (a buckling-type limit)")
        return out
    except ConvergenceError as exc:
        out.update(status="no-convergence", reason=f"the deformed equilibrium was not found: {exc.reason}")
        return out
    except InvalidParameterError as exc:
        out.update(status="invalid", reason=f"no loaded equilibrium: {exc.reason}")
        return out
    d = np.asarray(eq.displacement, float)
    lam = _stiffness_ratios(K, KT)
    out.update(deformed=d.tolist(), iterations=int(eq.iterations), tangent=KT.tolist(), stiffness_ratios=lam,
               stiffness_difference=None if lam is None else float(max(abs(x - 1.0) for x in lam)))
    if lin is not None:
        dl = np.asarray(lin, float)
        scale = np.asarray(scale, float)
        n_lin = float(np.linalg.norm(dl * scale))
        if n_lin > 0:
            out["displacement_difference"] = float(np.linalg.norm((d - dl) * scale) / n_lin)
        out["component_difference"] = _relative(d, dl, scale)
    if limit_factor is not None:
        try:
            out["limit_factor"] = float(limit_factor())
        except (InvalidParameterError, ConvergenceError):
            out["limit_factor"] = None
    return out


def eigenscrew_rows(K: Any) -> dict | None:
    """The eigenscrew springs of a positive-definite 6x6 stiffness (Li & Xu eqs. (24)-(28)), or None."""
    from ..screws import eigenscrews
    try:
        es = eigenscrews(K)
    except (SingularStiffnessError, InvalidParameterError):
        return None
    return {"eigenstiffness": es.eigenstiffness.tolist(), "pitch": es.pitch.tolist(),
            "spring_constant": es.spring_constant.tolist(), "direction": es.direction.tolist(),
            "point": es.point.tolist()}


@handed_over("spatial")
def spatial(mech: Any, desc: dict) -> dict:
    """Stiffness, compliance, eigen-analysis, eigenscrew springs and deflections of a spatial mechanism."""
    K = np.asarray(mech.stiffness(), float)
    C, why = _compliance(K, mech.compliance)
    defl = deflections(K, C, desc["loads"])
    return {"kind": "spatial", "point": np.asarray(mech.point, float).tolist(), "stiffness": K.tolist(),
            "compliance": None if C is None else C.tolist(), "singular": why, "eigen": eigen(K),
            "conditioning": conditioning(K, None if C is None else C[:3, :3]),
            "eigenscrews": eigenscrew_rows(K), "deflections": defl, "internal": _internal(mech, desc, defl)}


def kernel_cache_dir() -> str:
    """Where numba keeps its cache of the 3-PUU kernels: ``NUMBA_CACHE_DIR``, or ``__pycache__`` beside them."""
    import os
    from .. import __file__ as package
    return os.environ.get("NUMBA_CACHE_DIR") or os.path.join(os.path.dirname(package), "puu", "__pycache__")


def kernel_cache_exists() -> bool:
    """True when numba's cache holds compiled 3-PUU kernels (found without importing numba or the kernels)."""
    import glob
    import os
    return bool(glob.glob(os.path.join(kernel_cache_dir(), "**", "kernels.*.nbi"), recursive=True))


def fast_path_ready() -> bool:
    """True when the compiled (numba) 3-PUU kernels are in numba's cache, so using them costs no compilation.

    On the first report after installation the cache is empty and compiling
    would take longer than the numpy path over a report's poses: the report
    then uses numpy (the same numbers, to 1e-9).
    """
    try:
        from ..puu import kernels
    except ImportError:
        return False
    if not getattr(kernels, "_numba", None):
        return False
    return kernel_cache_exists()


def _extremes(model: Any, P: np.ndarray, variant: str, backend: str) -> np.ndarray:
    from ..indices import extremes
    if variant in ("K", "homogenized"):
        return model.eigen_extremes(P, homogenize=(variant == "homogenized"), backend=backend)
    return extremes(model, P, variant)


def global_indices(model: Any, edge: float, step: float, variant: str = "K",
                   progress: Any = None, backend: str = "auto") -> dict:
    """Global minimum and maximum stiffness over the usable cube, slice by slice.

    The same numbers as :func:`stiffkit.indices.global_extremes` (min of the
    minimum eigenvalues, max of the maximum ones over the reachable poses of
    the cube of edge ``edge`` centred at home, sampled every ``step``); the
    cube is walked one z-slice at a time so that ``progress`` (a callable
    wrapping an iterable, e.g. ``tqdm``) can show how far it got.
    """
    cube = model.usable_cube(edge, step)
    n = cube.shape[2]
    lo, hi, count = math.inf, -math.inf, 0

    def one(k: int) -> np.ndarray:
        return _extremes(model, cube[:, :, k].reshape(-1, 3), variant, backend)
    import os
    pool = None
    if backend == "numpy" and variant in ("K", "homogenized") and (os.cpu_count() or 1) > 1:
        # two slices at a time: the numpy path spends three quarters of its time in eigvalsh and einsum,
        # which release the GIL, while the report's command waits on the other core (the example's
        # 132651 poses: 0.47 -> 0.27 s).  Each slice is computed as alone (the same numbers), the results
        # come back in order.  The compiled path runs threads of its own: one slice at a time there.
        from concurrent.futures import ThreadPoolExecutor
        pool = ThreadPoolExecutor(2, thread_name_prefix="stiffkit-workspace")
        slices = pool.map(one, range(n))
    else:
        slices = map(one, range(n))
    if progress is not None:
        slices = progress(slices, total=n, desc="usable workspace")
    try:
        results = list(slices)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
    for E in results:
        ok = ~np.isnan(E[:, 0])
        count += int(ok.sum())
        if ok.any():
            lo = min(lo, float(np.nanmin(E[:, 0])))
            hi = max(hi, float(np.nanmax(E[:, 1])))
    return {"edge": edge, "step": step, "variant": variant, "points": int(cube[..., 0].size),
            "reachable": count, "min": lo if count else None, "max": hi if count else None}


@handed_over("puu3")
def puu3(model: Any, desc: dict, progress: Any = None) -> dict:
    """Per pose: K, compliance, eigen-analysis, eigenscrews, deflections, leg loads; the maps and global indices.

    The leg, actuator and joint loads under the load cases (``internal`` of
    every pose) come from Li & Xu's joint-space model, the one of K
    (:mod:`.puu_loads`).

    The map and the workspace use the compiled kernels when numba has them
    cached (``fast_path_ready``), the numpy path otherwise.
    """
    from ..indices import section_grid
    from .build import puu_poses
    from .puu_loads import puu3_internal_loads
    backend = "auto" if fast_path_ready() else "numpy"
    poses = []
    for p in puu_poses(model, desc):
        K = np.asarray(model.stiffness(p), float)
        w = np.linalg.eigvalsh(0.5 * (K + K.T))     # the extremes at a few poses: numpy, no compilation
        C, why = _compliance(K, lambda: assembly.invert(K, "stiffness of PUU3"))
        defl = deflections(K, C, desc["loads"])
        poses.append({"pose": p.tolist(), "d": model.ik(p).tolist(), "stiffness": K.tolist(),
                      "compliance": None if C is None else C.tolist(), "singular": why,
                      "eigen": eigen(K), "extremes": [float(w[0]), float(w[-1])],
                      "conditioning": conditioning(K, None if C is None else C[:3, :3]),
                      "eigenscrews": eigenscrew_rows(K), "deflections": defl,
                      "internal": puu3_internal_loads(model, p, defl,
                                                      desc["parameters"].get("leg_diameter"))})
    out = {"kind": "puu3", "home": model.home().tolist(), "poses": poses, "map": None, "workspace": None,
           "loaded": loaded_case(model, desc)}
    if desc["map"] is not None:
        g = desc["map"]
        z = float(model.home()[2]) if g["z"] == "home" else float(g["z"])
        variant = desc["workspace"]["variant"] if desc["workspace"] else "K"
        G = section_grid(z, g["half"], g["n"])
        E = _extremes(model, G, variant, backend)
        m = {"X": G[..., 0], "Y": G[..., 1], "min": E[..., 0], "max": E[..., 1]}
        out["map"] = {"z": z, "half": g["half"], "n": g["n"], "variant": variant, "backend": backend,
                      "x": m["X"][:, 0].tolist(), "y": m["Y"][0].tolist(),
                      "min": m["min"].tolist(), "max": m["max"].tolist(),
                      "range_min": [float(np.nanmin(m["min"])), float(np.nanmax(m["min"]))]
                      if np.isfinite(m["min"]).any() else None,
                      "range_max": [float(np.nanmin(m["max"])), float(np.nanmax(m["max"]))]
                      if np.isfinite(m["max"]).any() else None}
    if desc["workspace"] is not None:
        w = desc["workspace"]
        out["workspace"] = global_indices(model, w["edge"], w["step"], w["variant"], progress, backend)
    return out


def _vec(v: Any) -> str:
    return "(" + ", ".join(f"{x:.2f}" for x in np.round(np.asarray(v, float), 2) + 0.0) + ")"


def summary_line(res: dict) -> str:
    """One line for the terminal: the smallest stiffness under a pure force and its direction.

    >>> summary_line({"kind": "planar", "conditioning": {"k_min": 1.234e6, "k_min_direction": [0.31, 0.95]}})
    'K_min 1.23e+06 N/m along (0.31, 0.95)'
    """
    first = res["poses"][0] if res.get("kind") == "puu3" else res
    c = first.get("conditioning") or {}
    where = " at pose 1" if res.get("kind") == "puu3" else ""
    if c.get("k_min") is not None:
        return f"K_min {c['k_min']:.3g} N/m along {_vec(c['k_min_direction'])}{where}"
    free = first.get("eigen", {}).get("free_motions") or []
    if free:
        return f"K singular{where}: free motion along {_vec(free[0])}"
    return f"K has no finite translational compliance{where}"
