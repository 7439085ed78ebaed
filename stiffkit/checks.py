"""Validators for user input (``check_*``), shared by every module.

Each validator returns the value in the form the rest of stiffkit uses
(a Python ``float`` or a sympy expression) and raises
:class:`~stiffkit.errors.InvalidParameterError` naming the parameter and the
value otherwise.  Symbolic values are accepted wherever the maths allows;
a symbolic value whose sign sympy *knows* to be wrong is still rejected.

    >>> from stiffkit.checks import check_stiffness
    >>> check_stiffness("k11", 3)
    3.0
    >>> check_stiffness("k11", -1)
    Traceback (most recent call last):
    ...
    stiffkit.errors.InvalidParameterError: k11 = -1: must be >= 0 (0 is a passive joint, inf a rigid one)
"""
from __future__ import annotations

import math
import numbers
import sys
from typing import Any

import numpy as np

from .errors import InvalidParameterError, ShapeError


class _LazySympy:
    """``sympy``, imported on the first attribute access (``sp.Matrix``, ``sp.oo``, ...).

    The engines write ``sp.X`` as before; a numeric-only computation never
    touches it, so ``stiffkit report --check`` and a numeric report do not pay
    sympy's import (0.4-0.5 s).  A sympy object can only exist once sympy is
    imported, so :func:`is_symbolic` of anything is False until then without
    importing it.

    >>> from stiffkit.checks import sp
    >>> sp.Rational(1, 3) + sp.Rational(2, 3)
    1
    """

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        import sympy
        value = getattr(sympy, name)
        setattr(self, name, value)          # later look-ups are plain attribute reads
        return value

    def __repr__(self) -> str:
        return "<sympy, imported on first use>"


#: sympy, imported on first use (see :class:`_LazySympy`)
sp: Any = _LazySympy()


def sympy_loaded() -> bool:
    """True once sympy has been imported (only then can a value be a sympy object)."""
    return "sympy" in sys.modules


def _basic(value: Any) -> bool:
    """``isinstance(value, sympy.Basic)`` without importing sympy."""
    return "sympy" in sys.modules and isinstance(value, sp.Basic)


def is_sympy_matrix(value: Any) -> bool:
    """``isinstance(value, sympy.MatrixBase)`` without importing sympy."""
    return "sympy" in sys.modules and isinstance(value, sp.MatrixBase)

__all__ = [
    "is_symbolic",
    "is_infinite",
    "check_real",
    "check_positive",
    "check_nonnegative",
    "check_stiffness",
    "check_compliance",
    "check_array",
    "check_instances",
]


def is_symbolic(value: Any) -> bool:
    """True for a sympy object that is not a plain number (or for sympy's oo)."""
    if not sympy_loaded():
        return False
    if isinstance(value, sp.MatrixBase):
        return any(is_symbolic(v) for v in value)
    return _basic(value) and not (
        isinstance(value, sp.Number) and value.is_finite
    )


def is_infinite(value: Any) -> bool:
    """True for ``math.inf``, ``numpy.inf`` and ``sympy.oo``."""
    if _basic(value):
        return value == sp.oo
    try:
        return math.isinf(float(value)) and float(value) > 0
    except (TypeError, ValueError):
        return False


def _as_scalar(name: str, value: Any) -> float | sp.Expr:
    """A Python float or a sympy expression, or an InvalidParameterError."""
    if isinstance(value, (bool, np.bool_)):
        raise InvalidParameterError(name, value, "must be a number, not a bool")
    if _basic(value):
        if not isinstance(value, sp.Expr):
            raise InvalidParameterError(name, value, "must be a sympy expression")
        if value.is_extended_real is False or value.has(sp.nan, sp.zoo):
            raise InvalidParameterError(name, value, "must be real")
        if isinstance(value, sp.Number) and value.is_finite:
            return float(value)
        return value
    if isinstance(value, numbers.Real) or (
        isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf"
    ):
        x = float(value)
        if math.isnan(x):
            raise InvalidParameterError(name, value, "must be a number, not NaN")
        return x
    raise InvalidParameterError(
        name, value, f"must be a real number or a sympy expression, not {type(value).__name__}"
    )


