"""Stiffness under load: the deformed equilibrium of a planar mechanism and its tangent stiffness.

The linear methods (MSA, VJM, the Jacobian model) describe the unloaded mechanism. Under a load the
mechanism deforms, its members carry forces, and those forces change the stiffness: compression softens
a slender leg (down to buckling), tension stiffens it, and the preload that a redundantly actuated
mechanism builds up does the same without any external load. This module computes both effects on the
mechanisms :class:`stiffkit.planar.Mechanism` describes, with no new description:

* every flexible link is split into ``elements`` corotational Euler-Bernoulli beam elements (the rigid
  motion of each element is exact, its deformation relative to its chord is linear; Crisfield 1991,
  vol. 1, ch. 7). Linearised at the undeformed state the chain of elements is exactly the link's
  Euler-Bernoulli stiffness, so the tangent stiffness at zero load equals the MSA stiffness;
* a rigid link (``None``) and the top plate are rigid bodies, exactly (nonlinear constraints, no stiff
  stand-in);
* a joint makes the positions of the two bodies it joins coincide; its spring ``k`` acts on their
  relative rotation (``0`` passive, ``inf`` welded, exactly);
* the external wrench ``(f_x, f_y, m_z)`` acts at the mechanism's point (a dead load: fixed direction);
* ``preload`` gives joint springs a rest-angle offset (an actuator commanded away from where the
  mechanism lets it sit: the internal forces of chapter 4's integral position control).

The model (the discretisation and its energy) is ``stiffkit.corotational``; this module solves on it.
:func:`equilibrium` finds the deformed state by Newton's method on the stationarity conditions of the
total potential energy with Lagrange multipliers for the constraints, under load steps;
:func:`tangent_stiffness` is the Hessian of the energy condensed onto the plate pose ``(x, y, θ)`` at that
state (including the geometric terms of the member forces and of the constraint reactions).

Examples
--------
>>> import numpy as np
>>> from stiffkit import loaded
>>> from stiffkit.papers import nagai_liu as nl
>>> mech = nl.case_mechanism("I")
>>> K0 = loaded.tangent_stiffness(mech)                # zero load: the MSA stiffness
>>> bool(np.allclose(K0, mech.stiffness(), rtol=1e-9, atol=1e-9 * np.abs(K0).max()))
True
"""
from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
import scipy.linalg
from threadpoolctl import ThreadpoolController

from .corotational import Model, _beams, _joints, _preload_vector, _system, build
from .errors import ConvergenceError, InvalidParameterError, LimitLoadError, SingularStiffnessError

__all__ = ["Equilibrium", "equilibrium", "tangent_stiffness", "limit_load_factor"]  # Model, build: stiffkit.corotational (importable here)

_BLAS = ThreadpoolController()


def _one_blas_thread(f):
    """Run ``f`` on one BLAS thread: its dense matrices are about 100 x 100, where BLAS threads only cost
    (20 times slower on a busy 2-core machine, measured in benchmarks/bench_loaded.py)."""
    @functools.wraps(f)
    def wrapper(*args, **kwargs):
        with _BLAS.limit(limits=1, user_api="blas"):
            return f(*args, **kwargs)
    return wrapper


# --------------------------------------------------------------------------------------------- solve
@dataclass
class Equilibrium:
    """A converged equilibrium.

    Attributes
    ----------
    u : (3 n_nodes,) ndarray
        Node displacements (x, y, θ) from the reference configuration (m, rad); ``u[:3]`` is the plate's.
    multipliers : ndarray
        Constraint forces (N, N m): the joint reactions.
    member_forces : (n_e, 3) ndarray
        Axial force N (N, tension positive) and end moments M1, M2 (N m) of each beam element.
    iterations : int
        Newton iterations, all load steps together.
    load_factor : float
        1 for the full load.
    """

    model: Model
    wrench: np.ndarray
    u: np.ndarray
    multipliers: np.ndarray
    member_forces: np.ndarray
    iterations: int
    load_factor: float = 1.0
    offsets: np.ndarray | None = field(default=None, repr=False)

    def tangent(self) -> np.ndarray:
        """The tangent stiffness at this equilibrium, (3, 3) (as :func:`tangent_stiffness`, without a new solve)."""
        off = np.zeros(len(self.model.joints)) if self.offsets is None else self.offsets
        _, _, H, G, _ = _system(self.model, self.u, self.multipliers, self.wrench, off)
        with _BLAS.limit(limits=1, user_api="blas"):
            return _condensed(self.model, H, G)[0]

    @property
    def displacement(self) -> np.ndarray:
        """Plate displacement ``(dx, dy, dθ)`` at the point (m, m, rad)."""
        return self.u[:3].copy()


