"""The 3-PUU under load: deformed equilibrium and tangent stiffness (Chen & Kao's CCT).

Li & Xu's model (:class:`stiffkit.puu.PUU3`) is linear: ``K = J^T chi J`` (eq. (21)), six joint-space
springs ``chi = diag(K_a1, K_a2, K_a3, K_c1, K_c2, K_c3)`` seen through the Jacobian ``J`` of the nominal
pose. Under a load the plate moves, the springs carry forces ``tau`` and ``J`` changes with the pose;
the conservative congruence transformation of Chen & Kao (2000) adds the change of ``J^T tau``:

    K_T = J^T chi J + sum_i tau_i d2 rho_i / dx2.

This module makes that exact by writing the model's energy as a function of the plate pose:

* the plate pose is ``x = (dp, phi)``: the displacement of the plate centre P from the nominal pose (m)
  and the rotation vector of the plate (rad; ``R = exp([phi]_x)``, the exponential map, exact for any
  rotation below pi), in the twist ordering (translation, rotation) of the conventions page;
* ``rho_i(x)``, i = 1..3, the actuator deflections: the displacement ``d_i`` that the leg of length ``l``
  needs to reach the plate joint ``B_i = P + R b_i`` (eq. (1), computed by the model's own inverse
  kinematics, ``PUU3._legs``, for the leg of a translated plate whose joint is at ``B_i``), minus
  the commanded ``d_i`` of the nominal pose;
* ``rho_{3+i}(x) = (k_i . r_i)_0 psi_i(x)``: ``psi_i`` the exact torsion angle of leg i, the angle about
  the leg between the cross axis of its lower U joint (perpendicular to the slider's axis ``s_{2,i}`` and
  to the leg) and that of its upper U joint (perpendicular to the plate's axis ``R s_{2,i}`` and to the
  leg), scaled by the nominal ``k_i . r_i`` so that its derivative at the nominal pose is Li & Xu's
  constraint row ``(0, r_i^T)`` exactly;
* the strain energy ``U(x) = 1/2 sum chi_i rho_i(x)^2`` with the model's ``chi`` at the nominal pose
  (constants: Li & Xu's lumped actuator-and-leg springs and leg torsion, eqs. (12)-(17));
* the load: a **dead** force ``f`` at P (exact: fixed direction, applied at the plate centre) and a
  moment ``m`` conjugate to the rotation vector (potential ``-f . dp - m . phi``; for a rotation about a
  fixed axis this is the work of a fixed moment exactly, and the 3-PUU's plate turns by micro-radians).

``d rho / dx`` at ``x = 0`` is ``J`` (eqs. (5), (8), (11)), so at zero load the tangent stiffness is
``PUU3.stiffness`` to round-off. :func:`equilibrium` solves ``grad U(x) = w`` by Newton's method under
adaptive load steps (with the stability of each step checked); :func:`tangent_stiffness` is the Hessian
``d2 U / dx2`` there: symmetric (the load is conservative), in N/m, N/rad, N m/rad.

What the model neglects (as Li & Xu's does): the legs are straight and of fixed length in the kinematics
(their axial compliance is lumped into ``K_a``), they do not bend, so no leg buckles; the compliances are
those of the nominal pose; joints are ideal. Its limit points are those of the joint-space springs under the
changing geometry.

Examples
--------
>>> import numpy as np
>>> from stiffkit.puu import PUU3
>>> from stiffkit.puu import loaded as pl
>>> m = PUU3()
>>> K0 = pl.tangent_stiffness(m, m.home())                 # zero load: Li & Xu's K = J^T chi J
>>> bool(np.allclose(K0, m.stiffness(m.home()), rtol=1e-12, atol=1e-12 * np.abs(K0).max()))
True
>>> w = [20.0, 0.0, 0.0, 0.0, 0.0, 0.0]                    # Li & Xu's f_x = 20 N
>>> np.round(1e3 * pl.equilibrium(m, m.home(), w).x[[0, 4]], 4)   # x (mm) and tilt about y (mrad)
array([0.399 , 3.5625])
>>> np.round(1e3 * m.displacement(m.home(), w)[[0, 4]], 4)        # the linear model
array([0.3952, 3.533 ])
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..checks import check_array
from ..errors import ConvergenceError, InvalidParameterError, LimitLoadError
from .model import PUU3

__all__ = ["Equilibrium", "energy", "equilibrium", "tangent_stiffness", "limit_load_factor"]

_NSERIES = 24                      # terms of the series of sin(t)/t, (1 - cos t)/t^2: exact to eps for t <= pi
_N = np.arange(_NSERIES, dtype=float)
_FACT = np.array([math.factorial(n) for n in range(2 * _NSERIES + 3)], float)
_SG = (-1.0) ** _N
# rows: coefficients of s^n, n s^(n-1), n (n-1) s^(n-2) in a, a', a'' (and b, b', b'')
_CA = (_SG / _FACT[2 * np.arange(_NSERIES) + 1]) * np.stack([np.ones(_NSERIES), _N, _N * (_N - 1)])
_CB = (_SG / _FACT[2 * np.arange(_NSERIES) + 2]) * np.stack([np.ones(_NSERIES), _N, _N * (_N - 1)])


# ------------------------------------------------------------------------------------ the rotation
def _series(s: float):
    """a(s) = sin(t)/t and b(s) = (1 - cos t)/t^2 with s = t^2, and their first two s-derivatives.

    Power series in s (no 0/0 at s = 0); with 24 terms the truncation is below eps for t <= pi.
    """
    pw = s ** _N                                            # s^n
    pw1 = np.concatenate([[0.0], pw[:-1]])                  # s^(n-1)
    pw2 = np.concatenate([[0.0, 0.0], pw[:-2]])             # s^(n-2)
    P = np.stack([pw, pw1, pw2])
    return (_CA * P).sum(axis=1), (_CB * P).sum(axis=1)


def _cross_matrix(v: np.ndarray) -> np.ndarray:
    """[v]_x for v (..., 3): [v]_x u = v x u, shape (..., 3, 3)."""
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def _rotate(phi: np.ndarray, v: np.ndarray):
    """R(phi) v and its first and second derivatives in phi, for rows v (n, 3).

    ``R v = v + a phi x v + b phi x (phi x v)`` (Rodrigues, a and b by ``_series``).

    Returns
    -------
    Rv : (n, 3); D : (n, 3, 3), ``D[., i, k] = d(Rv)_i / d phi_k``;
    S : (n, 3, 3, 3), ``S[., i, k, l] = d2(Rv)_i / d phi_k d phi_l``.
    """
    (a, a1, a2), (b, b1, b2) = _series(float(phi @ phi))
    I = np.eye(3)
    c = np.cross(phi, v)                                       # phi x v
    pv = v @ phi
    dd = phi[None, :] * pv[:, None] - v * (phi @ phi)          # phi x (phi x v)
    dc = -_cross_matrix(v)                                     # d c_i / d phi_k
    ddd = (I[None, :, :] * pv[:, None, None] + phi[None, :, None] * v[:, None, :]
           - 2.0 * v[:, :, None] * phi[None, None, :])         # d dd_i / d phi_k
    d2dd = (I[None, :, :, None] * v[:, None, None, :] + I[None, :, None, :] * v[:, None, :, None]
            - 2.0 * v[:, :, None, None] * I[None, None, :, :])  # d2 dd_i / d phi_k d phi_l
    ga = 2.0 * a1 * phi                                        # d a / d phi
    gb = 2.0 * b1 * phi
    Ha = 4.0 * a2 * np.outer(phi, phi) + 2.0 * a1 * I
    Hb = 4.0 * b2 * np.outer(phi, phi) + 2.0 * b1 * I
    Rv = v + a * c + b * dd
    D = c[:, :, None] * ga + a * dc + dd[:, :, None] * gb + b * ddd
    S = (c[:, :, None, None] * Ha + dc[:, :, :, None] * ga[None, None, None, :]
         + dc[:, :, None, :] * ga[None, None, :, None]
         + dd[:, :, None, None] * Hb + ddd[:, :, :, None] * gb[None, None, None, :]
         + ddd[:, :, None, :] * gb[None, None, :, None] + b * d2dd)
    return Rv, D, S


# ------------------------------------------------------------------------------------ the energy
@dataclass(frozen=True)
class _Nominal:
    model: PUU3
    pose: np.ndarray          # (3,) nominal P (m)
    d0: np.ndarray            # (3,) commanded actuator displacements (m)
    chi: np.ndarray           # (6,) Li & Xu's joint stiffnesses at the nominal pose (N/m, N m/rad)
    kr0: np.ndarray           # (3,) k_i . r_i at the nominal pose


def _nominal(model: Any, pose: Any) -> _Nominal:
    if not isinstance(model, PUU3):
        raise InvalidParameterError("model", model, "must be a stiffkit.puu.PUU3")
    p = check_array("pose", pose, (3,))
    if not np.all(np.isfinite(p)):
        raise InvalidParameterError("pose", p, "must be three finite coordinates (m)")
    model.stiffness(p)                        # UnreachableError / SingularStiffnessError at a bad pose
    L = model._legs(p, limits=True)
    return _Nominal(model, p, L.d.copy(), model.joint_stiffness(p), L.kr.copy())


def _legs_at(nom: _Nominal, x: np.ndarray):
    """The model's leg geometry for the plate at pose x: leg i of a plate translated so that B_i = P + R b_i."""
    m = nom.model
    Rv, Dv, Sv = _rotate(x[3:], np.concatenate([m.b_vec, m.s2]))
    Rb, Db, Sb, Rs, Ds, Ss = Rv[:3], Dv[:3], Sv[:3], Rv[3:], Dv[3:], Sv[3:]
    P = nom.pose + x[:3]
    L = m._legs(P[None, :] + Rb - m.b_vec, limits=False)         # pose j places leg j exactly
    i = np.arange(3)
    return L.d[i, i], L.k[i, i], L.kh[i, i], (Db, Sb), (Rs, Ds, Ss)


