"""Models from a normalised description (see :mod:`.schema`): the adapters to the engines.

:func:`build` turns the normalised description into a
:class:`stiffkit.planar.Mechanism`, a :class:`stiffkit.spatial.Mechanism` or a
:class:`stiffkit.puu.PUU3`.  An error of an engine (which names the parameter
*inside* an arm, e.g. ``points[1]``) is re-raised as a
:class:`~.schema.DescriptionError` with the full key path
(``arms[0].points[1]``).
"""
from __future__ import annotations

import math
import re
from typing import Any

import numpy as np

from ..errors import InvalidParameterError, SingularStiffnessError, StiffkitError, UnreachableError
from .schema import DescriptionError

__all__ = ["build", "planar_beam", "spatial_beam", "puu_poses", "check_model"]


def _stiffness(k: Any) -> float:
    return {"passive": 0.0, "rigid": math.inf}.get(k, k) if isinstance(k, str) else float(k)


def planar_beam(s: dict | None):
    """A :class:`stiffkit.planar.Beam` from a normalised planar section (``None``: rigid)."""
    from ..planar import Beam
    if s is None:
        return None
    if "height" in s:
        return Beam.rectangular(s["E"], s["height"], s["width"])
    return Beam(s["E"], s["A"], s["I"])


def spatial_beam(s: dict | None):
    """A :class:`stiffkit.spatial.Beam` from a normalised spatial section (``None``: rigid)."""
    from ..spatial import Beam
    if s is None:
        return None
    if "diameter" in s:
        return Beam.circular(s["E"], s["G"], s["diameter"])
    return Beam(s["E"], s["G"], s["A"], s["Iy"], s["Iz"], s["J"], y_axis=s.get("y_axis"))


def _prefixed(exc: InvalidParameterError, prefix: str, links: list) -> DescriptionError:
    name = exc.name
    # an engine names points[j] / joints[j] / links[j] / links[j].y_axis inside the arm
    m = re.match(r"^(points|joints|links)\[(\d+)\](.*)$", name)
    if m and m.group(1) == "links" and links[int(m.group(2))] is not None \
            and "name" in links[int(m.group(2))] and m.group(3):
        return DescriptionError(f"sections.{links[int(m.group(2))]['name']}{m.group(3)}", exc.reason)
    path = f"{prefix}.{name}" if not name.startswith("[") else prefix + name
    return DescriptionError(path, exc.reason)


def _planar(desc: dict):
    from ..planar import Arm, Mechanism
    arms = []
    for i, a in enumerate(desc["arms"]):
        try:
            arms.append(Arm([tuple(p) for p in a["points"]], [_stiffness(k) for k in a["joints"]],
                            [planar_beam(s) for s in a["links"]]))
        except InvalidParameterError as exc:
            raise _prefixed(exc, f"arms[{i}]", a["links"]) from None
    return Mechanism(arms, tuple(desc["point"]))


def _spatial(desc: dict):
    from ..spatial import Arm, Joint, Mechanism
    arms = []
    for i, a in enumerate(desc["arms"]):
        joints = [Joint(j["type"], j["axis"], _stiffness(j["stiffness"])) for j in a["joints"]]
        try:
            arms.append(Arm([np.asarray(p, float) for p in a["points"]], joints,
                            [spatial_beam(s) for s in a["links"]]))
        except InvalidParameterError as exc:
            raise _prefixed(exc, f"arms[{i}]", a["links"]) from None
    return Mechanism(arms, np.asarray(desc["point"], float))


def _puu3(desc: dict):
    from ..puu import PUU3
    prm = dict(desc["parameters"])
    prm["K_alpha"] = _stiffness(prm["K_alpha"])
    ujoint = prm.pop("ujoint")
    prm.pop("leg_diameter", None)        # the legs' outer fibre, for the report's stresses only
    try:
        return PUU3(**prm, ujoint=ujoint)
    except InvalidParameterError as exc:
        raise DescriptionError(f"parameters.{exc.name}", exc.reason) from None


def build(desc: dict):
    """The model of a normalised description.

    Raises
    ------
    DescriptionError
        When an engine refuses the input (coincident points, a beam's y axis
        along its link, a leg too short for the home pose, ...).
    """
    return {"planar": _planar, "spatial": _spatial, "puu3": _puu3}[desc["kind"]](desc)


def puu_poses(model, desc: dict) -> np.ndarray:
    """The poses of a puu3 description as an (n, 3) array (``home`` resolved)."""
    return np.array([model.home() if p == "home" else np.asarray(p, float) for p in desc["poses"]])


def check_model(desc: dict):
    """Build the model and evaluate it once, so that bad input fails before the report runs.

    Returns the model.  A pose out of reach, a singular pose or a mechanism
    whose stiffness cannot be computed raises :class:`DescriptionError` naming
    the key (``poses[1]``, ``arms``).
    """
    model = build(desc)
    if desc["kind"] == "puu3":
        for i, p in enumerate(puu_poses(model, desc)):
            try:
                model.stiffness(p)
            except (UnreachableError, SingularStiffnessError) as exc:
                raise DescriptionError(f"poses[{i}]", f"{np.round(p, 6).tolist()} m {exc.reason}") from None
        if desc["map"] is not None and desc["map"]["z"] != "home":
            z = desc["map"]["z"]
            if not np.isfinite(z):
                raise DescriptionError("map.z", "must be finite")
        return model
    try:
        K = np.asarray(model.stiffness(), float)
    except SingularStiffnessError as exc:
        raise DescriptionError("arms", f"the stiffness cannot be computed: {exc.reason}") from None
    except StiffkitError as exc:
        raise DescriptionError("arms", str(exc)) from None
    if not np.isfinite(K).all():
        raise DescriptionError("arms", "the stiffness is not finite")
    return model
