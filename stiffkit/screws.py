"""Eigenscrews, centre of stiffness, compliant axes and transfer of a spatial stiffness.

Li & Xu (2008), sections 4.2-4.3, read a 6x6 stiffness through its
*eigenscrew decomposition* (Huang & Schimmels; Lipkin & Patterson): a body
held by the stiffness ``K`` behaves as if suspended by six screw springs.
This module computes that decomposition for any symmetric positive-definite
stiffness in the stiffkit convention

* twist ``t = (dx, dy, dz, dthx, dthy, dthz)`` (translation, rotation;
  Plücker *axis* coordinates),
* wrench ``w = (fx, fy, fz, mx, my, mz)`` (force, moment; Plücker *ray*
  coordinates),
* ``w = K t``, both about one reference point, base-frame axes.

The swap :data:`DELTA` (Li & Xu eq. (23)) turns a screw in ray coordinates
into the same screw in axis coordinates.

Solving the eigenscrew problem
------------------------------
Eq. (24), ``K Delta e = lambda e``, is a non-symmetric eigenproblem: a plain
``numpy.linalg.eig`` of ``K @ DELTA`` returns, for a repeated eigenstiffness,
an arbitrary and generally *non-reciprocal* basis of the eigenspace, with
which eq. (25) does not rebuild ``K``.  Put ``t = Delta e`` (the same screw as
a twist).  Then eq. (24) reads ``K t = lambda Delta t``, or

.. math:: \\Delta\\, t = \\mu\\, K\\, t, \\qquad \\mu = 1/\\lambda,

a *symmetric-definite* generalised eigenproblem (``Delta`` symmetric, ``K``
positive definite), solved as LAPACK's ``?sygv`` does (and ``scipy.linalg.eigh``
through it): with the Cholesky factor ``K = L L^T``, the symmetric
``L^-1 Delta L^-T y = mu y`` by ``numpy.linalg.eigh``, then ``t = L^-T y``
(numpy alone: a report's kernel need not import scipy for it).  Its
eigenvectors are ``K``-orthonormal,
``T^T K T = I`` and ``T^T Delta T = diag(mu)``, for repeated eigenvalues
too.  Hence the eigenscrews ``e_i = Delta t_i`` are mutually reciprocal
(``e_i^T Delta e_j = 0``, ``i != j``), ``mu_i != 0`` because ``Delta`` is
invertible (so every pitch ``h_i`` is non-zero and finite), Sylvester's law
of inertia gives three positive and three negative eigenstiffnesses, and

.. math:: K = K T\\, T^T K = \\sum_i \\lambda_i^2\\, e_i e_i^T
          = \\sum_i \\frac{\\lambda_i}{2 h_i}\\, w_i w_i^T

for any scaling ``w_i = c_i e_i`` -- eq. (25) with eqs. (26)-(27).  Every
spring constant ``k_i = lambda_i / (2 h_i) = lambda_i^2 / c_i^2`` is
positive.  No eigenscrew is a pure couple (``n_i = 0`` would need
``K11 m = 0`` with the translational block ``K11`` positive definite), so the
scaling ``|n_i| = 1`` of eq. (28) always exists.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from .checks import check_array, check_positive
from .errors import InvalidParameterError, SingularStiffnessError

__all__ = [
    "DELTA",
    "Eigenscrews",
    "CompliantAxis",
    "eigenscrews",
    "centre_of_stiffness",
    "centre_of_compliance",
    "compliant_axes",
    "transfer",
    "skew",
    "check_spatial_stiffness",
]

_I3 = np.eye(3)
_Z3 = np.zeros((3, 3))

#: Li & Xu eq. (23): swaps the first and last three components of a screw
#: (ray <-> axis coordinates).  Symmetric, ``DELTA @ DELTA = I``.
DELTA = np.block([[_Z3, _I3], [_I3, _Z3]])
DELTA.setflags(write=False)

#: relative tolerance on ``|K - K^T|`` accepted as symmetric
SYMMETRY_RTOL = 1e-9
#: smallest eigenvalue / largest eigenvalue below which K counts as singular
SINGULAR_RTOL = 1e-12


def skew(q: Any) -> np.ndarray:
    """The cross-product matrix ``[q]`` with ``[q] @ v == np.cross(q, v)``.

    Parameters
    ----------
    q : array_like, shape (3,)

    Returns
    -------
    ndarray, shape (3, 3)
    """
    x, y, z = check_array("q", q, (3,))
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _vex(s: np.ndarray) -> np.ndarray:
    """The vector of a skew-symmetric 3x3 matrix (inverse of :func:`skew`)."""
    return np.array([s[2, 1], s[0, 2], s[1, 0]])


def check_spatial_stiffness(name: str, K: Any, *, definite: bool = True) -> np.ndarray:
    """A symmetric 6x6 stiffness as a float array, or a named error.

    Parameters
    ----------
    name : str
        Parameter name for the messages.
    K : array_like, shape (6, 6)
        Spatial stiffness, twist (translation, rotation) to wrench (force,
        moment).
    definite : bool
        Also require positive definiteness.

    Returns
    -------
    ndarray, shape (6, 6)
        ``(K + K^T) / 2``.

    Raises
    ------
    ShapeError
        Not 6x6.
    InvalidParameterError
        Not finite, not symmetric (``|K - K^T| > 1e-9 |K|``), or (with
        ``definite``) indefinite.
    SingularStiffnessError
        With ``definite``: positive semi-definite but singular
        (smallest eigenvalue <= 1e-12 x largest).
    """
    arr = check_array(name, K, (6, 6))
    if not np.isfinite(arr).all():
        raise InvalidParameterError(name, K, "must be finite (inf is not a stiffness matrix entry)")
    scale = np.abs(arr).max()
    asym = np.abs(arr - arr.T).max()
    if asym > SYMMETRY_RTOL * scale:
        raise InvalidParameterError(
            name, K, f"must be symmetric (max |K - K^T| = {asym:.3g}, max |K| = {scale:.3g})")
    arr = 0.5 * (arr + arr.T)
    if definite:
        if scale == 0.0:
            raise SingularStiffnessError(name, K, "is zero; a positive-definite stiffness is needed")
        eig = np.linalg.eigvalsh(arr)
        if eig[0] < -SINGULAR_RTOL * eig[-1]:
            raise InvalidParameterError(
                name, K, f"must be positive definite (smallest eigenvalue {eig[0]:.4g} < 0: indefinite)")
        if eig[0] <= SINGULAR_RTOL * eig[-1]:
            raise SingularStiffnessError(
                name, K, f"is singular (smallest eigenvalue {eig[0]:.3g}, largest {eig[-1]:.3g}); "
                "the eigenscrew decomposition needs a positive-definite stiffness")
    return arr


@dataclass(frozen=True)
class Eigenscrews:
    """The eigenscrew decomposition of a spatial stiffness (Li & Xu eqs. (24)-(28)).

    Attributes
    ----------
    eigenstiffness : ndarray, shape (6,)
        ``lambda_i`` of eq. (24), units of ``K`` times length (N with SI
        inputs).  Three positive, three negative.
    pitch : ndarray, shape (6,)
        ``h_i = w_i^T Delta w_i / 2`` (eq. (26)), m.  Same sign as
        ``lambda_i``.
    screws : ndarray, shape (6, 6)
        Column ``i`` is the eigenscrew ``w_i = (n_i, r_i x n_i + h_i n_i)``
        (eq. (28)) in ray coordinates, scaled so that ``|n_i| = 1``.
    spring_constant : ndarray, shape (6,)
        ``k_i = lambda_i / (2 h_i)`` (eq. (27)), N/m; always > 0.
    direction : ndarray, shape (6, 3)
        ``n_i``, unit direction of each spring axis.
    point : ndarray, shape (6, 3)
        ``r_i = n_i x m_i``: the point of spring axis ``i`` nearest the
        reference point, relative to it, m.

    Notes
    -----
    Order: by decreasing ``|lambda|``; eigenstiffnesses of equal magnitude
    are interleaved positive, negative, positive, ... as in Li & Xu eq. (29).
    Within a repeated eigenstiffness the basis is a choice (any reciprocal
    basis of the eigenspace is as valid); the one returned is made unique by
    a QR factorisation of the spring directions (first direction
    unconstrained, the next with zero x-component, ...).  It depends only on
    the force parts ``n_i``, which :func:`transfer` leaves unchanged, so the
    decomposition moves with the reference point.  When the screws of a
    repeated eigenspace do not all share one pitch, the pitches and spring
    constants of the basis screws depend on that choice; the eigenstiffness
    and the eigenspace do not.  The sign of each ``w_i`` is fixed so that
    the largest component of ``n_i`` is positive.
    """

    eigenstiffness: np.ndarray
    pitch: np.ndarray
    screws: np.ndarray
    spring_constant: np.ndarray
    direction: np.ndarray
    point: np.ndarray

    @property
    def helical_pitch(self) -> np.ndarray:
        """``p_i = -2 pi h_i``, the helical-joint pitch of each screw spring (Table 3), m/rev."""
        return -2.0 * np.pi * self.pitch

    def stiffness(self) -> np.ndarray:
        """Eq. (25): ``sum_i k_i w_i w_i^T``, shape (6, 6)."""
        W = self.screws
        return (W * self.spring_constant) @ W.T

    def table(self) -> str:
        """A plain-text table of the six screw springs (as Li & Xu Table 3, SI units)."""
        def vec(v):
            return "[" + ", ".join(f"{round(float(x), 4) + 0.0:+.4f}" for x in v) + "]"
        lines = ["spring  lambda (N)     h (m)      k (N/m)     n                            "
                 "r (m)                        p = -2 pi h (m)"]
        for i in range(6):
            lines.append(f"s{i + 1}   {self.eigenstiffness[i]:+.5e}  {self.pitch[i]:+.6f}  "
                         f"{self.spring_constant[i]:.5e}  {vec(self.direction[i])}  "
                         f"{vec(self.point[i])}  {self.helical_pitch[i]:+.5f}")
        return "\n".join(lines)


def _clusters(values: np.ndarray, atol: float) -> list[np.ndarray]:
    """Index groups of ``values`` closer than ``atol`` to a neighbour (single linkage)."""
    order = np.argsort(values, kind="stable")
    groups, current = [], [order[0]]
    for a, b in zip(order[:-1], order[1:]):
        if values[b] - values[a] <= atol:
            current.append(b)
        else:
            groups.append(np.array(current))
            current = [b]
    groups.append(np.array(current))
    return groups


def eigenscrews(K: Any, *, cluster_rtol: float = 1e-9) -> Eigenscrews:
    """Eigenscrew decomposition of a spatial stiffness (Li & Xu eqs. (24)-(28)).

    Parameters
    ----------
    K : array_like, shape (6, 6)
        Symmetric positive-definite stiffness, twist (translation, rotation)
        to wrench (force, moment) about the reference point.
    cluster_rtol : float
        Eigenstiffnesses closer than ``cluster_rtol * max|lambda|`` are one
        repeated eigenstiffness: they get their mean value and a canonical
        reciprocal basis of their common eigenspace.

    Returns
    -------
    Eigenscrews

    Raises
    ------
    ShapeError, InvalidParameterError, SingularStiffnessError
        See :func:`check_spatial_stiffness`.

    Examples
    --------
    A decoupled stiffness with isotropic blocks: every line through the
    origin carries a screw spring, eigenstiffnesses ``+-sqrt(k c)``.

    >>> import numpy as np
    >>> es = eigenscrews(np.diag([4.0, 4, 4, 1, 1, 1]))
    >>> es.eigenstiffness
    array([ 2., -2.,  2., -2.,  2., -2.])
    >>> es.pitch
    array([ 0.5, -0.5,  0.5, -0.5,  0.5, -0.5])
    >>> bool(np.allclose(es.stiffness(), np.diag([4.0, 4, 4, 1, 1, 1])))
    True
    """
    K = check_spatial_stiffness("K", K)
    cluster_rtol = check_positive("cluster_rtol", cluster_rtol)
    # Delta t = mu K t  <=>  K Delta e = lambda e with e = Delta t, lambda = 1/mu
    mu, T = _eigh_definite(DELTA, K)
    lam = 1.0 / mu
    atol = cluster_rtol * np.abs(lam).max()
    for group in _clusters(lam, atol):
        if len(group) > 1:
            group = np.sort(group)
            lam[group] = lam[group].mean()
            Tg = T[:, group]
            N = (DELTA @ Tg)[:3]                      # spring directions (unscaled), 3 x p
            Q, R = np.linalg.qr(N.T)                  # N Q = R^T, lower trapezoidal
            signs = np.where(np.diag(R) < 0, -1.0, 1.0)
            T[:, group] = Tg @ (Q * signs)
    # order: decreasing |lambda|, equal magnitudes interleaved +, -, +, ...
    order = []
    for group in sorted(_clusters(np.abs(lam), atol), key=lambda g: -np.abs(lam[g]).max()):
        pos = sorted((i for i in sorted(group) if lam[i] > 0), key=lambda i: -lam[i])
        neg = sorted((i for i in sorted(group) if lam[i] < 0), key=lambda i: lam[i])
        for j in range(max(len(pos), len(neg))):
            order += pos[j:j + 1] + neg[j:j + 1]
    lam = lam[order]
    E = DELTA @ T[:, order]
    norms = np.linalg.norm(E[:3], axis=0)
    W = E / norms
    big = np.argmax(np.abs(W[:3]), axis=0)
    W = W * np.where(W[big, np.arange(6)] < 0, -1.0, 1.0) + 0.0
    n, m = W[:3].T, W[3:].T
    h = np.einsum("ij,ij->i", n, m)                   # = w^T Delta w / 2 with |n| = 1
    r = np.cross(n, m) + 0.0                          # + 0.0: no negative zeros in outputs
    for a in (lam, h, W, n, r):
        a.setflags(write=False)
    k = lam / (2.0 * h)
    k.setflags(write=False)
    return Eigenscrews(eigenstiffness=lam, pitch=h, screws=W, spring_constant=k, direction=n, point=r)


def _eigh_definite(A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``A t = mu B t`` for symmetric ``A`` and positive-definite ``B``: ``mu`` ascending, ``T^T B T = I``.

    The reduction of LAPACK ``?sygv`` (type 1): ``B = L L^T``, ``C = L^-1 A L^-T``, ``C y = mu y``,
    ``t = L^-T y``.

    >>> A, B = np.diag([1.0, -2.0]), np.diag([4.0, 1.0])
    >>> mu, T = _eigh_definite(A, B)
    >>> mu, bool(np.allclose(T.T @ B @ T, np.eye(2)))
    (array([-2.  ,  0.25]), True)
    """
    L = np.linalg.cholesky(B)
    X = np.linalg.solve(L, A)                 # L^-1 A
    C = np.linalg.solve(L, X.T)               # L^-1 (L^-1 A)^T = L^-1 A L^-T  (A symmetric)
    mu, Y = np.linalg.eigh(0.5 * (C + C.T))
    return mu, np.linalg.solve(L.T, Y)


