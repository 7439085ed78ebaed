"""The description file of ``stiffkit report``: reading, validation, normalisation.

:func:`load` reads a YAML file and returns the *normalised description*: a
plain, JSON-serialisable dict in SI units with every default filled in, which
is what the report notebook receives as its parameter.  Any problem raises
:class:`DescriptionError` with one message that names the key path
(``arms[1].links[0].height``).

The format (every key, type, unit and default) is documented in the book page
"Analyse your own mechanism" (``notebooks/08-own-mechanism.ipynb``) and in
:data:`FORMAT`, which that page prints.
"""
from __future__ import annotations

import math
from typing import Any, Callable

import yaml

from .fields import (DescriptionError, _join, _num_text, _show, _typename, choice, collecting_notes,
                     integer, joint_stiffness, mapping, quantity, sequence, text, vector)

__all__ = ["DescriptionError", "load", "loads", "validate", "read_description", "KINDS", "FORMAT_VERSION",
           "FORMAT", "MAX_FILE_BYTES", "MAX_LOADS", "MAX_POSES", "MAX_ELEMENTS"]

KINDS = ("planar", "spatial", "puu3")
FORMAT_VERSION = 1
#: a description file larger than this (bytes) is refused before it is parsed
MAX_FILE_BYTES = 1_000_000
#: at most this many load cases (``loads``)
MAX_LOADS = 100
#: at most this many poses (``poses``, puu3)
MAX_POSES = 20


# ----------------------------------------------------------------------------- sections
def _planar_section(path: str, value: Any) -> dict:
    v = mapping(path, value, ("E",), ("height", "width", "A", "I"))
    E = quantity(_join(path, "E"), v["E"], "pressure", positive=True)
    rect, gen = [k for k in ("height", "width") if k in v], [k for k in ("A", "I") if k in v]
    if rect and gen:
        raise DescriptionError(_join(path, gen[0]), "give either height and width (rectangle) or A and I, not both")
    if len(rect) == 2:
        return {"E": E, "height": quantity(_join(path, "height"), v["height"], "length", positive=True),
                "width": quantity(_join(path, "width"), v["width"], "length", positive=True)}
    if len(gen) == 2:
        return {"E": E, "A": quantity(_join(path, "A"), v["A"], "area", positive=True),
                "I": quantity(_join(path, "I"), v["I"], "second_moment", positive=True)}
    missing = ({"height", "width"} - set(rect)) if rect else ({"A", "I"} - set(gen)) if gen else {"height"}
    key = sorted(missing)[0]
    raise DescriptionError(_join(path, key), "missing (a section needs E and either height and width, or A and I)")


def _spatial_section(path: str, value: Any) -> dict:
    v = mapping(path, value, ("E", "G"), ("diameter", "A", "Iy", "Iz", "J", "y_axis"))
    out = {"E": quantity(_join(path, "E"), v["E"], "pressure", positive=True),
           "G": quantity(_join(path, "G"), v["G"], "pressure", positive=True)}
    general = [k for k in ("A", "Iy", "Iz", "J") if k in v]
    if "diameter" in v:
        if general or "y_axis" in v:
            raise DescriptionError(_join(path, (general or ["y_axis"])[0]),
                                   "give either diameter (round section) or A, Iy, Iz, J, not both")
        out["diameter"] = quantity(_join(path, "diameter"), v["diameter"], "length", positive=True)
        return out
    for k in ("A", "Iy", "Iz", "J"):
        if k not in v:
            raise DescriptionError(_join(path, k), "missing (a section needs E, G and either diameter, "
                                                   "or A, Iy, Iz and J)")
        out[k] = quantity(_join(path, k), v[k], "area" if k == "A" else "second_moment", positive=True)
    if "y_axis" in v:
        y = vector(_join(path, "y_axis"), v["y_axis"], 3, "dimensionless")
        if not any(y):
            raise DescriptionError(_join(path, "y_axis"), "must not be the zero vector")
        out["y_axis"] = y
    elif not math.isclose(out["Iy"], out["Iz"], rel_tol=1e-12):
        raise DescriptionError(_join(path, "y_axis"), "missing: required when Iy != Iz (the section's "
                                                      "principal y direction, base frame)")
    return out