def _energy_terms(nom: _Nominal, x: np.ndarray):
    """rho (6,), d rho / dx (6, 6) and d2 rho / dx2 (6, 6, 6) at x = (dp, phi)."""
    m = nom.model
    d, k, kh, (Db, Sb), (t, Dt, St) = _legs_at(nom, x)
    if not (np.all(np.isfinite(d)) and np.all(kh > 0)):
        return None
    I = np.eye(3)
    h, s2, l = m.h, m.s2, m.l
    # e_i = P + R b_i - a_i: first derivatives (3, 3, 6); second only in the rotation block
    E = np.concatenate([np.broadcast_to(I, (3, 3, 3)), Db], axis=-1)
    E2 = np.zeros((3, 3, 6, 6))
    E2[:, :, 3:, 3:] = Sb
    # eq. (1) |e - d h| = l, implicit: d_e = k / (k.h), d_ee = (I - h d_e^T - d_e h^T + d_e d_e^T)/(l k.h)
    de = k / kh[:, None]
    dee = (I - h[:, :, None] * de[:, None, :] - de[:, :, None] * h[:, None, :]
           + de[:, :, None] * de[:, None, :]) / (l * kh)[:, None, None]
    ga = np.einsum("ij,ijx->ix", de, E)
    Ha = np.einsum("ijx,ijk,iky->ixy", E, dee, E) + np.einsum("ij,ijxy->ixy", de, E2)
    # the leg direction k = (e - d h)/l: dk/de = (I - h d_e^T)/l, d2k_j/de2 = -h_j d_ee / l
    ke = (I - h[:, :, None] * de[:, None, :]) / l
    K1 = np.einsum("ijm,imx->ijx", ke, E)
    K2 = (-np.einsum("ij,imx,imn,iny->ijxy", h, E, dee, E) / l
          + np.einsum("ijm,imxy->ijxy", ke, E2))
    # z = (k, t), t = R s_2 (the plate's U-joint axis)
    Z1 = np.zeros((3, 6, 6))
    Z1[:, :3] = K1
    Z1[:, 3:, 3:] = Dt
    Z2 = np.zeros((3, 6, 6, 6))
    Z2[:, :3] = K2
    Z2[:, 3:, 3:, 3:] = St
    # torsion angle psi = atan2(Y, X), Y = (k x s2) . t, X = s2 . t - (s2 . k)(k . t)  (|k| = 1)
    kt = np.einsum("ij,ij->i", k, t)
    ks = np.einsum("ij,ij->i", k, s2)
    Y = np.einsum("ij,ij->i", np.cross(k, s2), t)
    X = np.einsum("ij,ij->i", s2, t) - ks * kt
    Yz = np.concatenate([np.cross(s2, t), np.cross(k, s2)], axis=-1)
    Xz = np.concatenate([-s2 * kt[:, None] - ks[:, None] * t, s2 - ks[:, None] * k], axis=-1)
    Yzz = np.zeros((3, 6, 6))
    S2x = _cross_matrix(s2)
    Yzz[:, :3, 3:] = S2x
    Yzz[:, 3:, :3] = np.swapaxes(S2x, -1, -2)
    Xzz = np.zeros((3, 6, 6))
    Xzz[:, :3, :3] = -(s2[:, :, None] * t[:, None, :] + t[:, :, None] * s2[:, None, :])
    Xkt = -(s2[:, :, None] * k[:, None, :] + ks[:, None, None] * I)
    Xzz[:, :3, 3:] = Xkt
    Xzz[:, 3:, :3] = np.swapaxes(Xkt, -1, -2)
    n2 = X * X + Y * Y
    psi = np.arctan2(Y, X)
    N = X[:, None] * Yz - Y[:, None] * Xz
    pz = N / n2[:, None]
    M = (Yz[:, :, None] * Xz[:, None, :] - Xz[:, :, None] * Yz[:, None, :]
         + X[:, None, None] * Yzz - Y[:, None, None] * Xzz)
    pzz = M / n2[:, None, None] - 2.0 * N[:, :, None] * (X[:, None] * Xz + Y[:, None] * Yz)[:, None, :] \
        / (n2 * n2)[:, None, None]
    gc = np.einsum("iz,izx->ix", pz, Z1)
    Hc = np.einsum("izx,izw,iwy->ixy", Z1, pzz, Z1) + np.einsum("iz,izxy->ixy", pz, Z2)
    kr0 = nom.kr0
    rho = np.concatenate([d - nom.d0, kr0 * psi])
    g = np.concatenate([ga, kr0[:, None] * gc])
    H = np.concatenate([Ha, kr0[:, None, None] * Hc])
    return rho, g, 0.5 * (H + np.swapaxes(H, -1, -2))