def transfer(K: Any, q: Any) -> np.ndarray:
    """The same stiffness referred to the point displaced by ``q``.

    With ``D(q) = [[I, 0], [-[q], I]]`` (``m' = m - q x f``) and the twist
    relation ``dp = dp' + [q] dtheta`` (book/conventions.md),
    ``K' = D K D^T``: the translational block is unchanged, the coupling
    block becomes ``K12 + K11 [q]``.

    Parameters
    ----------
    K : array_like, shape (6, 6)
        Symmetric stiffness about the current reference point (need not be
        definite).
    q : array_like, shape (3,)
        Position of the new reference point relative to the current one, m.

    Returns
    -------
    ndarray, shape (6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> K = np.diag([1.0, 1, 1, 0, 0, 0])       # three translational springs at the origin
    >>> float(transfer(K, [0, 0, 2])[0, 4])        # f_x per rotation about y, seen from z = 2
    -2.0
    """
    K = check_spatial_stiffness("K", K, definite=False)
    D = np.block([[_I3, _Z3], [-skew(q), _I3]])
    return D @ K @ D.T


def centre_of_stiffness(K: Any) -> np.ndarray:
    """The centre of stiffness, relative to the reference point.

    Definition (after Loncaric 1987, "Normal forms of stiffness and
    compliance matrices", the normal form Li & Xu §1.2 invoke): the unique
    point about which the coupling block ``K12 = df/dtheta`` of ``K`` is
    **symmetric**.  There a rotation of the axes diagonalises the coupling
    block, the normal form that "maximally decouples" rotations and
    translations.
    Transferring by ``q`` changes the skew part of ``K12`` by
    ``[(tr(K11) I - K11) q]``, so

    ``q = -(tr(K11) I - K11)^{-1} vex(K12 - K12^T)``.

    Existence: ``tr(K11) I - K11`` is positive definite whenever the
    translational block ``K11`` is, so for every positive-definite ``K`` the
    centre exists and is unique.  It does not exist (or is not unique) when
    ``K11`` is singular -- a body free to translate -- and then
    :class:`~stiffkit.errors.SingularStiffnessError` is raised.  The
    coupling there vanishes altogether only for special stiffnesses (Li &
    Xu's 3-PUU at home is one); in general a symmetric coupling remains.

    Parameters
    ----------
    K : array_like, shape (6, 6)
        Symmetric stiffness whose translational block is positive definite.

    Returns
    -------
    ndarray, shape (3,)
        Position of the centre relative to the reference point, m.
    """
    K = check_spatial_stiffness("K", K, definite=False)
    K11, K12 = K[:3, :3], K[:3, 3:]
    eig = np.linalg.eigvalsh(K11)
    if eig[0] <= SINGULAR_RTOL * max(abs(eig[-1]), np.abs(K).max()):
        raise SingularStiffnessError(
            "K[:3, :3]", K11, "translational stiffness block is not positive definite: "
            "the centre of stiffness does not exist")
    M = np.trace(K11) * _I3 - K11
    return -np.linalg.solve(M, _vex(K12 - K12.T)) + 0.0