def _link(path: str, value: Any, sections: dict, section_fn: Callable) -> dict | None:
    if value == "rigid" or value is None:
        return None
    if isinstance(value, str):
        raise DescriptionError(path, f"must be 'rigid', a mapping 'section: NAME' or a section mapping "
                                     f"(got {_show(value)})")
    if isinstance(value, dict) and "section" in value:
        mapping(path, value, ("section",), ())
        name = value["section"]
        if not isinstance(name, str) or name not in sections:
            known = ", ".join(sections) or "none defined"
            raise DescriptionError(_join(path, "section"), f"unknown section {_show(name)} (sections: {known})")
        return dict(sections[name], name=name)
    return section_fn(path, value)


# ----------------------------------------------------------------------------- kinds
_COMMON = ("kind", "stiffkit", "name", "description")


def _loads(path: str, value: Any, dim: int) -> list[dict]:
    out = []
    if isinstance(value, list) and len(value) > MAX_LOADS:
        raise DescriptionError(path, f"{len(value)} load cases; at most {MAX_LOADS} are accepted (split the "
                                     "file into several reports)")
    for i, ld in enumerate(sequence(path, value)):
        p = _join(path, i)
        v = mapping(p, ld, (), ("name", "force", "moment"))
        if "force" not in v and "moment" not in v:
            raise DescriptionError(_join(p, "force"), "missing (a load needs a force, a moment or both)")
        name = text(_join(p, "name"), v["name"]) if "name" in v else f"load {i + 1}"
        if dim == 2:
            f = vector(_join(p, "force"), v.get("force", [0, 0]), 2, "force")
            m = [quantity(_join(p, "moment"), v.get("moment", 0), "moment")]
        else:
            f = vector(_join(p, "force"), v.get("force", [0, 0, 0]), 3, "force")
            m = vector(_join(p, "moment"), v.get("moment", [0, 0, 0]), 3, "moment")
        out.append({"name": name, "wrench": f + m})
    return out


def _header(doc: dict) -> dict:
    out = {"kind": doc["kind"], "stiffkit": FORMAT_VERSION}
    if "stiffkit" in doc:
        v = doc["stiffkit"]
        if isinstance(v, int) and not isinstance(v, bool) and v != FORMAT_VERSION:
            raise DescriptionError("stiffkit", f"format version {v} is not known: this stiffkit reads format "
                                               f"{FORMAT_VERSION}")
        out["stiffkit"] = integer("stiffkit", v, FORMAT_VERSION, FORMAT_VERSION)
    out["name"] = text("name", doc["name"]) if "name" in doc else f"{doc['kind']} mechanism"
    out["description"] = text("description", doc["description"]) if "description" in doc else ""
    return out


def _arms(doc: dict, dim: int, section_fn: Callable) -> tuple[dict, list[dict]]:
    sections = {}
    if "sections" in doc:
        sec = doc["sections"]
        if not isinstance(sec, dict):
            raise DescriptionError("sections", f"must be a mapping NAME: section, not {_typename(sec)}")
        for name, s in sec.items():
            sections[str(name)] = section_fn(_join("sections", str(name)), s)
    arms = []
    for i, arm in enumerate(sequence("arms", doc["arms"], min_length=1)):
        p = _join("arms", i)
        v = mapping(p, arm, ("points", "joints", "links"), ())
        pts = [vector(_join(_join(p, "points"), j), q, dim, "length")
               for j, q in enumerate(sequence(_join(p, "points"), v["points"], min_length=1))]
        m = len(pts)
        jts_in = sequence(_join(p, "joints"), v["joints"])
        if len(jts_in) != m:
            raise DescriptionError(_join(p, "joints"), f"must hold one joint per point: {m} points, "
                                                       f"{len(jts_in)} joints")
        lks_in = sequence(_join(p, "links"), v["links"])
        if len(lks_in) != m - 1:
            raise DescriptionError(_join(p, "links"), f"must hold one link between consecutive points: "
                                                      f"{m} points need {m - 1} links, not {len(lks_in)}")
        if dim == 2:
            jts = [joint_stiffness(_join(_join(p, "joints"), j), k, "rot_stiffness") for j, k in enumerate(jts_in)]
        else:
            jts = []
            for j, jt in enumerate(jts_in):
                q = _join(_join(p, "joints"), j)
                jv = mapping(q, jt, ("type", "axis", "stiffness"), ())
                typ = choice(_join(q, "type"), jv["type"], ("R", "P"))
                axis = vector(_join(q, "axis"), jv["axis"], 3, "dimensionless")
                if not any(axis):
                    raise DescriptionError(_join(q, "axis"), "must not be the zero vector")
                k = joint_stiffness(_join(q, "stiffness"), jv["stiffness"],
                                    "rot_stiffness" if typ == "R" else "lin_stiffness")
                jts.append({"type": typ, "axis": axis, "stiffness": k})
        lks = [_link(_join(_join(p, "links"), j), b, sections, section_fn) for j, b in enumerate(lks_in)]
        arms.append({"points": pts, "joints": jts, "links": lks})
    return sections, arms


