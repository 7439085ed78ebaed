"""Plausibility warnings of a report: input that is valid but probably not what was meant.

Each warning names the key path and says what looks wrong; none stops the
report.  They are printed on the terminal by ``stiffkit report`` (also with
``--check``) and shown at the top of the report page.  What is checked
(thresholds in the module constants):

* a bare number (no unit) that looks written in other units -- a length of
  10 or more (1 or more for a section or screw dimension) read as metres, an
  area or second moment of 1 or more, a modulus below 1 MPa, an angle above
  2π read as radians (recorded by :mod:`.schema` while it reads the file);
* a link longer than :data:`MAX_LINK` (10 m), a section larger than its link;
* two identical arms;
* a stiffness matrix whose condition number -- in SI units, or after scaling
  K to a unit diagonal (which removes the choice of units) -- exceeds
  :data:`MAX_CONDITION` (1e10): near-singular, a direction with almost no
  stiffness or numbers sensitive to round-off;
* a predicted deflection larger than the mechanism itself (the linear
  analysis does not hold; often a unit slip);
* ``load`` block (planar, puu3): a tangent stiffness or a deformed displacement that
  differs from the linear result by more than :data:`MAX_LOAD_DIFFERENCE`
  (5 %), a load beyond the first limit point, or no loaded equilibrium found.

>>> from stiffkit.report.schema import loads
>>> from stiffkit.report.build import build
>>> d = loads("kind: planar\\narms:\\n  - points: [[0, 0], [100, 0]]\\n    joints: [rigid, rigid]\\n"
...           "    links: [{E: 200 GPa, height: 16 mm, width: 12 mm}]\\n")
>>> [w["path"] for w in check(d, build(d))]
['arms[0].points', 'arms[0].links[0]']
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["check", "MAX_LINK", "MAX_CONDITION", "MAX_LOAD_DIFFERENCE", "scaled_condition", "format_warning",
           "loaded_warnings"]

#: a link longer than this (m) is reported
MAX_LINK = 10.0
#: a condition number of K scaled to a unit diagonal above this is reported as near-singular
MAX_CONDITION = 1e10
#: a loaded result (tangent stiffness, deformed displacement) further than this from the linear one is reported
MAX_LOAD_DIFFERENCE = 0.05


def _w(path: str, message: str) -> dict:
    return {"path": path, "message": message}


def format_warning(w: dict) -> str:
    """``path: message`` (one line)."""
    return f"{w['path']}: {w['message']}" if w["path"] else w["message"]


def scaled_condition(K: Any) -> float:
    """Condition number of ``D^-1/2 K D^-1/2`` with ``D = diag(K)``: unit-free (inf when singular).

    Scaling rows and columns by the diagonal removes the units (N/m next to
    N·m/rad), so the number says how close K is to singular whatever unit of
    length is used.

    >>> scaled_condition([[1e8, 0.0], [0.0, 1.0]])
    1.0
    """
    K = np.asarray(K, float)
    d = np.abs(np.diag(K))
    if np.any(d == 0):
        return math.inf
    E = K / np.sqrt(np.outer(d, d))
    s = np.linalg.svd(E, compute_uv=False)
    return math.inf if s[-1] <= s[0] * 1e-300 else float(s[0] / s[-1])


def _length(v: float) -> str:
    if abs(v) >= 1e3:
        return f"{v / 1e3:.3g} km"
    if abs(v) >= 1:
        return f"{v:.3g} m"
    return f"{v * 1e3:.3g} mm"


def _section_size(s: dict | None) -> tuple[str, float] | None:
    """The largest dimension of a section and its name (``√A`` for a general one)."""
    if s is None:
        return None
    if "diameter" in s:
        return "diameter", s["diameter"]
    if "height" in s:
        k = "height" if s["height"] >= s["width"] else "width"
        return k, s[k]
    return "√A", math.sqrt(s["A"])


def _arms(desc: dict) -> list[dict]:
    out = []
    arms = desc["arms"]
    for i, a in enumerate(arms):
        pts = np.asarray(a["points"], float)
        for j, s in enumerate(a["links"]):
            L = float(np.linalg.norm(pts[j + 1] - pts[j]))
            if L > MAX_LINK:
                out.append(_w(f"arms[{i}].links[{j}]", f"the link is {_length(L)} long (points[{j}] to "
                                                       f"points[{j + 1}]), over {MAX_LINK:g} m"))
            size = _section_size(s)
            if size is not None and L > 0 and size[1] > L:
                out.append(_w(f"arms[{i}].links[{j}]", f"the section ({size[0]} {_length(size[1])}) is larger "
                                                       f"than the link ({_length(L)} long)"))
    seen: dict[str, int] = {}
    for i, a in enumerate(arms):
        key = repr((a["points"], a["joints"], [None if s is None else {k: v for k, v in s.items() if k != "name"}
                                               for s in a["links"]]))
        if key in seen:
            out.append(_w(f"arms[{i}]", f"identical to arms[{seen[key]}] (same points, joints and links): "
                                        "the arm is counted twice"))
        else:
            seen[key] = i
    return out


def _stiffness_checks(K: np.ndarray, C: np.ndarray | None, loads: list[dict], size: float, where: str,
                      prefix: str = "") -> list[dict]:
    out = []
    if C is not None:                        # a singular K is reported as singular, not as near-singular
        si, scaled = float(np.linalg.cond(K)), scaled_condition(K)
        if max(si, scaled) > MAX_CONDITION:
            out.append(_w(where, f"{prefix}the stiffness is near-singular: condition number of K {si:.2g} in SI "
                                 f"units ({scaled:.2g} scaled to a unit diagonal), over {MAX_CONDITION:.0e}: "
                                 "a direction with almost no stiffness, or a result sensitive to round-off"))
    if C is not None and size > 0:
        nt = 2 if K.shape[0] == 3 else 3          # the translation part of the twist
        for k, ld in enumerate(loads):
            t = C @ np.asarray(ld["wrench"], float)
            d = float(np.linalg.norm(t[:nt]))
            if d > size:
                out.append(_w(f"loads[{k}]", f"{prefix}the predicted deflection, {_length(d)}, is larger than the "
                                             f"mechanism ({_length(size)}): a linear analysis does not hold there "
                                             "(check the units)"))
    return out


def loaded_warnings(ld: dict | None) -> list[dict]:
    """The warnings of a loaded case (:func:`.analysis.loaded_case`): over 5 % from linear, limit, no solution."""
    if ld is None:
        return []
    if ld["status"] != "ok":
        return [_w("load.wrench", ld["reason"])]
    out, lim = [], 100 * MAX_LOAD_DIFFERENCE
    s = ld["stiffness_difference"]
    if s is not None and s > MAX_LOAD_DIFFERENCE:
        lam = ld["stiffness_ratios"]
        out.append(_w("load", f"the tangent stiffness under the load differs from the linear stiffness by "
                              f"{100 * s:.3g} % along some direction (K_T / K from {lam[0]:.4g} to {lam[-1]:.4g}), "
                              f"over {lim:g} %: the linear stiffness does not hold at this load"))
    d = ld["displacement_difference"]
    if d is not None and d > MAX_LOAD_DIFFERENCE:
        out.append(_w("load", f"the deformed displacement differs from the linear one by {100 * d:.3g} %, over "
                              f"{lim:g} %: the linear deflection does not hold at this load"))
    return out


def _size(points: np.ndarray) -> float:
    return float(np.max(np.ptp(points, axis=0))) if len(points) > 1 else 0.0


def check(desc: dict, model: Any) -> list[dict]:
    """The plausibility warnings of a normalised description and its model.

    Parameters
    ----------
    desc : dict
        As returned by :func:`stiffkit.report.schema.loads` (its ``notes``
        hold the bare-number warnings found while reading).
    model
        As returned by :func:`stiffkit.report.build.build`.

    Returns
    -------
    list of dict
        ``{"path": key path, "message": what looks wrong}``, in the order of the file.
    """
    from ..errors import SingularStiffnessError, StiffkitError
    out = [_w(p, m) for p, m in desc.get("notes", [])]
    if desc["kind"] in ("planar", "spatial"):
        out += _arms(desc)
        K = np.asarray(model.stiffness(), float)
        try:
            C = np.asarray(model.compliance(), float)
        except SingularStiffnessError:
            C = None
        pts = np.concatenate([np.asarray(a["points"], float) for a in desc["arms"]])
        out += _stiffness_checks(K, C, desc["loads"], _size(pts), "arms")
        if desc.get("load") is not None:
            from .analysis import loaded_case
            out += loaded_warnings(loaded_case(model, desc, limit=False))
        return out
    from .. import assembly
    from .build import puu_poses
    prm = desc["parameters"]
    for k in ("a", "b", "l", "stroke"):
        if prm[k] > MAX_LINK:
            out.append(_w(f"parameters.{k}", f"{_length(prm[k])}, over {MAX_LINK:g} m"))
    size = 2 * max(prm["a"], prm["b"]) + prm["l"]
    poses = puu_poses(model, desc)
    for i, p in enumerate(poses):
        K = np.asarray(model.stiffness(p), float)
        try:
            C = np.asarray(assembly.invert(K, "stiffness of PUU3"), float)
        except (SingularStiffnessError, StiffkitError):
            C = None
        out += _stiffness_checks(K, C, desc["loads"], size, f"poses[{i}]",
                                 prefix=f"at poses[{i}], " if len(poses) > 1 else "")
    if desc.get("load") is not None:
        out += _puu3_loaded(desc, model)
    return out


def _puu3_loaded(desc: dict, model: Any) -> list[dict]:
    """The loaded-case warnings of a puu3 description; a load pose out of reach is a DescriptionError."""
    from ..errors import SingularStiffnessError, UnreachableError
    from .analysis import loaded_case
    from .schema import DescriptionError
    pose = desc["load"]["pose"]
    p = model.home() if pose == "home" else np.asarray(pose, float)
    try:
        model.stiffness(p)
    except (UnreachableError, SingularStiffnessError) as exc:
        raise DescriptionError("load.pose", f"{np.round(p, 6).tolist()} m {exc.reason}") from None
    return loaded_warnings(loaded_case(model, desc, limit=False))