def centre_of_compliance(K: Any) -> np.ndarray:
    """The centre of compliance, relative to the reference point.

    The dual of :func:`centre_of_stiffness`: the unique point about which
    the coupling block ``C12 = dp/dm`` of the compliance ``C = K^-1`` is
    symmetric (Loncaric 1987).  It coincides with the centre of stiffness
    when the coupling vanishes there (an elastic centre).

    Parameters
    ----------
    K : array_like, shape (6, 6)
        Symmetric positive-definite stiffness.

    Returns
    -------
    ndarray, shape (3,)
        m, relative to the reference point.
    """
    K = check_spatial_stiffness("K", K)
    C = np.linalg.inv(K)
    C12, C22 = C[:3, 3:], C[3:, 3:]
    M = np.trace(C22) * _I3 - C22
    return np.linalg.solve(M, _vex(C12 - C12.T)) + 0.0


class CompliantAxis(NamedTuple):
    """A compliant axis: the line through ``point`` along ``direction``.

    ``family`` numbers the set of axes found for one pair of stiffnesses
    ``(a, b)``; ``family_dimension > 1`` means every unit combination of the
    directions of that family is a compliant-axis direction too (a
    continuum of compliant axes, as for a repeated eigenstiffness pair).
    """

    direction: np.ndarray
    point: np.ndarray
    translational_stiffness: float
    rotational_stiffness: float
    family: int
    family_dimension: int