def energy(model: PUU3, pose: Sequence[float], x: Sequence[float]):
    """Strain energy of the 3-PUU at plate pose ``x``, its gradient and Hessian, and the joint-space terms.

    Parameters
    ----------
    model : PUU3
    pose : (3,) array_like
        Nominal (commanded) pose of the plate centre P (m).
    x : (6,) array_like
        ``(dp, phi)``: displacement of P from ``pose`` (m) and rotation vector of the plate (rad).

    Returns
    -------
    dict
        ``U`` (J), ``gradient`` (6,) (N, N m), ``hessian`` (6, 6) (the tangent stiffness at x),
        ``rho`` (6,) joint-space deflections (m, rad), ``tau`` (6,) = chi rho, the actuator forces along
        the rails (N) and the leg torsion terms (N m), ``jacobian`` (6, 6) = d rho / dx.

    Raises
    ------
    ConvergenceError
        If x is out of reach of the legs (eq. (1) has no root).
    """
    nom = _nominal(model, pose)
    xx = check_array("x", x, (6,))
    return _evaluate(nom, xx)


def _evaluate(nom: _Nominal, x: np.ndarray, strict: bool = True):
    terms = _energy_terms(nom, x)
    if terms is None:
        if not strict:
            return None
        raise ConvergenceError("x", x, "is out of reach of the legs: eq. (1) has no real root there")
    rho, g, H = terms
    tau = nom.chi * rho
    grad = tau @ g
    hess = np.einsum("i,ix,iy->xy", nom.chi, g, g) + np.einsum("i,ixy->xy", tau, H)
    return dict(U=0.5 * float(tau @ rho), gradient=grad, hessian=0.5 * (hess + hess.T), rho=rho, tau=tau,
                jacobian=g)


