"""The values of a description file, one at a time: each checker names the key path in its message.

:func:`quantity` (a number with a unit, read into SI), :func:`mapping` (the
keys of one block, required and optional, with "did you mean" and
look-alike letters spelled out), :func:`sequence`, :func:`vector`,
:func:`text`, :func:`choice`, :func:`integer`, :func:`joint_stiffness`; each
returns the normalised value or raises :class:`DescriptionError` with the
key path (``arms[1].links[0].height``).  A bare number that looks written in
other units (``100`` for a length) is noted while :func:`collecting_notes`
runs.  :mod:`.schema` builds the format of the description from these (and
re-exports :class:`DescriptionError`).
"""
from __future__ import annotations

import math
import re
from contextlib import contextmanager
from typing import Any

from .units import DIMENSIONS, UnitError, parse_quantity

__all__ = ["DescriptionError", "quantity", "mapping", "sequence", "vector", "text", "choice", "integer",
           "joint_stiffness", "collecting_notes"]


class DescriptionError(ValueError):
    """A description file that cannot be analysed; ``str()`` is the one-line message.

    Attributes
    ----------
    path : str
        Key path at fault (``""`` for the whole file), e.g. ``arms[1].links[0].height``.
    reason : str
        What is wrong.
    line, column : int or None
        1-based position for YAML syntax errors.
    """

    def __init__(self, path: str, reason: str, line: int | None = None, column: int | None = None):
        self.path, self.reason, self.line, self.column = path, reason, line, column
        where = f"line {line}, column {column}: " if line is not None else ""
        key = f"{path}: " if path else ""
        super().__init__(f"{where}{key}{reason}")


# the error of the description file, as it has always been named (and documented, and pickled)
DescriptionError.__module__ = "stiffkit.report.schema"


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _join(path: str, key: Any) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


# ----------------------------------------------------------------------------- primitives
_TYPE_WORD = {"length": "a length", "area": "an area", "second_moment": "a second moment of area",
              "pressure": "a pressure", "force": "a force", "moment": "a moment", "angle": "an angle",
              "dimensionless": "a number", "rot_stiffness": "a stiffness", "lin_stiffness": "a stiffness"}


#: while :func:`collecting_notes` runs: group key path -> (size, message) of the bare numbers that look
#: mis-scaled
_NOTES: dict | None = None
#: lengths that are cross-section or screw dimensions: a bare number of 1 (m) or more looks like mm
_SMALL_LENGTHS = ("height", "width", "diameter", "d_s", "lead")


def _num_text(x: float) -> str:
    return f"{x:.6g}"


def _note_bare(path: str, value: Any, kind: str) -> None:
    """Record a plausibility note for a bare number (no unit) that looks written in other units."""
    if _NOTES is None or isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return
    x, v = abs(float(value)), _num_text(float(value))
    group = re.sub(r"(\[\d+\])+$", "", path)
    leaf = group.rsplit(".", 1)[-1]
    msg = None
    if kind == "length" and x >= (1.0 if leaf in _SMALL_LENGTHS else 10.0):
        msg = f"the bare number {v} is read as {v} m; if you meant millimetres, write '{v} mm'"
    elif kind == "area" and x >= 1.0:
        msg = f"the bare number {v} is read as {v} m^2; if you meant mm^2, write '{v} mm^2'"
    elif kind == "second_moment" and x >= 1.0:
        msg = f"the bare number {v} is read as {v} m^4; if you meant mm^4, write '{v} mm^4'"
    elif kind == "pressure" and 0 < x < 1e6:
        msg = f"the bare number {v} is read as {v} Pa; for a modulus write '{v} GPa' or '{v} MPa'"
    elif kind == "angle" and x > 2 * math.pi:
        msg = (f"the bare number {v} is read as {v} rad ({math.degrees(x):.5g} deg); "
               f"for degrees write '{v} deg'")
    if msg is not None and (group not in _NOTES or x > _NOTES[group][0]):
        _NOTES[group] = (x, msg)


def quantity(path: str, value: Any, kind: str, *, positive: bool = False,
             nonnegative: bool = False) -> float:
    """One number in SI from a number or a ``"<number> <unit>"`` string."""
    _note_bare(path, value, kind)
    si = DIMENSIONS[kind][1]
    try:
        x = parse_quantity(value, kind)
    except TypeError:
        raise DescriptionError(path, f"must be {_TYPE_WORD[kind]} (a number in {si} or a string such as "
                                     f"'{_EXAMPLE[kind]}'), not {_typename(value)} {_show(value)}") from None
    except UnitError as exc:
        raise DescriptionError(path, f"{exc} (got {_show(value)})") from None
    if math.isnan(x) or math.isinf(x):
        raise DescriptionError(path, f"must be finite (got {_show(value)})")
    if positive and not x > 0:
        raise DescriptionError(path, f"must be > 0 (got {_show(value)})")
    if nonnegative and x < 0:
        raise DescriptionError(path, f"must be >= 0 (got {_show(value)})")
    return x


_EXAMPLE = {"length": "16 mm", "area": "2.01e-4 m^2", "second_moment": "3.22e-9 m^4", "pressure": "200 GPa",
            "force": "10 N", "moment": "2 N*m", "angle": "45 deg", "dimensionless": "0.25",
            "rot_stiffness": "1e4 N*m/rad", "lin_stiffness": "1e6 N/m"}


def _typename(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "the string", bool: "the boolean",
            type(None): "an empty value"}.get(type(value), f"a {type(value).__name__}")