def _kkt_solve(H, G, rhs):
    """Solve ``[[H, G^T], [G, 0]] x = rhs`` (rhs: (n+m,) or (n+m, k)) after a symmetric equilibration.

    The dofs mix metres and radians and the stiffnesses span many decades (EA/L next to a joint spring):
    the rows and columns are scaled to unit diagonal (the constraint rows to unit largest entry) first,
    which leaves the solution unchanged and the factorisation well conditioned.
    """
    n, m = H.shape[0], G.shape[0]
    d = np.sqrt(np.abs(np.diag(H)))
    d[d == 0] = 1.0
    du = 1.0 / d
    Gs = G * du[None, :]
    dg = np.abs(Gs).max(axis=1) if m else np.zeros(0)
    dg[dg == 0] = 1.0
    dg = 1.0 / dg
    A = np.block([[H * np.outer(du, du), Gs.T * dg[None, :]], [Gs * dg[:, None], np.zeros((m, m))]])
    D = np.concatenate([du, dg])
    b = rhs * (D if rhs.ndim == 1 else D[:, None])
    with warnings.catch_warnings():
        warnings.simplefilter("error", scipy.linalg.LinAlgWarning)
        try:
            x = scipy.linalg.solve(A, b, check_finite=True, assume_a="sym")
        except (scipy.linalg.LinAlgError, scipy.linalg.LinAlgWarning):
            # dependent constraint rows (consistent): the minimum-norm solution; multipliers not unique
            x = scipy.linalg.lstsq(A, b, cond=1e-13)[0]
    return x * (D if rhs.ndim == 1 else D[:, None])


#: Newton's method gives up when the smallest step of the last ``_STALL`` iterations is not below half the
#: smallest step before them: near a solution the steps shrink quadratically, and beyond a fold (no
#: equilibrium) they only wander (up to 40 iterations each, measured on chapter 10's Fig. 5)
_STALL = 8


def _newton(model, w, off, u, lam, free=None, max_iter=40):
    """Newton iterations from (u, lam); returns (u, lam, iterations) or None when it does not converge.

    ``free`` (k, 3): plate directions in which the unloaded mechanism is free (a plate turning on passive
    joints); the load has no component along them, and they are held at zero so the solution is unique.
    Converged means a step below 1e-13 (relative) with the residual at round-off; not converging means a
    step of more than half the mechanism's size (or a half turn), a non-finite state, no progress over
    ``_STALL`` iterations (see there), or ``max_iter`` iterations.
    """
    n = model.ndof
    nf = 0 if free is None else free.shape[0]
    Fx = np.zeros((nf, n))
    if nf:
        Fx[:, :3] = free
    mu = np.zeros(nf)
    fscale = max(float(np.max(model.EA)) if len(model.EA) else 0.0, 1.0) * 1e-12 + np.abs(w).max() * 1e-10
    steps = []
    for it in range(1, max_iter + 1):
        res, g, H, G, _ = _system(model, u, lam, w, off)
        res = res + Fx.T @ mu
        try:
            step = _kkt_solve(H, np.vstack([G, Fx]), -np.concatenate([res, g, Fx @ u]))
        except (scipy.linalg.LinAlgError, ValueError):
            return None
        du, dl = step[:n], step[n:n + len(lam)]
        mu = mu + step[n + len(lam):]
        u, lam = u + du, lam + dl
        dmax = max(np.abs(du.reshape(-1, 3)[:, :2]).max(initial=0.0) / model.size,
                   np.abs(du.reshape(-1, 3)[:, 2]).max(initial=0.0))
        if not np.all(np.isfinite(u)) or dmax > 0.5:
            return None
        if dmax < 1e-13 and np.abs(res).max() < max(fscale, 1e-9 * (np.abs(lam).max(initial=0.0) + 1.0)):
            return u, lam, it
        steps.append(dmax)
        if len(steps) > _STALL and min(steps[-_STALL:]) > 0.5 * min(steps[:-_STALL]):
            return None
    return None