# ------------------------------------------------------------------------------------ the solve
@dataclass
class Equilibrium:
    """A converged equilibrium of the loaded 3-PUU.

    Attributes
    ----------
    model : PUU3
    pose : (3,) ndarray
        Nominal pose of P (m).
    wrench : (6,) ndarray
        ``(f, m)`` at P (N, N m).
    x : (6,) ndarray
        ``(dp, phi)``: displacement of P (m) and rotation vector of the plate (rad).
    tau : (6,) ndarray
        Joint-space forces ``chi rho``: actuator forces along the rails (N), leg torsion terms (N m).
    tangent : (6, 6) ndarray
        Tangent stiffness at the equilibrium (N/m, N/rad, N m/rad).
    iterations : int
        Newton iterations, all load steps together.
    load_factor : float
    """

    model: PUU3
    pose: np.ndarray
    wrench: np.ndarray
    x: np.ndarray
    tau: np.ndarray
    tangent: np.ndarray
    iterations: int
    load_factor: float = 1.0

    @property
    def displacement(self) -> np.ndarray:
        """``(dp, phi)`` of the plate (m, rad), shape (6,)."""
        return self.x.copy()

    @property
    def plate_centre(self) -> np.ndarray:
        """Deformed position of P (m), shape (3,)."""
        return self.pose + self.x[:3]