def mapping(path: str, value: Any, required: tuple[str, ...], optional: tuple[str, ...]) -> dict:
    """Check that ``value`` is a mapping with exactly the allowed keys."""
    if not isinstance(value, dict):
        raise DescriptionError(path or "(file)", f"must be a mapping (key: value lines), not "
                                                 f"{_typename(value)} {_show(value)}")
    allowed = required + optional
    for k in value:
        if not isinstance(k, str):
            raise DescriptionError(_join(path, str(k)), "keys must be strings")
        if k not in allowed:
            hint = _close(k, allowed)
            raise DescriptionError(_join(path, k), f"unknown key{_code_points(k)}{hint}; allowed here: "
                                                   f"{', '.join(allowed)}")
    for k in required:
        if k not in value:
            raise DescriptionError(_join(path, k), "missing (required)")
    return value


#: letters that look like Latin ones (Cyrillic, Greek): a key typed with them is not the key it looks like
_CONFUSABLE = str.maketrans("АВЕКМНОРСТХаеорсухІіЈјΑΒΕΖΗΙΚΜΝΟΡΤΥΧοντ",
                            "ABEKMHOPCTXaeopcyxIiJjABEZHIKMNOPTYXovt")


def _code_points(key: str) -> str:
    """`` (contains U+0415 CYRILLIC CAPITAL LETTER IE)`` for a key with non-ASCII letters, else ``""``."""
    import unicodedata
    odd = [c for c in dict.fromkeys(key) if ord(c) > 127]
    if not odd:
        return ""
    names = ", ".join(f"U+{ord(c):04X} {unicodedata.name(c, 'unnamed')}" for c in odd)
    return f" (contains {names})"


def _close(key: str, allowed: tuple[str, ...]) -> str:
    import difflib
    latin = key.translate(_CONFUSABLE)
    if latin != key and latin in allowed:
        return f" (did you mean '{latin}', typed with Latin letters?)"
    near = difflib.get_close_matches(latin, allowed, n=1)
    return f" (did you mean '{near[0]}'?)" if near else ""


def sequence(path: str, value: Any, length: int | None = None, *, min_length: int = 0) -> list:
    """``value`` as a list, of exactly ``length`` entries (if given) and at least ``min_length``.

    >>> sequence("points", [1, 2], 3)
    Traceback (most recent call last):
    ...
    stiffkit.report.schema.DescriptionError: points: must hold 3 entries, not 2 ([1, 2])
    """
    if not isinstance(value, list):
        raise DescriptionError(path, f"must be a list, not {_typename(value)} {_show(value)}")
    if length is not None and len(value) != length:
        raise DescriptionError(path, f"must hold {length} entries, not {len(value)} ({_show(value)})")
    if len(value) < min_length:
        raise DescriptionError(path, f"must hold at least {min_length} entr{'y' if min_length == 1 else 'ies'}")
    return value


def vector(path: str, value: Any, n: int, kind: str) -> list[float]:
    """A list of ``n`` quantities of dimension ``kind`` (:func:`quantity` on each), in SI units."""
    sequence(path, value, n)
    return [quantity(_join(path, i), v, kind) for i, v in enumerate(value)]


def text(path: str, value: Any) -> str:
    """``value``, which must be a string."""
    if not isinstance(value, str):
        raise DescriptionError(path, f"must be a string, not {_typename(value)} {_show(value)}")
    return value


def choice(path: str, value: Any, options: tuple[str, ...]) -> str:
    """``value``, which must be one of the strings ``options``."""
    if not isinstance(value, str) or value not in options:
        raise DescriptionError(path, f"must be one of {', '.join(options)} (got {_show(value)})")
    return value


def integer(path: str, value: Any, low: int, high: int) -> int:
    """``value``, a whole number from ``low`` to ``high`` (``True``/``False`` are not numbers here)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise DescriptionError(path, f"must be a whole number, not {_typename(value)} {_show(value)}")
    if not low <= value <= high:
        if low == high:
            raise DescriptionError(path, f"must be {low} (got {value})")
        raise DescriptionError(path, f"must be between {low} and {high} (got {value})")
    return value


def joint_stiffness(path: str, value: Any, kind: str) -> float | str:
    """``"passive"`` (also 0), ``"rigid"`` (also ``.inf``) or a stiffness > 0."""
    if isinstance(value, str) and value.strip() in ("passive", "rigid"):
        return value.strip()
    if isinstance(value, float) and math.isinf(value) and value > 0:
        return "rigid"
    if isinstance(value, (dict, list)):
        raise DescriptionError(path, f"must be 'passive', 'rigid' or a stiffness, not {_typename(value)}")
    try:
        x = quantity(path, value, kind)
    except DescriptionError as exc:
        if isinstance(value, str) and "cannot read" in exc.reason:
            raise DescriptionError(path, f"must be 'passive', 'rigid' or a stiffness such as "
                                         f"'{_EXAMPLE[kind]}' (got {_show(value)})") from None
        raise
    if x < 0:
        raise DescriptionError(path, f"must be >= 0 (got {_show(value)}; 0 or 'passive' is a passive joint, "
                                     "'rigid' a rigid one)")
    return "passive" if x == 0 else x


@contextmanager
def collecting_notes():
    """Collect the notes on bare numbers that look mis-scaled while the block runs (``schema.validate``).

    Yields the list it fills, ``[key path, message]`` per group of keys, once the block is done.
    """
    global _NOTES
    _NOTES = {}
    out: list = []
    try:
        yield out
        out.extend([path, msg] for path, (_, msg) in _NOTES.items())
    finally:
        _NOTES = None
