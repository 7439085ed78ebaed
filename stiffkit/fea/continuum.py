"""2-D plane-stress continuum model of the rectangular links of a planar mechanism.

The model is an independent check of the beam-theory procedure of Nagai & Liu
(§IV): instead of Euler-Bernoulli beams along the link centre lines, each link
is the real rectangle of material (section *height* in the plane of motion,
section *width* as the plane-stress thickness), meshed with biquadratic
(9-node Lagrange, ``skfem.ElementQuad2``) quadrilaterals.

Modelling choices (all of them are parameters or documented here):

* **Geometry.**  Link ``j`` of an arm is the rectangle of height ``h`` around
  the segment ``points[j] -> points[j+1]``.  Each rectangle is extended by
  ``h/2`` beyond every joint except the base, so that the corner where two
  links meet is filled with solid material (the "junction block").  The
  mesh is the union of the rectangles.
* **Joints.**  A continuum has no joint springs: every joint is welded, as in
  the paper's FEA, which compares the total *link* compliance with all joints
  rigid.  A mechanism with a non-rigid joint is refused unless
  ``weld_joints=True`` is passed (then the joints are welded and the result is
  to be compared with the procedure for the same mechanism with all joints
  rigid).
* **Bases.**  The end face of the first link of each arm (the segment of
  length ``h`` through ``points[0]``, normal to the link) is clamped.
* **Load.**  The load at P is applied through a rigid region: every degree of
  freedom in the square of half-size ``rigid_halfsize`` around the end point of
  each arm (default: a quarter of the height of the last link, i.e. a bonded
  pin of diameter ``h/2``) is tied *exactly* to the three rigid-body motions
  ``(u_x, u_y, theta)`` of P (master-slave elimination, no penalty).  With a
  top plate (``Mechanism.point`` away from the arm ends) all these regions
  belong to the one rigid plate.
* **Measurement.**  ``compliance`` is read from the master degrees of freedom
  (the rigid region's own motion, equivalent to a Lagrange multiplier
  formulation).  ``compliance_boundary`` measures the rotation the paper's way,
  "by computing the deformation of boundary points": a least-squares rigid
  rotation fitted to the boundary vertices of the junction block(s) at the arm
  end(s) (translations still from P).  Like the paper's FEA tables, that
  matrix need not be symmetric.

The mesher is a structured tensor grid cut to the union of rectangles, so the
links must be parallel or perpendicular to one another (any common angle).

References: Nagai & Liu, §IV; Przemieniecki (1968) for the beam side.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from ..checks import check_positive, check_real
from ..errors import InvalidParameterError

__all__ = [
    "LinkRect",
    "ContinuumResult",
    "link_rectangles",
    "continuum_mesh",
    "continuum_compliance",
    "solve_continuum",
]

_TOL = 1e-9  # relative geometric tolerance (times the model size)


@dataclass(frozen=True)
class LinkRect:
    """One link as a rectangle of material.

    Attributes
    ----------
    name : str
        ``"arms[i].links[j]"``.
    start, end : ndarray, shape (2,)
        End points of the centre line, m (``start`` is nearer the base).
    height : float
        Section height in the plane of motion, m.
    width : float
        Section width (plane-stress thickness), m.
    E : float
        Young's modulus, Pa.
    at_base : bool
        True for the first link of an arm (its start face is clamped).
    """

    name: str
    start: np.ndarray
    end: np.ndarray
    height: float
    width: float
    E: float
    at_base: bool

    @property
    def direction(self) -> np.ndarray:
        d = self.end - self.start
        return d / np.linalg.norm(d)

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.end - self.start))


def _is_rigid_joint(k: Any) -> bool:
    try:
        return math.isinf(float(k)) and float(k) > 0
    except (TypeError, ValueError):
        return False


def _numeric(name: str, value: Any) -> float:
    x = check_positive(name, value)
    try:
        return float(x)
    except TypeError:
        raise InvalidParameterError(name, value, "must be a number: the continuum model "
                                    "is numeric") from None


def link_rectangles(mechanism: Any, *, weld_joints: bool = False
                    ) -> tuple[list[LinkRect], np.ndarray, list[np.ndarray]]:
    """The links of a planar ``Mechanism`` as rectangles of material.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Every link must be a ``Beam.rectangular`` (``height`` and ``width``
        known).  A rigid link (``None``) or a beam given only by ``A`` and
        ``I`` has no rectangle and raises.
    weld_joints : bool
        Accept joints that are not rigid and weld them (the continuum has no
        joint springs).  If False, any finite joint stiffness raises.

    Returns
    -------
    rects : list of LinkRect
    point : ndarray, shape (2,)
        The reference point P, m.
    ends : list of ndarray, shape (2,)
        The last point of each arm (where the rigid region is placed), m.

    Raises
    ------
    InvalidParameterError
        Naming the link (``arms[i].links[j]``) or joint at fault.
    """
    rects: list[LinkRect] = []
    ends: list[np.ndarray] = []
    arms = list(getattr(mechanism, "arms"))
    for i, arm in enumerate(arms):
        try:
            pts = np.asarray(arm.points, dtype=float)
        except (TypeError, ValueError):
            raise InvalidParameterError(f"arms[{i}].points", arm.points,
                                        "must be numbers: the continuum model is numeric") from None
        if len(arm.links) == 0:
            raise InvalidParameterError(f"arms[{i}].links", arm.links,
                                        "an arm without links has no continuum model")
        for j, k in enumerate(arm.joints):
            if not weld_joints and not _is_rigid_joint(k):
                raise InvalidParameterError(
                    f"arms[{i}].joints[{j}]", k,
                    "the continuum model has no joint springs: every joint must be rigid "
                    "(math.inf); pass weld_joints=True to weld them and compare the link "
                    "compliance with all joints rigid (Nagai & Liu §IV)")
        for j, link in enumerate(arm.links):
            name = f"arms[{i}].links[{j}]"
            if link is None:
                raise InvalidParameterError(
                    name, link, "a rigid link has no section, so the mechanism has no "
                    "continuum model; give it a Beam.rectangular(E, height, width)")
            h = getattr(link, "height", None)
            b = getattr(link, "width", None)
            if h is None or b is None:
                raise InvalidParameterError(
                    name, link, "the continuum model needs the rectangular section "
                    "(Beam.rectangular(E, height, width)); this link has no height/width")
            h, b, E = (_numeric(f"{name}.{attr}", v)
                       for attr, v in (("height", h), ("width", b), ("E", link.E)))
            a, c = pts[j], pts[j + 1]
            if np.linalg.norm(c - a) == 0:
                raise InvalidParameterError(name, (tuple(a), tuple(c)), "has zero length")
            rects.append(LinkRect(name, a.copy(), c.copy(), h, b, E, j == 0))
        ends.append(pts[-1].copy())
    point = getattr(mechanism, "point", None)
    if point is None:
        point = ends[0]
    return rects, np.asarray(point, dtype=float), ends


def _common_angle(rects: Sequence[LinkRect]) -> float:
    """The angle alpha such that every link is at alpha + n*pi/2, or raise."""
    alpha = None
    for r in rects:
        d = r.direction
        ang = math.atan2(d[1], d[0]) % (math.pi / 2)
        if alpha is None:
            alpha = ang
            continue
        diff = (ang - alpha + math.pi / 4) % (math.pi / 2) - math.pi / 4
        if abs(diff) > 1e-9:
            raise InvalidParameterError(
                r.name, f"direction {math.degrees(math.atan2(d[1], d[0])):.6g} deg",
                "the structured continuum mesher needs every link parallel or "
                "perpendicular to the others")
    return float(alpha or 0.0)


def _rot(alpha: float) -> np.ndarray:
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[c, -s], [s, c]])


@dataclass
class ContinuumResult:
    """Result of :func:`solve_continuum`.

    Attributes
    ----------
    compliance : ndarray, shape (3, 3)
        Column j is the motion (u_x, u_y, theta) of the rigid region at P under
        the unit load j in (f_x, f_y, m_z), base axes; m/N, 1/N, rad/(N m).
    compliance_boundary : ndarray, shape (3, 3)
        Same translations, rotation row from a least-squares rigid fit to the
        boundary vertices of the junction block(s) (the paper's "boundary
        points").
    mesh : skfem.MeshQuad
        The mesh in base coordinates.
    basis : skfem.Basis
        Vector Q2 basis on ``mesh``.
    displacements : ndarray, shape (ndofs, 3)
        Nodal solution for each unit load, m.
    ndofs : int
        Unknowns before elimination of the constraints.
    n_elements : int
    seconds : float
        Wall time of meshing, assembly and solve.
    params : dict
        ``n_thick``, ``aspect``, ``nu``, ``rigid_halfsize`` (per arm end, m),
        ``boundary_points`` (mesh vertex indices used for the boundary-point
        rotation), ``rigid_dofs`` and ``clamped_dofs`` (dof indices of the
        basis), ``point`` (P, m).
    """

    compliance: np.ndarray
    compliance_boundary: np.ndarray
    mesh: Any
    basis: Any
    displacements: np.ndarray
    ndofs: int
    n_elements: int
    seconds: float
    params: dict = field(default_factory=dict)


def _grid_coords(spans: list[tuple[float, float, float]], extra: Sequence[float],
                 tol: float) -> np.ndarray:
    """Grid coordinates: breakpoints from spans/extra, each interval subdivided.

    spans: (lo, hi, spacing) — an interval covered by some rectangle with the
    element size wanted there.
    """
    cuts = sorted({c for lo, hi, _ in spans for c in (lo, hi)} | set(extra))
    merged: list[float] = []
    for c in cuts:
        if not merged or c - merged[-1] > tol:
            merged.append(c)
    out = [merged[0]]
    for a, b in zip(merged[:-1], merged[1:]):
        mid = 0.5 * (a + b)
        sizes = [s for lo, hi, s in spans if lo - tol <= mid <= hi + tol]
        size = min(sizes) if sizes else (b - a)
        n = max(1, int(math.ceil((b - a) / size - 1e-9)))
        out.extend(np.linspace(a, b, n + 1)[1:].tolist())
    return np.array(out)


def continuum_mesh(rects: Sequence[LinkRect], point: np.ndarray, ends: Sequence[np.ndarray],
                   *, n_thick: int = 4, aspect: float = 2.0,
                   rigid_halfsize: float | None = None):
    """Structured quadrilateral mesh of the union of the link rectangles.

    Parameters
    ----------
    rects : list of LinkRect
    point, ends : see :func:`link_rectangles`
    n_thick : int
        Elements across the height of each link (the refinement parameter).
    aspect : float
        Largest element length along a link, in units of the size across it.
    rigid_halfsize : float, optional
        Half-size of the rigid square at each arm end; the grid gets lines on
        its edges.

    Returns
    -------
    mesh : skfem.MeshQuad (base coordinates)
    info : dict
        ``alpha`` (common angle), per-element ``E`` and ``width`` arrays,
        the local (rotated) frame data used by the solver.
    """
    from skfem import MeshQuad

    if int(n_thick) != n_thick or n_thick < 1:
        raise InvalidParameterError("n_thick", n_thick, "must be an integer >= 1")
    aspect = float(check_positive("aspect", aspect))
    alpha = _common_angle(rects)
    R = _rot(alpha)
    loc = lambda x: R.T @ np.asarray(x, float)  # noqa: E731  base -> local frame

    boxes = []  # local axis-aligned rectangles: (x0, x1, y0, y1, h, horizontal)
    for r in rects:
        a, c = loc(r.start), loc(r.end)
        d = (c - a) / np.linalg.norm(c - a)
        ext0 = 0.0 if r.at_base else r.height / 2
        a2, c2 = a - ext0 * d, c + r.height / 2 * d
        horizontal = abs(d[0]) > 0.5
        if horizontal:
            x0, x1 = sorted((a2[0], c2[0]))
            y0, y1 = a[1] - r.height / 2, a[1] + r.height / 2
        else:
            y0, y1 = sorted((a2[1], c2[1]))
            x0, x1 = a[0] - r.height / 2, a[0] + r.height / 2
        boxes.append((x0, x1, y0, y1, r.height, horizontal))
    size = max(max(b[1] for b in boxes) - min(b[0] for b in boxes),
               max(b[3] for b in boxes) - min(b[2] for b in boxes))
    tol = _TOL * size

    end_loc = [loc(e) for e in ends]
    h_end = _end_heights(rects, ends)
    if rigid_halfsize is None:
        halfs = [h / 4 for h in h_end]
    else:
        hs = float(check_positive("rigid_halfsize", rigid_halfsize))
        halfs = [hs] * len(end_loc)
    xs_extra, ys_extra = [], []
    for e, hr, he in zip(end_loc, halfs, h_end):
        for s in (hr, he / 2):
            xs_extra += [e[0] - s, e[0] + s]
            ys_extra += [e[1] - s, e[1] + s]
    xspans, yspans = [], []
    for x0, x1, y0, y1, h, horizontal in boxes:
        across = h / n_thick
        along = aspect * across
        xspans.append((x0, x1, along if horizontal else across))
        yspans.append((y0, y1, across if horizontal else along))
    # The rigid square and its block get the fine size in both directions.
    for e, he in zip(end_loc, h_end):
        xspans.append((e[0] - he / 2, e[0] + he / 2, he / n_thick))
        yspans.append((e[1] - he / 2, e[1] + he / 2, he / n_thick))
    xs = _grid_coords(xspans, xs_extra, tol)
    ys = _grid_coords(yspans, ys_extra, tol)

    cx = 0.5 * (xs[:-1] + xs[1:])
    cy = 0.5 * (ys[:-1] + ys[1:])
    CX, CY = np.meshgrid(cx, cy, indexing="ij")
    owner = np.full(CX.shape, -1)
    best_w = np.full(CX.shape, -np.inf)
    for k, (x0, x1, y0, y1, _, _) in enumerate(boxes):
        inside = (CX > x0) & (CX < x1) & (CY > y0) & (CY < y1)
        better = inside & (rects[k].width > best_w)
        owner[better] = k
        best_w[better] = rects[k].width
    I, J = np.nonzero(owner >= 0)
    nx = len(xs)
    vid = lambda i, j: i + nx * j  # noqa: E731
    t_all = np.vstack([vid(I, J), vid(I + 1, J), vid(I + 1, J + 1), vid(I, J + 1)])
    used, t = np.unique(t_all, return_inverse=True)
    t = t.reshape(4, -1)
    XL = np.vstack([xs[used % nx], ys[used // nx]])
    p = R @ XL
    mesh = MeshQuad(p, t)
    own = owner[I, J]
    info = dict(
        alpha=alpha, R=R, boxes=boxes, tol=tol, halfs=halfs, h_end=h_end,
        end_loc=end_loc, point_loc=loc(point), owner=own,
        E=np.array([rects[k].E for k in own]), width=np.array([rects[k].width for k in own]),
        n_thick=int(n_thick), aspect=aspect,
    )
    return mesh, info


def _end_heights(rects: Sequence[LinkRect], ends: Sequence[np.ndarray]) -> list[float]:
    out = []
    for e in ends:
        hs = [r.height for r in rects if np.allclose(r.end, e) or np.allclose(r.start, e)]
        out.append(max(hs) if hs else min(r.height for r in rects))
    return out


def solve_continuum(mechanism: Any, *, n_thick: int = 4, aspect: float = 2.0,
                    nu: float = 0.3, rigid_halfsize: float | None = None,
                    weld_joints: bool = False) -> ContinuumResult:
    """Plane-stress Q2 model of the links of ``mechanism``; compliance at P.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
        Rectangular links only (see :func:`link_rectangles`).
    n_thick : int
        Elements across each link height (refinement parameter).
    aspect : float
        Largest element length along a link / element size across it.
    nu : float
        Poisson's ratio (the paper does not state it; 0.3 for steel).
    rigid_halfsize : float, optional
        Half-size of the rigid square around each arm end, m.  Default: a
        quarter of the height of the link(s) ending there.
    weld_joints : bool
        Weld non-rigid joints instead of refusing them.

    Returns
    -------
    ContinuumResult

    Examples
    --------
    See ``notebooks/03-finite-elements.ipynb``.
    """
    from skfem import Basis, ElementQuad2, ElementVector, asm
    from skfem.models.elasticity import linear_elasticity

    t0 = time.perf_counter()
    nu = float(check_real("nu", nu))
    if not -1.0 < nu < 0.5:
        raise InvalidParameterError("nu", nu, "must lie in (-1, 0.5)")
    rects, point, ends = link_rectangles(mechanism, weld_joints=weld_joints)
    mesh, info = continuum_mesh(rects, point, ends, n_thick=n_thick, aspect=aspect,
                                rigid_halfsize=rigid_halfsize)
    e = ElementVector(ElementQuad2())
    basis = Basis(mesh, e, intorder=4)

    # Plane stress: lambda* = E nu / (1 - nu^2), mu = E / (2 (1 + nu)); times thickness.
    K = None
    groups = {}
    for idx, (E, b) in enumerate(zip(info["E"], info["width"])):
        groups.setdefault((E, b), []).append(idx)
    for (E, b), els in groups.items():
        lam = E * nu / (1 - nu ** 2)
        mu = E / (2 * (1 + nu))
        bg = Basis(mesh, e, intorder=4, elements=np.array(els))
        Kg = b * asm(linear_elasticity(lam, mu), bg)
        K = Kg if K is None else K + Kg
    K = K.tocsr()
    N = K.shape[0]

    R, tol = info["R"], info["tol"]
    X = R.T @ basis.doflocs  # local coordinates of every dof
    ix, iy = basis.split_indices()
    comp = np.empty(N, dtype=int)
    comp[ix], comp[iy] = 0, 1

    # Clamped dofs: the start face of each base link.
    clamped = np.zeros(N, dtype=bool)
    for r in rects:
        if not r.at_base:
            continue
        a = R.T @ r.start
        d = R.T @ r.direction
        n = np.array([-d[1], d[0]])
        rel = X - a[:, None]
        on = (np.abs(d @ rel) <= tol) & (np.abs(n @ rel) <= r.height / 2 + tol)
        clamped |= on
    # Rigid dofs: squares around the arm ends, tied to P.
    rigid = np.zeros(N, dtype=bool)
    for el, hr in zip(info["end_loc"], info["halfs"]):
        rel = X - el[:, None]
        rigid |= np.max(np.abs(rel), axis=0) <= hr + tol
    if (rigid & clamped).any():
        raise InvalidParameterError("rigid_halfsize", rigid_halfsize,
                                    "the rigid region reaches a clamped base")
    if not clamped.any():
        raise InvalidParameterError("mechanism", mechanism, "no clamped base found")

    free = np.nonzero(~(rigid | clamped))[0]
    slave = np.nonzero(rigid)[0]
    nf = len(free)
    # u_slave = G q, q = (u_Px, u_Py, theta) in BASE axes; positions in base axes.
    Pb = point
    XB = basis.doflocs[:, slave] - Pb[:, None]
    cs = comp[slave]
    rows = np.concatenate([free, slave, slave])
    cols = np.concatenate([np.arange(nf), nf + cs, np.full(len(slave), nf + 2)])
    vals = np.concatenate([np.ones(nf), np.ones(len(slave)),
                           np.where(cs == 0, -XB[1], XB[0])])
    T = sps.csr_matrix((vals, (rows, cols)), shape=(N, nf + 3))
    Kr = (T.T @ K @ T).tocsc()
    F = np.zeros((nf + 3, 3))
    F[nf:, :] = np.eye(3)
    lu = spla.splu(Kr)
    sol = lu.solve(F)
    U = T @ sol
    C = sol[nf:, :].copy()

    # The paper's way: rotation from boundary points of the junction block(s).
    bnodes = mesh.boundary_nodes()
    vx = basis.nodal_dofs[0]
    vy = basis.nodal_dofs[1]
    XLv = R.T @ mesh.p
    sel = np.zeros(mesh.p.shape[1], dtype=bool)
    for el, he in zip(info["end_loc"], info["h_end"]):
        sel |= np.max(np.abs(XLv - el[:, None]), axis=0) <= he / 2 + tol
    pts = np.intersect1d(bnodes, np.nonzero(sel)[0])
    Cb = C.copy()
    if len(pts) >= 2:
        xy = mesh.p[:, pts]
        d = xy - xy.mean(axis=1, keepdims=True)
        ux, uy = U[vx[pts], :], U[vy[pts], :]
        ux = ux - ux.mean(axis=0)
        uy = uy - uy.mean(axis=0)
        # least-squares rotation: theta = sum(d x u) / sum |d|^2
        Cb[2, :] = (d[0] @ uy - d[1] @ ux) / np.sum(d ** 2)
    return ContinuumResult(
        compliance=C, compliance_boundary=Cb, mesh=mesh, basis=basis, displacements=U,
        ndofs=N, n_elements=mesh.t.shape[1], seconds=time.perf_counter() - t0,
        params=dict(n_thick=int(n_thick), aspect=float(aspect), nu=nu,
                    rigid_halfsize=info["halfs"], boundary_points=pts,
                    rigid_dofs=slave, clamped_dofs=np.nonzero(clamped)[0], point=point.copy()),
    )


def continuum_compliance(mechanism: Any, **kwargs: Any) -> np.ndarray:
    """Compliance matrix (3, 3) at P of the plane-stress model (rigid-region DOFs).

    Shortcut for ``solve_continuum(mechanism, **kwargs).compliance``.
    """
    return solve_continuum(mechanism, **kwargs).compliance