def _sign_fix(v: np.ndarray) -> np.ndarray:
    return v if v[np.argmax(np.abs(v))] > 0 else -v


def compliant_axes(K: Any, *, rtol: float = 1e-8, detail: bool = False) -> list:
    """Compliant axes of a stiffness (Patterson & Lipkin 1993; Li & Xu §4.3).

    A line along the unit vector ``n`` through the point ``r`` is a
    compliant axis when a force along it produces a parallel translation
    and a rotation about it produces a parallel couple.  With
    ``m0 = r x n``::

        K (n, 0)  = a (n, m0)        (K11 n = a n,  K21 n = a m0)
        K (m0, n) = b (0, n)         (C22 n = n / b, C12 n = m0 / b)

    so ``n`` is a common eigenvector of the translational stiffness ``K11``
    and of the rotational compliance ``C22`` with ``(K21 - a b C12) n = 0``;
    ``n . m0 = 0`` then follows from the symmetry of ``K``.  This is the
    condition of §4.3: ``e+- = (n, m0 +- h n)`` with ``h = sqrt(b/a)`` are two
    collinear eigenscrews of eq. (24) with eigenstiffnesses ``+-sqrt(a b)``,
    and conversely two such eigenscrews give the conditions above (sum and
    difference of the two eigen-equations).  Testing it on ``K11`` and
    ``C22`` instead of on computed eigenscrews is what makes it work for a
    repeated eigenstiffness, whose computed basis need not pair collinear
    screws.

    Parameters
    ----------
    K : array_like, shape (6, 6)
        Symmetric positive-definite stiffness.
    rtol : float
        Relative tolerance for repeated eigenvalues of ``K11`` and ``C22``
        and for the null space of the stacked conditions.
    detail : bool
        Return :class:`CompliantAxis` records (direction, nearest point,
        ``a`` in N/m, ``b`` in N m/rad, family) instead of bare directions.

    Returns
    -------
    list of ndarray, shape (3,), or list of CompliantAxis
        Possibly empty (a generic stiffness has no compliant axis).  A
        continuous family contributes an orthonormal basis of its directions.
    """
    K = check_spatial_stiffness("K", K)
    rtol = check_positive("rtol", rtol)
    C = np.linalg.inv(K)
    K11, K21 = K[:3, :3], K[3:, :3]
    C12, C22 = C[:3, 3:], C[3:, 3:]
    ka, Va = np.linalg.eigh(K11)
    cb, Vb = np.linalg.eigh(C22)
    out, family = [], 0
    for ga in _clusters(ka, rtol * ka.max()):
        a = ka[ga].mean()
        for gb in _clusters(cb, rtol * cb.max()):
            c = cb[gb].mean()
            b = 1.0 / c
            # directions in both eigenspaces: null space of the stacked projectors
            Pa = _I3 - Va[:, ga] @ Va[:, ga].T
            Pb = _I3 - Vb[:, gb] @ Vb[:, gb].T
            X = K21 - a * b * C12
            scale = np.linalg.norm(K21, 2) + a * b * np.linalg.norm(C12, 2)
            rows = [Pa, Pb] + ([X / scale] if scale > 0 else [])
            _, s, Vt = np.linalg.svd(np.vstack(rows))
            basis = Vt[s <= 100.0 * rtol]             # stacked rows have norm <= 1
            if len(basis) == 0:
                continue
            # canonical basis of the family (as in eigenscrews): row j has zero
            # components 0..j-1, so a family does not come out in a random rotation
            _, basis = np.linalg.qr(basis)
            for v in basis:
                n = _sign_fix(v / np.linalg.norm(v))
                m0 = K21 @ n / a
                r = np.cross(n, m0) + 0.0
                if detail:
                    out.append(CompliantAxis(n, r, float(a), float(b), family, len(basis)))
                else:
                    out.append(n)
            family += 1
    return out