def _null(A, scale_rows=True):
    """Orthonormal basis of the null space of ``A`` (rows equilibrated first: dependent constraints allowed)."""
    if A.shape[0] == 0:
        return np.eye(A.shape[1])
    if scale_rows:
        d = np.abs(A).max(axis=1)
        d[d == 0] = 1.0
        A = A / d[:, None]
    # rank-revealing QR of A^T (several times cheaper than the SVD): A^T P = Q R, rank r from |R_ii|;
    # the last n - r columns of the full Q span the null space of A
    Q, R, _ = scipy.linalg.qr(A.T, mode="full", pivoting=True, check_finite=False)
    d = np.abs(np.diag(R))
    r = int(np.sum(d > 1e-12 * d[0])) if d.size and d[0] > 0 else 0
    return Q[:, r:]


def _condensed(model, H, G):
    """Tangent stiffness on the plate dofs (0..2): the energy Hessian on the constraint surface, condensed.

    A plate dof that appears in no constraint and no energy term (its column of ``G`` and its row of
    ``H`` are exactly zero: the plate turning on passive joints that all sit at the point) is free
    exactly: its row and column of ``K_T`` are exact zeros and the others are condensed without it (a
    numerical null space would mix it with the other dofs and leave round-off, e.g. -5e-9 N m/rad).
    """
    free = [j for j in range(3) if not np.any(G[:, j]) and not np.any(H[j, :])]
    if not free:
        return _condensed_on(H, G, 3)
    keep = np.array([j for j in range(H.shape[0]) if j not in free])
    Kk, pd = _condensed_on(H[np.ix_(keep, keep)], G[:, keep], 3 - len(free))
    K = np.zeros((3, 3))
    plate = [j for j in range(3) if j not in free]
    K[np.ix_(plate, plate)] = Kk
    return K, pd


def _condensed_on(H, G, npl):
    """:func:`_condensed` on the first ``npl`` dofs (the plate's).

    Null-space method: ``Z`` spans the motions the constraints allow (dependent constraint rows, e.g. a
    rigid link between two welded joints, are fine), ``B = Z[:npl]`` maps them to the plate pose, ``W`` spans
    the internal motions (plate held) and ``V`` a complement with ``B V = I``; then
    ``K_T = V^T Hz V - V^T Hz W (W^T Hz W)^-1 W^T Hz V`` with ``Hz = Z^T H Z``. Also returns whether the
    internal part ``W^T Hz W`` is positive definite.
    """
    Z = _null(G)
    Hz = Z.T @ H @ Z
    B = Z[:npl, :]
    if np.linalg.matrix_rank(B, tol=1e-10) < npl:
        raise SingularStiffnessError("stiffness of the loaded mechanism", "plate",
                                     "is infinite along a direction: the constraints fix the plate there")
    V = np.linalg.pinv(B)
    W = _null(B, scale_rows=False)
    Kvv = V.T @ Hz @ V
    if W.shape[1] == 0:
        return 0.5 * (Kvv + Kvv.T), True
    Hww = W.T @ Hz @ W
    Hwv = W.T @ Hz @ V
    d = np.sqrt(np.abs(np.diag(Hww)))
    d[d == 0] = 1.0
    Hs = Hww / np.outer(d, d)
    try:
        cf = scipy.linalg.cho_factor(Hs)
        internal_pd = True
        X = scipy.linalg.cho_solve(cf, Hwv / d[:, None]) / d[:, None]
    except (scipy.linalg.LinAlgError, ValueError):
        internal_pd = False
        try:
            with warnings.catch_warnings():       # not positive definite: only the stability test uses K
                warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
                X = scipy.linalg.solve(Hww, Hwv)
        except (scipy.linalg.LinAlgError, ValueError):
            raise SingularStiffnessError("internal stiffness of the loaded mechanism", "plate held",
                                         "is singular: some part moves with the plate held fixed") from None
    K = Kvv - Hwv.T @ X
    return 0.5 * (K + K.T), internal_pd


