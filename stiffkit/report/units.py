"""A small unit parser for description files: ``"200 GPa"``, ``"16 mm"``, ``"1.45e6 N*m/rad"``.

Every quantity in a description file is either

* a plain number, read in SI units (m, Pa, N, N m, rad, ...), or
* a string ``"<number> <unit>"`` whose unit is checked against the quantity
  the key expects and converted to SI.

Units are products and quotients of the base names below, with ``*``, ``.``
or ``·`` for products, ``/`` for one quotient (everything after it is in the
denominator) and ``^`` or ``**`` (or a trailing digit, ``m2``) for powers::

    length      m, mm, cm, um, km
    force       N, kN, MN, mN
    pressure    Pa, kPa, MPa, GPa
    angle       rad, mrad, deg   (radians are dimensionless, as in SI)

The radian is dimensionless (SI), so a rotational stiffness may be written
``"1.45e6 N*m/rad"`` or ``"1.45e6 N*m"``; ``"45 deg"`` is ``pi/4``.

    >>> parse_quantity("16 mm", "length")
    0.016
    >>> parse_quantity("200 GPa", "pressure")
    200000000000.0
    >>> round(parse_quantity("45 deg", "angle"), 12)
    0.785398163397
    >>> parse_quantity("3 N", "length")
    Traceback (most recent call last):
    ...
    stiffkit.report.units.UnitError: unit 'N' is a force, expected a length (m, mm, ...)
"""
from __future__ import annotations

import math
import re

__all__ = ["DIMENSIONS", "UnitError", "parse_unit", "parse_quantity", "describe"]

# dimension vectors over (m, kg, s)
_M, _KG, _S = (1, 0, 0), (0, 1, 0), (0, 0, 1)
_N = (1, 1, -2)
_PA = (-1, 1, -2)
_ONE = (0, 0, 0)

_BASE: dict[str, tuple[float, tuple[int, int, int]]] = {
    "m": (1.0, _M), "mm": (1e-3, _M), "cm": (1e-2, _M), "um": (1e-6, _M), "µm": (1e-6, _M),
    "km": (1e3, _M),
    "N": (1.0, _N), "kN": (1e3, _N), "MN": (1e6, _N), "mN": (1e-3, _N),
    "Pa": (1.0, _PA), "kPa": (1e3, _PA), "MPa": (1e6, _PA), "GPa": (1e9, _PA),
    "rad": (1.0, _ONE), "mrad": (1e-3, _ONE), "deg": (math.pi / 180.0, _ONE),
    "°": (math.pi / 180.0, _ONE),
}


def _add(a, b, k=1):
    return tuple(x + k * y for x, y in zip(a, b))


#: quantity name -> (dimension vector, SI unit shown in messages, examples)
DIMENSIONS: dict[str, tuple[tuple[int, int, int], str, str]] = {
    "length": (_M, "m", "m, mm, ..."),
    "area": (_add(_M, _M), "m^2", "m^2, mm^2"),
    "second_moment": ((4, 0, 0), "m^4", "m^4, mm^4"),
    "pressure": (_PA, "Pa", "Pa, MPa, GPa"),
    "force": (_N, "N", "N, kN"),
    "moment": (_add(_N, _M), "N*m", "N*m"),
    "angle": (_ONE, "rad", "rad, deg"),
    "dimensionless": (_ONE, "1", "no unit"),
    "rot_stiffness": (_add(_N, _M), "N*m/rad", "N*m/rad"),
    "lin_stiffness": (_add(_N, _M, -1), "N/m", "N/m, N/mm"),
}

_NAMES = {
    _M: "a length", (2, 0, 0): "an area", (4, 0, 0): "a second moment of area", _PA: "a pressure",
    _N: "a force", _add(_N, _M): "a moment (or N*m/rad)", _ONE: "dimensionless (or an angle)",
    _add(_N, _M, -1): "a linear stiffness (N/m)",
}


class UnitError(ValueError):
    """A unit string that cannot be read, or of the wrong dimension."""


_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_FACTOR = re.compile(r"^([A-Za-zµ°]+)(?:(?:\^|\*\*)?([-+]?\d+))?$")


def describe(dim: tuple[int, int, int]) -> str:
    """Words for a dimension vector (for messages)."""
    return _NAMES.get(tuple(dim), f"of dimension m^{dim[0]} kg^{dim[1]} s^{dim[2]}")


def parse_unit(text: str) -> tuple[float, tuple[int, int, int]]:
    """Scale to SI and dimension vector of a unit expression such as ``"N*m/rad"``."""
    text = text.strip().replace("·", "*").replace("**", "^")
    if not text:
        return 1.0, _ONE
    num, slash, den = text.partition("/")
    if "/" in den:
        raise UnitError(f"unit {text!r} has more than one '/'")
    scale, dim = 1.0, _ONE
    for part, sign in ((num, 1), (den, -1)):
        if sign == -1 and slash and not part.strip():
            raise UnitError(f"unit {text!r} has nothing after '/'")
        factors = [f for f in re.split(r"[*. ]+", part.strip()) if f]
        for f in factors:
            if f == "1" and sign == 1:
                continue
            m = _FACTOR.match(f)
            if not m:
                raise UnitError(f"cannot read the unit {f!r} in {text!r}")
            name, power = m.group(1), int(m.group(2) or 1)
            if name not in _BASE:
                # a trailing digit may have been glued on (m2, mm4)
                where = "" if name == text else f" in {text!r}"
                raise UnitError(f"unknown unit {name!r}{where} (known: {', '.join(sorted(_BASE))})")
            s, d = _BASE[name]
            scale *= s ** (sign * power)
            dim = _add(dim, d, sign * power)
    return scale, dim


def parse_quantity(value: object, quantity: str) -> float:
    """A plain number (SI) or ``"<number> <unit>"`` converted to SI.

    Parameters
    ----------
    value : int, float or str
    quantity : str
        A key of :data:`DIMENSIONS`.

    Raises
    ------
    UnitError
        Unreadable string or wrong dimension.
    TypeError
        Neither a number nor a string.
    """
    dim, si, examples = DIMENSIONS[quantity]
    if isinstance(value, bool):
        raise TypeError("a bool")
    if isinstance(value, (int, float)):
        return float(value)
    if not isinstance(value, str):
        raise TypeError(type(value).__name__)
    m = _NUMBER.match(value)
    if not m:
        raise UnitError(f"cannot read {value!r} as '<number> <unit>'")
    number, unit = float(m.group(1)), m.group(2)
    if not unit:
        return number            # a number written as a string ("2e11": YAML 1.1 reads it so), SI
    scale, got = parse_unit(unit)
    if got != dim:
        want = {"second_moment": "a second moment of area", "dimensionless": "a plain number",
                "rot_stiffness": "a stiffness in " + si, "lin_stiffness": "a stiffness in " + si,
                "angle": "an angle", "area": "an area"}.get(quantity, "a " + quantity)
        raise UnitError(f"unit {unit!r} is {describe(got)}, expected {want} ({examples})")
    return number * scale