#: the most beam elements per flexible link of the loaded case (``load.elements``)
MAX_ELEMENTS = 64


def _load(path: str, value: Any) -> dict:
    """The loaded case of a planar description: ``{wrench: [f_x, f_y, m_z], elements: n}``."""
    v = mapping(path, value, ("wrench",), ("elements",))
    w = sequence(_join(path, "wrench"), v["wrench"], 3)
    wrench = [quantity(_join(_join(path, "wrench"), i), x, kind) for i, (x, kind) in
              enumerate(zip(w, ("force", "force", "moment")))]
    if not any(wrench):
        raise DescriptionError(_join(path, "wrench"), "must not be zero (the loaded case needs a load)")
    elements = integer(_join(path, "elements"), v["elements"], 1, MAX_ELEMENTS) if "elements" in v else 8
    return {"wrench": wrench, "elements": elements}


def _puu3_load(path: str, value: Any) -> dict:
    """The loaded case of a puu3 description: ``{wrench: [f_x, f_y, f_z, m_x, m_y, m_z], pose: home | [x, y, z]}``.

    The wrench acts at the platform centre P (N, N·m), twist/wrench ordering (translation, rotation) /
    (force, moment); ``pose`` (default ``home``) is the platform position the load is applied at.
    """
    if isinstance(value, dict) and "elements" in value:
        raise DescriptionError(_join(path, "elements"), "is for planar descriptions only (the 3-PUU's loaded "
                                                        "case uses Li & Xu's joint-space springs, no beam "
                                                        "elements): remove it")
    v = mapping(path, value, ("wrench",), ("pose",))
    wp = _join(path, "wrench")
    w = v["wrench"]
    if not isinstance(w, list):
        sequence(wp, w)
    if len(w) != 6:
        raise DescriptionError(wp, f"must hold 6 entries [f_x, f_y, f_z (N), m_x, m_y, m_z (N*m)], not {len(w)} "
                                   f"({_show(w)})")
    wrench = [quantity(_join(wp, i), x, "force" if i < 3 else "moment") for i, x in enumerate(w)]
    if not any(wrench):
        raise DescriptionError(wp, "must not be zero (the loaded case needs a load)")
    pose = v.get("pose", "home")
    if pose != "home":
        if isinstance(pose, str):
            raise DescriptionError(_join(path, "pose"), f"must be home or [x, y, z] (m), not {_show(pose)}")
        pose = vector(_join(path, "pose"), pose, 3, "length")
    return {"wrench": wrench, "pose": pose}


def _no_load(doc: Any) -> None:
    if isinstance(doc, dict) and "load" in doc:
        raise DescriptionError("load", "the loaded case is for planar and puu3 descriptions (not spatial in "
                                       "this version)")