def _check_wrench(wrench) -> np.ndarray:
    try:
        w = np.asarray(wrench, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError("wrench", wrench,
                                    "must be six finite numbers (f_x, f_y, f_z, m_x, m_y, m_z) in N and N m") from None
    if w.shape != (6,) or not np.all(np.isfinite(w)):
        raise InvalidParameterError("wrench", wrench,
                                    "must be six finite numbers (f_x, f_y, f_z, m_x, m_y, m_z) in N and N m")
    return w


def _scaling(nom: _Nominal) -> np.ndarray:
    """Multiplies a pose change (dp, phi) into metres: (dp, l phi)."""
    return np.array([1.0, 1.0, 1.0, nom.model.l, nom.model.l, nom.model.l])


def _newton(nom, w, x, max_iter):
    """Newton's method on grad U(x) = w from x; (x, state, iterations) or None.

    Converged when the step is below the resolution of the legs' inverse kinematics (or 1e-13 of the
    pose), or when the residual is at round-off, 1e-11 of the forces that make it up (near a limit point
    the step stalls at round-off / the small eigenvalue, which can exceed the first test).
    """
    S = _scaling(nom)
    tol = 64 * np.finfo(float).eps * nom.model.l     # the resolution of the legs' inverse kinematics (m)
    st = _evaluate(nom, x, strict=False)
    for it in range(1, max_iter + 1):
        if st is None:
            return None
        r = w - st["gradient"]
        floor = np.abs(w) + np.abs(st["tau"]) @ np.abs(st["jacobian"])
        if it > 1 and np.all(np.abs(r) <= 1e-11 * floor):
            return x, st, it - 1
        H = st["hessian"]
        d = np.sqrt(np.abs(np.diag(H)))
        d[d == 0] = 1.0
        try:
            dx = np.linalg.solve(H / np.outer(d, d), r / d) / d
        except np.linalg.LinAlgError:
            return None
        x = x + dx
        if (not np.all(np.isfinite(x)) or np.linalg.norm(x[3:]) > 0.9 * math.pi
                or np.linalg.norm(dx[3:]) > 0.25 or np.linalg.norm(dx[:3]) > 0.1 * nom.model.l):
            return None                  # a step beyond the series' range or too long to trust: a shorter load step
        st = _evaluate(nom, x, strict=False)
        if st is not None and np.linalg.norm(dx * S) <= 1e-13 * np.linalg.norm(x * S) + tol:
            return x, st, it
    return None


def _min_eig(K, d):
    return float(np.linalg.eigvalsh(K / np.outer(d, d)).min())


def _off_the_path(nom, K, dw, dx) -> bool:
    """A load step whose pose change ``dx`` is far from the tangent prediction ``K^-1 dw`` (scaled norm).

    From the start of a long step Newton's method can converge to an equilibrium on another branch;
    following the path means steps short enough that the tangent at their start predicts their end to
    within 25 % (as in :mod:`stiffkit.loaded`).
    """
    if not np.any(dw):
        return False
    S = _scaling(nom)
    try:
        pred = np.linalg.solve(K, dw)
    except np.linalg.LinAlgError:
        return True
    return bool(np.linalg.norm((dx - pred) * S) > 0.25 * np.linalg.norm(pred * S))


def _solve_path(nom, w, steps, max_iter):
    x = np.zeros(6)
    st = _evaluate(nom, x)
    d0 = np.sqrt(np.diag(st["hessian"]))
    lam0 = _min_eig(st["hessian"], d0)
    t, dt, its = 0.0, 1.0 / steps, 0
    K_prev = st["hessian"]
    history = [(0.0, 1.0)]
    while t < 1.0 - 1e-15:
        t1 = min(1.0, t + dt)
        out = _newton(nom, t1 * w, x, max_iter)
        if out is None:
            if dt < 1e-4:
                (ta, la), (tb, lb) = history[-2:] if len(history) > 1 else (history[0], history[0])
                if len(history) > 1 and 0.0 <= lb < 0.1 and lb < la:
                    est = tb + lb ** 2 * (tb - ta) / (la ** 2 - lb ** 2)
                    fold = float(min(max(est, t), t + 4 * dt))
                    raise LimitLoadError("wrench", w.tolist(), fold, (
                        f"is beyond the first limit point: at load factor {fold:.4g} the tangent stiffness "
                        "becomes singular and no equilibrium exists beyond it (a fold)"))
                raise ConvergenceError("wrench", w.tolist(),
                                       f"Newton's method did not converge beyond load factor {t:.4g} "
                                       f"(max_iter = {max_iter}; near a limit point the equilibrium may not exist)")
            dt /= 4
            continue
        x1, st1, k = out
        if dt > 1e-4 and _off_the_path(nom, K_prev, (t1 - t) * w, x1 - x):
            dt /= 4                                  # too long a step: it may have jumped to another branch
            continue
        lam = _min_eig(st1["hessian"], d0) / lam0
        if lam <= 1e-10:
            lo, hi, xlo = t, t1, x
            for _ in range(60):                      # bisect the first loss of positive definiteness
                mid = 0.5 * (lo + hi)
                o = _newton(nom, mid * w, xlo, max_iter)
                if o is not None and _min_eig(o[1]["hessian"], d0) / lam0 > 1e-10:
                    lo, xlo = mid, o[0]
                else:
                    hi = mid
                if hi - lo < 1e-8:
                    break
            raise LimitLoadError("wrench", w.tolist(), 0.5 * (lo + hi))
        x, t, its, K_prev = x1, t1, its + k, st1["hessian"]
        history.append((t, lam))
        dt = min(2 * dt, 1.0 - t) if dt < 1.0 else dt
    return x, _evaluate(nom, x), its


def equilibrium(model: PUU3, pose: Sequence[float], wrench: Sequence[float], *, steps: int = 1,
                max_iter: int = 30) -> Equilibrium:
    """The deformed equilibrium of the 3-PUU commanded to ``pose`` under ``wrench`` at P.

    Parameters
    ----------
    model : PUU3
    pose : (3,) array_like
        Nominal pose of the plate centre P (m): the actuators hold its ``d_i`` (eq. (1)).
    wrench : (6,) array_like
        ``(f_x, f_y, f_z, m_x, m_y, m_z)`` at P, base-frame axes (N, N m): a dead force at P and a moment
        conjugate to the plate's rotation vector (see the module docstring).
    steps : int
        Initial number of load steps (refined adaptively when Newton's method needs it).
    max_iter : int
        Newton iterations per load step.

    Returns
    -------
    Equilibrium

    Raises
    ------
    InvalidParameterError
        For a wrench that is not six finite numbers, a model that is not a PUU3, bad ``steps``/``max_iter``.
    UnreachableError, SingularStiffnessError
        For a nominal pose out of reach or singular (as :meth:`stiffkit.puu.PUU3.stiffness`).
    LimitLoadError
        If the load path crosses the first limit point (the tangent stiffness stops being positive
        definite); its ``factor`` is the load factor of that point.
    ConvergenceError
        If Newton's method does not converge even in small load steps.
    """
    w = _check_wrench(wrench)
    for name, val in (("steps", steps), ("max_iter", max_iter)):
        if not isinstance(val, (int, np.integer)) or isinstance(val, bool) or val < 1:
            raise InvalidParameterError(name, val, "must be a positive integer")
    nom = _nominal(model, pose)
    x, st, its = _solve_path(nom, w, int(steps), int(max_iter))
    return Equilibrium(model, nom.pose.copy(), w, x, st["tau"], st["hessian"], its)


def tangent_stiffness(model: PUU3, pose: Sequence[float], wrench: Sequence[float] | None = None, *,
                      max_iter: int = 30) -> np.ndarray:
    """Tangent stiffness of the 3-PUU at its loaded equilibrium, shape (6, 6).

    ``K_T = J^T chi J + sum_i tau_i d2 rho_i / dx2`` (Chen & Kao's conservative congruence transformation)
    at the equilibrium of :func:`equilibrium`, rows (f, m) and columns (dp, phi): N/m, N/rad, N m/m,
    N m/rad. Symmetric: the load is conservative (a dead force at P, a moment conjugate to the rotation
    vector). With ``wrench=None`` (or zeros) it is :meth:`stiffkit.puu.PUU3.stiffness` (Li & Xu eq. (21)).

    Raises
    ------
    InvalidParameterError, UnreachableError, SingularStiffnessError, LimitLoadError, ConvergenceError
        As :func:`equilibrium`.
    """
    if wrench is None:
        nom = _nominal(model, pose)
        return _evaluate(nom, np.zeros(6))["hessian"]
    return equilibrium(model, pose, wrench, max_iter=max_iter).tangent


def limit_load_factor(model: PUU3, pose: Sequence[float], wrench: Sequence[float], *,
                      max_factor: float = 1e3) -> float:
    """The load factor of the first limit point along ``wrench`` (``wrench * factor`` is the limit load).

    Raises
    ------
    InvalidParameterError
        If no limit point is met up to ``max_factor`` times the wrench (or the legs leave their reach first:
        then the equilibrium fails to converge and no limit point is claimed).
    """
    w = _check_wrench(wrench)
    f = 1.0
    while True:
        f = min(f, max_factor)
        try:
            equilibrium(model, pose, w * f, steps=8)
        except LimitLoadError as exc:
            return exc.factor * f
        except ConvergenceError as exc:
            raise InvalidParameterError("wrench", w.tolist(),
                                        f"meets no limit point before the equilibrium is lost at "
                                        f"{f:g} times itself ({exc.reason})") from None
        if f >= max_factor:
            break
        f *= 4.0
    raise InvalidParameterError("wrench", w.tolist(), f"meets no limit point up to {max_factor:g} times itself")