def check_real(name: str, value: Any) -> float | sp.Expr:
    """A finite real number or a sympy expression."""
    x = _as_scalar(name, value)
    if is_infinite(x) or (not _basic(x) and math.isinf(x)):
        raise InvalidParameterError(name, value, "must be finite")
    return x


def check_positive(name: str, value: Any) -> float | sp.Expr:
    """A finite number > 0, or a sympy expression not known to be <= 0.

    Used for lengths, moduli, areas and second moments of area.
    """
    x = check_real(name, value)
    if _basic(x):
        if x.is_positive is False:
            raise InvalidParameterError(name, value, "must be > 0")
        return x
    if not x > 0:
        raise InvalidParameterError(name, value, "must be > 0")
    return x


def check_nonnegative(name: str, value: Any) -> float | sp.Expr:
    """A finite number >= 0, or a sympy expression not known to be negative."""
    x = check_real(name, value)
    if _basic(x):
        if x.is_nonnegative is False:
            raise InvalidParameterError(name, value, "must be >= 0")
        return x
    if x < 0:
        raise InvalidParameterError(name, value, "must be >= 0")
    return x


def check_stiffness(name: str, value: Any) -> float | sp.Expr:
    """A joint stiffness: >= 0, where 0 is passive and ``inf``/``oo`` rigid."""
    x = _as_scalar(name, value)
    if is_infinite(x):
        return sp.oo if _basic(x) else math.inf
    reason = "must be >= 0 (0 is a passive joint, inf a rigid one)"
    if _basic(x):
        if x.is_nonnegative is False:
            raise InvalidParameterError(name, value, reason)
        return x
    if x < 0 or math.isinf(x):
        raise InvalidParameterError(name, value, reason)
    return x


def check_compliance(name: str, value: Any) -> float | sp.Expr:
    """A compliance: finite and >= 0, where 0 is a rigid element."""
    x = _as_scalar(name, value)
    reason = "must be finite and >= 0 (0 is a rigid element)"
    if _basic(x):
        if x == sp.oo or x.is_nonnegative is False:
            raise InvalidParameterError(name, value, reason)
        return x
    if x < 0 or math.isinf(x):
        raise InvalidParameterError(name, value, reason)
    return x


def check_array(name: str, value: Any, shape: tuple[int | None, ...],
                *, allow_batch: bool = False) -> np.ndarray:
    """A float array of the given trailing shape (``None`` matches any size).

    Parameters
    ----------
    name : str
        Parameter name for the error message.
    value : array_like
        The input.
    shape : tuple of int or None
        Required shape, or required trailing shape when ``allow_batch``.
    allow_batch : bool
        Accept any number of leading batch dimensions.

    Returns
    -------
    ndarray of float
    """
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(name, value, "must be an array of real numbers") from None
    expected = "(..., " + ", ".join("n" if s is None else str(s) for s in shape) + ")" \
        if allow_batch else "(" + ", ".join("n" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
    nd = len(shape)
    if arr.ndim < nd or (not allow_batch and arr.ndim != nd):
        raise ShapeError(name, arr, expected)
    for got, want in zip(arr.shape[arr.ndim - nd:], shape):
        if want is not None and got != want:
            raise ShapeError(name, arr, expected)
    if np.isnan(arr).any():
        raise InvalidParameterError(name, value, "must not contain NaN")
    return arr


def check_instances(name: str, items: Any, cls: type) -> list:
    """A non-empty sequence whose every item is a ``cls``, as a list.

    Used for the arms of a mechanism: ``check_instances("arms", arms, Arm)``
    names ``arms[i]`` when one item is of the wrong type.
    """
    if isinstance(items, (cls, str, bytes)) or not hasattr(items, "__len__") or len(items) == 0:
        raise InvalidParameterError(name, items, f"must be a non-empty sequence of {cls.__name__}")
    for i, item in enumerate(items):
        if not isinstance(item, cls):
            raise InvalidParameterError(f"{name}[{i}]", item, f"must be of type {cls.__name__}")
    return list(items)