def _planar(doc: dict) -> dict:
    # ``load`` is read apart so that the keys listed in an "unknown key" message stay those of the
    # linear analysis
    mapping("", {k: v for k, v in doc.items() if k != "load"}, ("kind", "arms"),
            _COMMON[1:] + ("sections", "point", "loads"))
    out = _header(doc)
    out["sections"], out["arms"] = _arms(doc, 2, _planar_section)
    out["point"] = vector("point", doc["point"], 2, "length") if "point" in doc else list(out["arms"][0]["points"][-1])
    out["loads"] = _loads("loads", doc["loads"], 2) if "loads" in doc else []
    out["load"] = _load("load", doc["load"]) if "load" in doc else None
    return out


def _spatial(doc: dict) -> dict:
    _no_load(doc)
    mapping("", doc, ("kind", "arms"), _COMMON[1:] + ("sections", "point", "loads"))
    out = _header(doc)
    out["sections"], out["arms"] = _arms(doc, 3, _spatial_section)
    out["point"] = vector("point", doc["point"], 3, "length") if "point" in doc else list(out["arms"][0]["points"][-1])
    out["loads"] = _loads("loads", doc["loads"], 3) if "loads" in doc else []
    return out


#: PUU3 keyword -> (quantity, default in SI, constraint)
PUU3_PARAMETERS: dict[str, tuple[str, Any, str]] = {
    "a": ("length", 0.3, "positive"), "b": ("length", 0.1, "positive"), "l": ("length", 0.3, "positive"),
    "alpha": ("angle", math.radians(45), "positive"), "theta": ("angle", 0.0, ""),
    "K_alpha": ("rot_stiffness", 1.45e6, "positive"), "mu_c": ("dimensionless", 0.25, "positive"),
    "d_s": ("length", 0.020, "positive"), "lead": ("length", 0.003, "positive"),
    "E": ("pressure", 2.03e11, "positive"), "G": ("pressure", 7.85e10, "positive"),
    "A": ("area", 2.01e-4, "positive"), "I_p": ("second_moment", 3.22e-9, "positive"),
    "stroke": ("length", 0.1, "positive"), "cone": ("angle", math.radians(20), "positive"),
    "ujoint": ("choice", "normal", ""),
    # not a PUU3 parameter: the outer diameter of the round legs, for their bending stress (no default: none)
    "leg_diameter": ("length", None, "positive"),
}
#: A may exceed the area of the circle of ``leg_diameter`` by this much (rounded data, e.g. 2.01e-4 m^2)
LEG_AREA_TOLERANCE = 0.01
WORKSPACE_DEFAULTS = {"edge": 0.1, "step": 0.002, "variant": "K"}
MAP_DEFAULTS = {"z": "home", "half": 0.15, "n": 61}
VARIANTS = ("K", "homogenized", "translational", "force")


