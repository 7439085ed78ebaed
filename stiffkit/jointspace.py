"""The conventional joint-stiffness method ``K = J^T K_q J`` for planar parallel mechanisms.

This is the *second*, independent method that Nagai & Liu compare their
procedure with (§III-D condition 1, §V eq. (36)); see also Gosselin (1990) and
Tsai (1999).  It models the links as rigid and every actuated joint as
a torsional spring, and shares no compliance formula with the planar engine
(:mod:`stiffkit.planar`): it is pure kinematics of the rigid mechanism.

Derivation (what this module computes)
--------------------------------------
Plate twist ``t = (v_x, v_y, omega)`` of the point ``P`` (the mechanism's
``point``), base axes.  A unit rotation of a revolute joint at ``p`` moves the
plate, if it were the only joint, by the unit twist::

    s = (-(P - p)_y, (P - p)_x, 1).

An arm of three revolute joints (links rigid) therefore gives
``t = S_i qdot_i`` with ``S_i = [s_i1 s_i2 s_i3]`` (3x3), and as long as the
arm is not at a serial singularity (``det S_i != 0``) every plate twist fixes
all three joint rates, ``qdot_i = S_i^-1 t``, passive joints included: the
passive joints are *free* (no torque), they just follow.  The rows of
``S_i^-1`` that belong to actuated joints are the rows of the **actuation
Jacobian** ``J`` (one row per actuator, all arms stacked), the map from the
plate twist to the actuated joint rates.  With the actuator stiffnesses
``K_q = diag(k)`` and the principle of virtual work (``w^T t = tau^T qdot``),
the plate stiffness at ``P`` is::

    K = J^T K_q J        (n_a x 3 Jacobian, n_a actuators)

This holds unchanged for **redundant actuation** (``n_a > 3``): ``J`` is then
tall, ``K`` is still ``J^T K_q J``, and the actuator torques that balance no
load (``J^T tau = 0``, the null space of ``J^T``) are internal forces
(:func:`offset_statics`).

Conventions and limits
----------------------
* Joint stiffness ``0`` is passive, a positive number or a sympy expression
  is an actuator spring (N*m/rad).  A rigid joint (``inf``) makes the
  stiffness infinite along its row of ``J``: :class:`SingularStiffnessError`.
* Links are rigid by definition of the method.  A mechanism with a
  :class:`~stiffkit.planar.Beam` link is refused unless ``ignore_links=True``
  (then its links are treated as rigid).
* Every arm must have exactly three joints (planar full mobility per arm).
  Fewer joints constrain the plate (infinite stiffness,
  :class:`SingularStiffnessError`); more make the joint rates undetermined
  (:class:`InvalidParameterError`).
* Symbolic and numeric inputs share one code path: sympy matrices (entries
  cancelled one by one) as soon as a coordinate or a stiffness is symbolic,
  float arrays otherwise.

Examples
--------
>>> import math
>>> from stiffkit.planar import Arm, Mechanism
>>> from stiffkit import jointspace
>>> a1 = Arm([(0, 0), (1, 0), (1, 1)], [2.0, 3.0, 0], [None, None])
>>> a2 = Arm([(2, 0), (2, 1), (1, 1)], [5.0, 0, 0], [None, None])
>>> jointspace.stiffness(Mechanism([a1, a2], (1, 1))).round(12)
array([[8., 3., 0.],
       [3., 5., 0.],
       [0., 0., 0.]])
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np
import sympy as sp

from .checks import check_array, is_infinite, is_symbolic
from .errors import InvalidParameterError, SingularStiffnessError

__all__ = [
    "unit_twist",
    "arm_twist_matrix",
    "arm_joint_rates",
    "actuators",
    "actuation_jacobian",
    "actuator_stiffness",
    "stiffness",
    "compliance",
    "offset_statics",
]


# --------------------------------------------------------------------------- helpers
def _symbolic(mechanism: Any) -> bool:
    return bool(mechanism.symbolic)


def _check_mechanism(mechanism: Any) -> None:
    from .planar import Mechanism

    if not isinstance(mechanism, Mechanism):
        raise InvalidParameterError("mechanism", mechanism, "must be a stiffkit.planar.Mechanism")


def _is_passive(k: Any) -> bool:
    return (not is_infinite(k)) and k == 0


def _cancel(M: sp.MatrixBase) -> sp.Matrix:
    return sp.Matrix(M).applyfunc(lambda e: sp.cancel(sp.together(e)))


def unit_twist(joint: Sequence[Any], point: Sequence[Any], symbolic: bool = False) -> Any:
    """Plate twist at ``point`` per unit rotation (rad) of a revolute joint at ``joint``.

    Parameters
    ----------
    joint, point : (x, y)
        Joint position and reference point, m, base axes.
    symbolic : bool
        Return a sympy column (otherwise a float array).

    Returns
    -------
    (3,) ndarray or (3, 1) sympy.Matrix
        ``(-(P - p)_y, (P - p)_x, 1)``: m/rad, m/rad, 1.
    """
    dx, dy = point[0] - joint[0], point[1] - joint[1]
    if symbolic:
        return sp.Matrix([-sp.sympify(dy), sp.sympify(dx), 1])
    return np.array([-float(dy), float(dx), 1.0])


def arm_twist_matrix(arm: Any, point: Sequence[Any], symbolic: bool | None = None) -> Any:
    """``S_i = [s_i1 ... s_im]``: plate twist at ``point`` per unit joint rates of one arm (rigid links).

    Returns
    -------
    (3, m) ndarray or sympy.Matrix
    """
    sym = (arm.symbolic or any(is_symbolic(v) for v in point)) if symbolic is None else symbolic
    cols = [unit_twist(p, point, sym) for p in arm.points]
    return sp.Matrix.hstack(*cols) if sym else np.column_stack(cols)


def _inverse3(S: Any, name: str, symbolic: bool) -> Any:
    """Inverse of a (non-symmetric) 3x3 twist matrix, or a serial-singularity error."""
    reason = ("is singular: the arm is at a serial singularity (its three joints are collinear), "
              "so the plate twist does not fix the joint rates and the stiffness is infinite "
              "along the arm's line")
    if symbolic:
        det = sp.cancel(S.det(method="berkowitz"))
        if det == 0:
            raise SingularStiffnessError(name, S, reason)
        return S.adjugate().applyfunc(lambda e: sp.cancel(e / det))
    A = np.asarray(S, float)
    scale = max(1.0, float(np.max(np.abs(A))))
    if np.linalg.matrix_rank(A, tol=1e-12 * scale ** 2) < 3:
        raise SingularStiffnessError(name, A, reason)
    return np.linalg.inv(A)


def arm_joint_rates(arm: Any, point: Sequence[Any], name: str = "arm",
                    symbolic: bool | None = None) -> Any:
    """``S_i^-1``: the three joint rates of an arm per unit plate twist at ``point``.

    Raises
    ------
    SingularStiffnessError
        At a serial singularity of the arm (collinear joints), or if the
        arm has fewer than three joints (it constrains the plate rigidly).
    InvalidParameterError
        If the arm has more than three joints.
    """
    if arm.m < 3:
        raise SingularStiffnessError(
            name, arm.points, f"has {arm.m} joints: with rigid links it constrains the plate "
            "rigidly (infinite stiffness); the joint-space method needs three joints per arm")
    if arm.m > 3:
        raise InvalidParameterError(
            name, arm.points, f"has {arm.m} joints: the plate twist does not fix its joint rates "
            "(kinematically redundant arm); the joint-space method needs three joints per arm")
    sym = (arm.symbolic or any(is_symbolic(v) for v in point)) if symbolic is None else symbolic
    return _inverse3(arm_twist_matrix(arm, point, sym), f"twist matrix S of {name}", sym)


# --------------------------------------------------------------------------- the method
def _validate(mechanism: Any, ignore_links: bool) -> None:
    _check_mechanism(mechanism)
    for i, arm in enumerate(mechanism.arms):
        for j, link in enumerate(arm.links):
            if link is not None and not ignore_links:
                raise InvalidParameterError(
                    f"arms[{i}].links[{j}]", link,
                    "is flexible, but the joint-space method assumes rigid links "
                    "(pass ignore_links=True to treat every link as rigid)")
        for j, k in enumerate(arm.joints):
            if is_infinite(k):
                raise SingularStiffnessError(
                    f"arms[{i}].joints[{j}]", k,
                    "is rigid (inf): with rigid links the stiffness is infinite along its row "
                    "of the actuation Jacobian; give it a finite stiffness or make it passive (0)")
    if not any(not _is_passive(k) for arm in mechanism.arms for k in arm.joints):
        raise InvalidParameterError("mechanism", mechanism,
                                    "has no actuated joint (every joint stiffness is 0)")


def actuators(mechanism: Any) -> list[tuple[int, int]]:
    """``(arm, joint)`` (0-based) of every actuated joint (stiffness not 0), in row order of ``J``."""
    _check_mechanism(mechanism)
    return [(i, j) for i, arm in enumerate(mechanism.arms)
            for j, k in enumerate(arm.joints) if not _is_passive(k)]


def actuation_jacobian(mechanism: Any, *, ignore_links: bool = False) -> Any:
    """The actuation Jacobian ``J`` (``n_a x 3``): actuated joint rates per unit plate twist at ``P``.

    Row ``r`` belongs to actuator ``actuators(mechanism)[r]`` and is the row of
    ``S_i^-1`` of that joint (see the module docstring).  ``n_a`` may exceed 3
    (redundant actuation).

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Arms of three revolute joints each; ``mechanism.point`` is ``P``.
    ignore_links : bool
        Treat flexible links as rigid instead of refusing them.

    Returns
    -------
    (n_a, 3) ndarray or sympy.Matrix
        Units rad/m (first two columns) and rad/rad (third).

    Raises
    ------
    InvalidParameterError
        Flexible link (unless ``ignore_links``), no actuator, an arm of more
        than three joints.
    SingularStiffnessError
        A rigid joint, an arm of fewer than three joints, or an arm at a
        serial singularity: the stiffness is infinite there.
    """
    _validate(mechanism, ignore_links)
    sym = _symbolic(mechanism)
    rows = []
    for i, arm in enumerate(mechanism.arms):
        act = [j for j, k in enumerate(arm.joints) if not _is_passive(k)]
        if not act:
            continue
        Sinv = arm_joint_rates(arm, mechanism.point, name=f"arms[{i}]", symbolic=sym)
        for j in act:
            rows.append(Sinv[j, :] if sym else Sinv[j])
    return sp.Matrix.vstack(*rows) if sym else np.vstack(rows)


def actuator_stiffness(mechanism: Any) -> Any:
    """``K_q = diag(k)`` of the actuated joints, N*m/rad, in row order of :func:`actuation_jacobian`."""
    _check_mechanism(mechanism)
    ks = [mechanism.arms[i].joints[j] for i, j in actuators(mechanism)]
    if _symbolic(mechanism):
        return sp.diag(*ks)
    return np.diag([float(k) for k in ks])


def stiffness(mechanism: Any, *, ignore_links: bool = False) -> Any:
    """Plate stiffness at ``P`` by the joint-space method: ``K = J^T K_q J``.

    Returns
    -------
    (3, 3) ndarray or sympy.Matrix
        Order ``(x, y, theta)`` / ``(fx, fy, mz)``; N/m, N, N*m/rad.  Sympy
        (entries cancelled) when the mechanism is symbolic.

    Raises
    ------
    InvalidParameterError, SingularStiffnessError
        See :func:`actuation_jacobian`.
    """
    J = actuation_jacobian(mechanism, ignore_links=ignore_links)
    Kq = actuator_stiffness(mechanism)
    if isinstance(J, sp.MatrixBase):
        return _cancel(J.T * Kq * J)
    K = J.T @ Kq @ J
    return 0.5 * (K + K.T)


def compliance(mechanism: Any, *, ignore_links: bool = False) -> Any:
    """``K^-1`` of :func:`stiffness` (m/N, 1/N, rad/(N*m)).

    Raises
    ------
    SingularStiffnessError
        If ``K`` is singular: the plate has a free motion with every actuator
        locked (a parallel, type II, singularity), e.g. fewer than three
        independent actuators or plate joints that coincide.  The stiffness
        itself is still available from :func:`stiffness`.
    """
    K = stiffness(mechanism, ignore_links=ignore_links)
    reason = ("is singular: with every actuator locked the plate still has a free motion "
              "(a parallel singularity, rank of J below 3); there is no compliance")
    if isinstance(K, sp.MatrixBase):
        det = sp.cancel(K.det(method="berkowitz"))
        if det == 0:
            raise SingularStiffnessError("joint-space stiffness", K, reason)
        return K.adjugate().applyfunc(lambda e: sp.cancel(e / det))
    scale = np.max(np.abs(K))
    # K mixes units (N/m, N, N m/rad): judge the rank on the scaled matrix D K D
    size = mechanism.size() if scale > 0 else 1.0
    D = np.diag([size, size, 1.0])
    Ks = D @ K @ D
    if scale == 0 or np.linalg.matrix_rank(Ks, tol=1e-10 * np.max(np.abs(Ks))) < 3:
        _, Vs = np.linalg.eigh(Ks)
        v = D @ Vs[:, 0]
        raise SingularStiffnessError("joint-space stiffness", K,
                                     reason + f"; free motion {np.array2string(v / np.max(np.abs(v)), precision=4)}")
    C = np.linalg.inv(K)
    return 0.5 * (C + C.T)


def offset_statics(mechanism: Any, offsets: Any, wrench: Any = None, *,
                   ignore_links: bool = False) -> dict[str, Any]:
    """Equilibrium of the plate when the actuators hold positions that do not match.

    Each actuator is a spring of stiffness ``k_r`` whose unloaded position is
    shifted by ``offsets[r]`` (rad; a position-command mismatch).  Its torque
    is ``tau = K_q (J t - dq0)`` and the plate is in equilibrium under the
    external wrench ``w`` when ``J^T tau = w``, so::

        t = K^-1 (w + J^T K_q dq0),       tau = K_q (J t - dq0).

    With ``w = 0`` the torques ``tau`` satisfy ``J^T tau = 0``: they are
    **internal forces**, non-zero only under redundant actuation (``J`` tall);
    for ``n_a = 3`` the plate simply moves and ``tau = 0``.

    Parameters
    ----------
    mechanism : Mechanism
        Numeric.
    offsets : (n_a,) array_like
        Offsets of the actuators, rad, in the order of :func:`actuators`.
    wrench : (3,) array_like, optional
        External load on the plate at ``P`` (N, N, N*m); default 0.

    Returns
    -------
    dict
        ``twist`` (3,) plate displacement (m, m, rad), ``torques`` (n_a,)
        actuator torques (N*m, the torque each spring exerts against the
        motion), ``residual`` ``J^T tau - w`` (should be ~0),
        ``arm_wrenches`` list of (3,) wrenches at ``P`` that each arm's
        actuators balance (``J_i^T tau_i``).

    Raises
    ------
    SingularStiffnessError
        At a parallel singularity (see :func:`compliance`).
    """
    if _symbolic(mechanism):
        raise InvalidParameterError("mechanism", mechanism, "must be numeric for offset_statics")
    J = actuation_jacobian(mechanism, ignore_links=ignore_links)
    Kq = actuator_stiffness(mechanism)
    na = J.shape[0]
    dq0 = check_array("offsets", offsets, (na,))
    w = np.zeros(3) if wrench is None else check_array("wrench", wrench, (3,))
    C = compliance(mechanism, ignore_links=ignore_links)
    t = C @ (w + J.T @ Kq @ dq0)
    tau = Kq @ (J @ t - dq0)
    acts = actuators(mechanism)
    arm_w = []
    for i in range(len(mechanism.arms)):
        rows = [r for r, (a, _) in enumerate(acts) if a == i]
        arm_w.append(J[rows].T @ tau[rows] if rows else np.zeros(3))
    return dict(twist=t, torques=tau, residual=J.T @ tau - w, arm_wrenches=arm_w)