def _stable(model, K, internal_pd, K0_range):
    """Positive definite on the loaded path: the internal part (plate held) and the plate stiffness.

    By the inertia additivity of the Schur complement, the energy's Hessian on the constraint surface is
    positive definite iff both are (directions in which the unloaded plate is already free, e.g. a plate
    turning freely on passive joints, are left out of the plate test).
    """
    if not internal_pd:
        return False
    V = K0_range
    Kr = V.T @ K @ V
    dk = np.sqrt(np.abs(np.diag(Kr)))
    dk[dk == 0] = 1.0
    return bool(np.linalg.eigvalsh(Kr / np.outer(dk, dk)).min() > 1e-10) if Kr.size else True


def _range_of_unloaded(model, K0):
    """Plate directions with stiffness (columns of V) and the free ones (rows of F), from the unloaded K."""
    D = np.diag([1.0, 1.0, 1.0 / model.size])
    ev, vec = np.linalg.eigh(D @ K0 @ D)
    keep = ev > 1e-10 * max(ev.max(), 1e-300)
    return D @ vec[:, keep], (np.linalg.inv(D) @ vec[:, ~keep]).T


def _check_wrench(wrench) -> np.ndarray:
    try:
        w = np.asarray(wrench, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InvalidParameterError("wrench", wrench, "must be (f_x, f_y, m_z) in N, N, N m") from None
    if w.size != 3 or not np.all(np.isfinite(w)):
        raise InvalidParameterError("wrench", wrench, "must be three finite numbers (f_x, f_y, m_z) in N, N, N m")
    return w


def _solve_path(model, w, off, steps=1):
    """Follow the load path 0 -> w (and preload 0 -> off) in adaptive steps; check stability at each step."""
    n = model.ndof
    u = np.zeros(n)
    lam = np.zeros(_joints(model, u, off)[2].size)
    _, _, H0, G0, _ = _system(model, u, lam, np.zeros(3), np.zeros_like(off))
    K0, _ = _condensed(model, H0, G0)
    V, free = _range_of_unloaded(model, K0)
    if free.shape[0]:
        Dw = np.array([1.0, 1.0, 1.0 / model.size])          # the wrench in N throughout
        for f_ in free:
            fd = f_ * np.array([1.0, 1.0, model.size])
            # the free direction is an eigenvector of K0 and carries its round-off (relative
            # eps * cond(K0), up to ~1e-9 for a slender-link mechanism on stiff drives): a load
            # component below 1e-7 of the load is that round-off, not a load along the free motion
            if abs((w * Dw) @ (fd / np.linalg.norm(fd))) > 1e-7 * max(np.abs(w * Dw).max(), 1e-300):
                raise InvalidParameterError(
                    "wrench", w.tolist(), "has a component along a free motion of the unloaded plate "
                    f"(direction {np.array2string(f_ / np.abs(f_).max(), precision=3)} in (x, y, θ)): "
                    "no equilibrium exists")
    else:
        free = None
    t, dt, its = 0.0, 1.0 / steps, 0
    dk0 = _plate_scale(K0, V)
    K_prev = K0
    history = [(0.0, 1.0)]                            # (load factor, smallest plate eigenvalue / unloaded)
    shrink = 1.0                                      # of an approach step, after a failed one
    while t < 1.0 - 1e-15:
        est = _fold_estimate(history, below=0.3)
        if est is not None and t < est < t + 2 * dt:
            # a fold in sight (lambda^2 extrapolated, see _fold_factor): approach it halving the distance
            # (steps short of it, where the equilibrium exists), then, within 5e-5 of it, step across to
            # confirm it (Newton fails there: no equilibrium beyond); a failed or rejected approach step
            # is retried 4 times shorter, as any step
            gap = est - t
            dt = shrink * (0.5 * gap if gap > 5e-5 else min(2 * gap + 1e-6, 9e-5))
        t1 = min(1.0, t + dt)
        out = _newton(model, t1 * w, t1 * off, u, lam, free)
        if out is None:
            if dt < 1e-4:
                fold = _fold_factor(history, t, 4 * dt)
                if fold is not None:
                    raise LimitLoadError("wrench", w.tolist(), fold, (
                        f"is beyond the first limit point: at load factor {fold:.4g} the tangent stiffness "
                        "becomes singular and no equilibrium exists beyond it (a fold, snap-through limit)"))
                raise ConvergenceError("wrench", w.tolist(),
                                       f"Newton's method did not converge beyond load factor {t:.4g} "
                                       "(try a smaller load; near a limit point the equilibrium may not exist)")
            dt /= 4
            shrink /= 4
            continue
        u1, lam1, k = out
        if dt > 1e-4 and not np.any(off) and _off_the_path(model, K_prev, V, (t1 - t) * w, u1[:3] - u[:3]):
            dt /= 4                                   # too long a step: it may have jumped a fold
            shrink /= 4
            continue
        shrink = 1.0
        its += k
        _, _, H, G, _ = _system(model, u1, lam1, t1 * w, t1 * off)
        K, ok = _condensed(model, H, G)
        if not _stable(model, K, ok, V):
            lo, hi, ulo, llo = t, t1, u, lam
            for _ in range(40):                       # bisect the first loss of positive definiteness
                mid = 0.5 * (lo + hi)
                o = _newton(model, mid * w, mid * off, ulo, llo, free)
                if o is None:
                    hi = mid
                    continue
                _, _, Hm, Gm, _ = _system(model, o[0], o[1], mid * w, mid * off)
                Km, okm = _condensed(model, Hm, Gm)
                if _stable(model, Km, okm, V):
                    lo, ulo, llo = mid, o[0], o[1]
                else:
                    hi = mid
                if hi - lo < 1e-7:
                    break
            raise LimitLoadError("wrench", w.tolist(), 0.5 * (lo + hi))
        u, lam, t, K_prev = u1, lam1, t1, K
        history.append((t, _plate_ratio(K, V, dk0)))
        dt = min(2 * dt, 1.0 - t) if dt < 1.0 else dt
    return u, lam, its


def _off_the_path(model, K, V, dw, d) -> bool:
    """A load step whose plate motion ``d`` is far from the tangent prediction ``K^-1 dw`` (scaled norm).

    Newton's method from the start of a long step can converge to an equilibrium on another branch (past
    a fold, where the path itself has no equilibrium); following the path means steps short enough that
    the tangent at their start predicts their end to within 25 %.
    """
    if not V.size or not np.any(dw):
        return False
    S = np.array([1.0, 1.0, model.size])
    Kr = V.T @ K @ V
    try:
        pred = V @ np.linalg.solve(Kr, V.T @ dw)
    except np.linalg.LinAlgError:
        return True
    return bool(np.linalg.norm(S * (d - pred)) > 0.25 * np.linalg.norm(S * pred))


def _plate_scale(K0, V):
    d = np.sqrt(np.abs(np.diag(V.T @ K0 @ V))) if V.size else np.ones(0)
    d[d == 0] = 1.0
    lam0 = np.linalg.eigvalsh((V.T @ K0 @ V) / np.outer(d, d)).min() if V.size else 1.0
    return d, lam0


def _plate_ratio(K, V, scale) -> float:
    """Smallest eigenvalue of the plate stiffness (unloaded scaling), relative to the unloaded one."""
    d, lam0 = scale
    if not V.size:
        return 1.0
    return float(np.linalg.eigvalsh((V.T @ K @ V) / np.outer(d, d)).min() / lam0)


def _fold_factor(history, t, bracket):
    """The load factor of a fold just beyond ``t``, or None when Newton failed for another reason.

    At a fold (a limit point of the load, snap-through) the smallest eigenvalue of the tangent stiffness
    goes to zero like ``sqrt(t_lim - t)``; Newton then fails within ``bracket`` of it. It is taken as a
    fold when that eigenvalue has fallen below 10 % of its unloaded value and is still falling; ``t_lim``
    is extrapolated from the last two converged states (``lambda^2`` linear in ``t``) and kept in
    ``[t, t + bracket]``.
    """
    est = _fold_estimate(history)
    if est is None or history[-1][0] != t:
        return None
    return float(min(max(est, t), t + bracket))


def _fold_estimate(history, below=0.1):
    """The extrapolated load factor of a fold ahead (see :func:`_fold_factor`), or None if none is in sight
    (the smallest plate eigenvalue not yet ``below`` its unloaded value, or not falling)."""
    if len(history) < 2:
        return None
    (ta, la), (tb, lb) = history[-2], history[-1]
    if not (0.0 <= lb < below and lb < la):
        return None
    return tb + lb**2 * (tb - ta) / (la**2 - lb**2)


@_one_blas_thread
def equilibrium(mechanism, wrench: Sequence[float], *, preload: Mapping | None = None,
                elements: int = 8, steps: int = 1) -> Equilibrium:
    """The deformed equilibrium under ``wrench`` at the mechanism's point.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Numeric.
    wrench : (3,) array_like
        ``(f_x, f_y, m_z)`` at the point, N, N, N m (a dead load).
    preload : mapping, optional
        ``{(arm, joint): offset}``: rest-angle offsets (rad) of finite joint springs (0-based indices).
    elements : int
        Corotational beam elements per flexible link.
    steps : int
        Initial number of load steps (halved adaptively when Newton's method needs it).

    Returns
    -------
    Equilibrium

    Raises
    ------
    LimitLoadError
        If the load path crosses the first limit point (the tangent stiffness stops being positive
        definite); its ``factor`` is the load factor of that point.
    ConvergenceError
        If Newton's method does not converge even in small load steps.
    """
    w = _check_wrench(wrench)
    model = build(mechanism, elements)
    off = _preload_vector(model, preload)
    if not isinstance(steps, (int, np.integer)) or steps < 1:
        raise InvalidParameterError("steps", steps, "must be a positive integer")
    u, lam, its = _solve_path(model, w, off, int(steps))
    forces = _beams(model, u)[2]
    return Equilibrium(model, w, u, lam, forces, its, offsets=off)


@_one_blas_thread
def tangent_stiffness(mechanism, wrench: Sequence[float] | None = None, preload: Mapping | None = None, *,
                      elements: int = 8) -> np.ndarray:
    """The tangent stiffness at the point, at the equilibrium under ``wrench`` (and ``preload``).

    The change of the wrench at the point per change of the plate pose ``(x, y, θ)`` at the loaded
    equilibrium: N/m, N/rad, N m/rad, order (x, y, θ) / (f_x, f_y, m_z). At zero load and no preload it
    is the unloaded stiffness of ``stiffkit.planar.Mechanism.stiffness``.

    Raises
    ------
    LimitLoadError, ConvergenceError
        As :func:`equilibrium`.
    """
    if wrench is None and preload is None:
        model = build(mechanism, elements)
        u = np.zeros(model.ndof)
        lam = np.zeros(_joints(model, u, np.zeros(len(model.joints)))[2].size)
        _, _, H, G, _ = _system(model, u, lam, np.zeros(3), np.zeros(len(model.joints)))
        return _condensed(model, H, G)[0]
    return equilibrium(mechanism, np.zeros(3) if wrench is None else wrench, preload=preload,
                       elements=elements).tangent()


@_one_blas_thread
def limit_load_factor(mechanism, wrench: Sequence[float], *, elements: int = 8, max_factor: float = 1e3,
                      preload: Mapping | None = None) -> float:
    """The load factor of the first limit point along ``wrench`` (``wrench * factor`` buckles the mechanism).

    Raises
    ------
    InvalidParameterError
        If no limit point is met up to ``max_factor`` times the wrench.
    """
    w = _check_wrench(wrench)
    # the load grows by factors of 4 (each path from zero, 8 steps, adaptive): a first step far beyond a
    # fold would leave Newton's method nothing converged to recognise the fold from
    f = 1.0
    while True:
        f = min(f, max_factor)
        try:
            try:
                equilibrium(mechanism, w * f, preload=preload, elements=elements, steps=8)
            except ConvergenceError:
                equilibrium(mechanism, w * f, preload=preload, elements=elements, steps=256)
        except LimitLoadError as exc:
            return exc.factor * f
        if f >= max_factor:
            break
        f *= 4.0
    raise InvalidParameterError("wrench", w.tolist(), f"meets no limit point up to {max_factor:g} times itself")