def _puu3(doc: dict) -> dict:
    # ``load`` is read apart (as for planar): an "unknown key" message lists the keys of the linear analysis
    mapping("", {k: v for k, v in doc.items() if k != "load"}, ("kind",),
            _COMMON[1:] + ("parameters", "poses", "loads", "workspace", "map"))
    out = _header(doc)
    prm = {}
    given = doc.get("parameters", {})
    if given is None:
        given = {}
    mapping("parameters", given, (), tuple(PUU3_PARAMETERS))
    for k, (q, default, cons) in PUU3_PARAMETERS.items():
        if k not in given:
            if default is not None:          # leg_diameter: absent unless given
                prm[k] = default
        elif q == "choice":
            prm[k] = choice(_join("parameters", k), given[k], ("normal", "tangential"))
        elif k == "K_alpha":
            v = joint_stiffness(_join("parameters", k), given[k], q)
            if v == "passive":
                raise DescriptionError("parameters.K_alpha", "must be > 0 or 'rigid' (a passive actuator "
                                                             "carries no load)")
            prm[k] = v
        else:
            prm[k] = quantity(_join("parameters", k), given[k], q, positive=(cons == "positive"))
    for k, hi in (("alpha", 90), ("cone", 90)):
        if not prm[k] < math.pi / 2:
            g = given.get(k, prm[k])
            if isinstance(g, (int, float)) and not isinstance(g, bool):
                raise DescriptionError(_join("parameters", k), f"must be below {hi} deg: the bare number "
                                       f"{_num_text(g)} is read as radians ({math.degrees(g):.5g} deg); "
                                       f"for degrees write '{_num_text(g)} deg'")
            raise DescriptionError(_join("parameters", k), f"must be below {hi} deg (got {_show(g)})")
    if "leg_diameter" in prm:
        d = prm["leg_diameter"]
        circle = math.pi * d ** 2 / 4
        if prm["A"] > circle * (1 + LEG_AREA_TOLERANCE):
            raise DescriptionError("parameters.leg_diameter", f"a round leg of outer diameter {d * 1e3:.4g} mm "
                                   f"has at most {circle:.4g} m^2 of section, less than A = {prm['A']:.4g} m^2")
    out["parameters"] = prm
    poses = []
    if isinstance(doc.get("poses"), list) and len(doc["poses"]) > MAX_POSES:
        raise DescriptionError("poses", f"{len(doc['poses'])} poses; at most {MAX_POSES} are accepted (the "
                                        "maps cover the workspace)")
    for i, p in enumerate(sequence("poses", doc.get("poses", ["home"]), min_length=1)):
        poses.append("home" if p == "home" else vector(_join("poses", i), p, 3, "length"))
    out["poses"] = poses
    out["loads"] = _loads("loads", doc["loads"], 3) if "loads" in doc else []
    out["load"] = _puu3_load("load", doc["load"]) if "load" in doc else None
    ws = doc.get("workspace", {})
    if ws is False:
        out["workspace"] = None
    else:
        ws = {} if ws is None or ws is True else ws
        mapping("workspace", ws, (), tuple(WORKSPACE_DEFAULTS))
        w = dict(WORKSPACE_DEFAULTS)
        for k in ("edge", "step"):
            if k in ws:
                w[k] = quantity(_join("workspace", k), ws[k], "length", positive=True)
        if "variant" in ws:
            w["variant"] = choice("workspace.variant", ws["variant"], VARIANTS)
        if w["step"] > w["edge"]:
            raise DescriptionError("workspace.step", f"must not exceed workspace.edge = {w['edge']} m "
                                                     f"(got {w['step']} m)")
        if round(w["edge"] / w["step"]) + 1 > 201:
            raise DescriptionError("workspace.step", f"gives {round(w['edge'] / w['step']) + 1} points per edge;"
                                                     " at most 201 (use a larger step)")
        out["workspace"] = w
    mp = doc.get("map", {})
    if mp is False:
        out["map"] = None
    else:
        mp = {} if mp is None or mp is True else mp
        mapping("map", mp, (), tuple(MAP_DEFAULTS))
        g = dict(MAP_DEFAULTS)
        if "z" in mp:
            g["z"] = "home" if mp["z"] == "home" else quantity("map.z", mp["z"], "length")
        if "half" in mp:
            g["half"] = quantity("map.half", mp["half"], "length", positive=True)
        if "n" in mp:
            g["n"] = integer("map.n", mp["n"], 3, 401)
        out["map"] = g
    return out


def validate(doc: Any) -> dict:
    """Validate a parsed description and return it normalised (SI, defaults filled).

    Raises
    ------
    DescriptionError
    """
    if doc is None:
        raise DescriptionError("", "the file is empty (it needs at least 'kind:')")
    if not isinstance(doc, dict):
        raise DescriptionError("", f"the file must be a mapping of keys (kind: ..., arms: ...), not "
                                   f"{_typename(doc)}")
    if "kind" not in doc:
        raise DescriptionError("kind", f"missing (required): one of {', '.join(KINDS)}")
    kind = choice("kind", doc["kind"], KINDS)
    with collecting_notes() as notes:
        out = {"planar": _planar, "spatial": _spatial, "puu3": _puu3}[kind](doc)
    out["notes"] = notes
    return out


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (a silent overwrite otherwise)."""


class _FastUniqueKeyLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """The same on libyaml's parser (ten times faster on a large file); errors are re-read by the other."""


def _construct_mapping(loader, node, deep=False):
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            mark = key_node.start_mark
            raise DescriptionError(str(key), "duplicate key", mark.line + 1, mark.column + 1)
        seen[key] = True
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_FastUniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def loads(source: str) -> dict:
    """Parse YAML text and validate it; see :func:`validate`.

    Raises
    ------
    DescriptionError
        With ``line`` and ``column`` for a YAML syntax error.

    Examples
    --------
    >>> d = loads("kind: puu3\\nparameters: {l: 320 mm}\\nworkspace: false\\nmap: false")
    >>> d["parameters"]["l"], d["poses"]
    (0.32, ['home'])
    >>> loads("kind: planar\\narms: [\\n")
    Traceback (most recent call last):
    ...
    stiffkit.report.schema.DescriptionError: line 3, column 1: YAML syntax error: expected the node content, but found '<stream end>'
    """
    size = len(source.encode("utf-8", "surrogatepass"))
    if size > MAX_FILE_BYTES:
        raise DescriptionError("", f"the description is {size / 1e6:.3g} MB; at most {MAX_FILE_BYTES / 1e6:g} MB "
                                   "is accepted")
    try:
        try:
            doc = yaml.load(source, Loader=_FastUniqueKeyLoader)
        except (yaml.YAMLError, DescriptionError):
            # the pure-Python parser words its errors better (and names the same place): read it again
            doc = yaml.load(source, Loader=_UniqueKeyLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        reason = exc.problem or exc.context or "cannot be read"
        cm = exc.context_mark
        if exc.problem and exc.context and cm is not None and mark is not None and cm.line != mark.line:
            reason += f" ({exc.context} that starts at line {cm.line + 1}, column {cm.column + 1})"
        if mark is None:
            raise DescriptionError("", f"YAML syntax error: {reason}") from None
        raise DescriptionError("", f"YAML syntax error: {reason}", mark.line + 1, mark.column + 1) from None
    except yaml.YAMLError as exc:
        raise DescriptionError("", f"YAML syntax error: {exc}") from None
    return validate(doc)


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise DescriptionError("", f"not UTF-8 text (byte 0x{data[exc.start]:02x}); save the file as UTF-8",
                               line, column) from None


def read_description(path: str | Any) -> tuple[dict, str, str]:
    """Read, size-check and validate a description file.

    Returns
    -------
    (dict, str, str)
        The normalised description, the file's text and the sha256 of its bytes.

    Raises
    ------
    DescriptionError
        File missing or unreadable, over :data:`MAX_FILE_BYTES`, not UTF-8
        (with the line of the first bad byte), or invalid.
    """
    import hashlib
    import os
    try:
        size = os.stat(path).st_size
        if size > MAX_FILE_BYTES:
            raise DescriptionError("", f"the file is {size / 1e6:.3g} MB; at most {MAX_FILE_BYTES / 1e6:g} MB "
                                       "is accepted")
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise DescriptionError("", f"file not found: {path}") from None
    except IsADirectoryError:
        raise DescriptionError("", f"{path} is a directory, not a description file") from None
    except OSError as exc:
        raise DescriptionError("", f"cannot read {path}: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise DescriptionError("", f"the file is over {MAX_FILE_BYTES / 1e6:g} MB, the limit")
    text = _decode(data)
    return loads(text), text, hashlib.sha256(data).hexdigest()


def load(path: str) -> dict:
    """Read and validate a description file (UTF-8, at most :data:`MAX_FILE_BYTES`)."""
    return read_description(path)[0]


#: One line per key: (path, type and unit, default, meaning) -- printed by the book page.
FORMAT: list[tuple[str, str, str, str]] = [
    ("(file)", "YAML, UTF-8", "-", f"at most {MAX_FILE_BYTES // 1000} kB"),
    ("kind", "planar | spatial | puu3", "required", "which analysis"),
    ("stiffkit", "integer", "1", "format version"),
    ("name", "string", "KIND mechanism", "title of the report"),
    ("description", "string", "''", "free text shown under the title"),
    ("sections", "mapping NAME: section", "{}", "planar/spatial: named link sections"),
    ("sections.NAME (planar)", "E (Pa) and height, width (m), or E, A (m^2), I (m^4)", "-",
     "Euler-Bernoulli section; height in the plane of motion"),
    ("sections.NAME (spatial)", "E, G (Pa) and diameter (m), or E, G, A (m^2), Iy, Iz, J (m^4) [, y_axis]", "-",
     "3-D beam with torsion; y_axis (base frame) needed when Iy != Iz"),
    ("arms", "list of arms", "required (planar/spatial)", "serial sub-arms, base joint first"),
    ("arms[i].points", "list of [x, y] / [x, y, z] (m)", "required", "joint positions, base frame"),
    ("arms[i].joints (planar)", "list of stiffness (N*m/rad) | passive | rigid", "required",
     "one revolute joint per point"),
    ("arms[i].joints (spatial)", "list of {type: R|P, axis: [3 numbers], stiffness: N*m/rad (R), N/m (P) | passive | rigid}",
     "required", "one joint per point"),
    ("arms[i].links", "list of rigid | {section: NAME} | section mapping", "required",
     "len(points) - 1 links, link j from points[j] to points[j+1]"),
    ("point", "[x, y] / [x, y, z] (m)", "last point of arms[0]", "plate reference point (stiffness about it)"),
    ("loads", "list of {name, force, moment}", "[]", f"load cases for the deflections (at most {MAX_LOADS})"),
    ("loads[k].force", "[fx, fy] / [fx, fy, fz] (N)", "zeros", "force at the reference point"),
    ("loads[k].moment", "mz / [mx, my, mz] (N*m)", "zeros", "moment"),
    ("load", "{wrench, elements} (planar) | {wrench, pose} (puu3)", "none", "planar, puu3: the loaded case "
     "(tangent stiffness and deformed equilibrium beside the linear result)"),
    ("load.wrench", "planar: [f_x (N), f_y (N), m_z (N*m)]; puu3: [f_x, f_y, f_z (N), m_x, m_y, m_z (N*m)]",
     "required", "dead load at the reference point (puu3: the platform centre P), not zero"),
    ("load.elements", "integer 1..64", "8", "planar: corotational beam elements per flexible link"),
    ("load.pose", "home | [x, y, z] (m)", "home", "puu3: platform position the load is applied at"),
    ("parameters", "mapping", "Li & Xu Tables 1-2", "puu3: PUU3 parameters, each optional"),
    ("parameters.a, b, l, d_s, lead, stroke", "length (m)", "0.3, 0.1, 0.3, 0.02, 0.003, 0.1", "geometry, screw, half stroke"),
    ("parameters.alpha, theta, cone", "angle (rad or '45 deg')", "45 deg, 0, 20 deg", "rail angle, twist, U-joint cone"),
    ("parameters.K_alpha", "N*m/rad | rigid", "1.45e6", "lead-screw actuator stiffness"),
    ("parameters.mu_c", "number", "0.25", "lead-screw friction coefficient"),
    ("parameters.E, G", "pressure (Pa)", "2.03e11, 7.85e10", "leg moduli"),
    ("parameters.A, I_p", "m^2, m^4", "2.01e-4, 3.22e-9", "leg area and polar moment"),
    ("parameters.ujoint", "normal | tangential", "normal", "orientation of the first U-joint axis"),
    ("parameters.leg_diameter", "length (m)", "none", "outer diameter of the round legs (a tube of area A, or a bar): "
     "their largest bending stress; without it none is computed"),
    ("poses", "list of home | [x, y, z] (m)", "[home]", f"puu3: platform positions analysed (at most {MAX_POSES})"),
    ("workspace", "false | {edge, step (m), variant}", "{edge: 0.1, step: 0.002, variant: K}",
     "puu3: usable cube centred at home for the global indices"),
    ("workspace.variant", "K | homogenized | translational | force", "K", "which matrix's eigenvalues"),
    ("map", "false | {z (m) | home, half (m), n}", "{z: home, half: 0.15, n: 61}",
     "puu3: horizontal section for the min/max stiffness maps"),
]
