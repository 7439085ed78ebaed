"""One-dimensional spring algebra: the two-arm model of Nagai & Liu, section II.

A serial chain adds *compliances* (eq. (1)), parallel chains add
*stiffnesses* (eq. (2)).  Joints are described by a stiffness ``k`` and
links by a compliance ``c`` so that both limits of the paper stay finite in
the formulas: a rigid link is ``c = 0`` and a passive joint is ``k = 0``.

The same functions serve numbers and sympy expressions.  The only place
where the two differ is the exact reciprocal :func:`reciprocal`, which maps
``0 <-> inf`` (``sympy.oo`` for symbols) instead of dividing by zero.

    >>> import sympy as sp
    >>> k11, c12, k21, c22 = sp.symbols("k11 c12 k21 c22", nonnegative=True)
    >>> two_arm_stiffness(k11, c12, k21, c22)
    k11/(c12*k11 + 1) + k21/(c22*k21 + 1)
    >>> two_arm_stiffness(2.0, 0.5, 0.0, 0.25)   # arm 2 has a passive joint
    1.0
"""
from __future__ import annotations

import math
from typing import Any

import sympy as sp

from .checks import check_compliance, check_stiffness, is_symbolic

__all__ = [
    "reciprocal",
    "series_compliance",
    "parallel_stiffness",
    "arm_stiffness",
    "two_arm_stiffness",
    "substitute_limit",
]

Scalar = Any  # float or sympy expression


def reciprocal(x: Scalar) -> Scalar:
    """Exact reciprocal with ``1/0 = inf`` and ``1/inf = 0``.

    Parameters
    ----------
    x : float or sympy expression
        A stiffness or a compliance (>= 0).

    Returns
    -------
    float or sympy expression
        ``math.inf`` / ``sympy.oo`` for ``x == 0``, ``0`` for an infinite
        ``x``, and ``1/x`` otherwise.

    Examples
    --------
    >>> reciprocal(4.0), reciprocal(0.0), reciprocal(math.inf)
    (0.25, inf, 0.0)
    """
    if isinstance(x, sp.Basic):
        if x == 0:
            return sp.oo
        if x == sp.oo:
            return sp.S.Zero
        return 1 / x
    if x == 0:
        return math.inf
    if math.isinf(x):
        return 0.0
    return 1.0 / x


def _tidy(x: Scalar) -> Scalar:
    # cancel each closed form once: keeps eq. (3) in the paper's shape
    return sp.cancel(sp.together(x)) if is_symbolic(x) else x


def series_compliance(*compliances: Scalar) -> Scalar:
    """Compliance of elements in series: the sum of their compliances (eq. (1)).

    Parameters
    ----------
    *compliances : float or sympy expression
        Element compliances in m/N (or rad/(N*m)); ``inf`` is a free element.
    """
    total = sum(compliances, start=sp.S.Zero if any(is_symbolic(c) for c in compliances) else 0.0)
    return _tidy(total)


def parallel_stiffness(*stiffnesses: Scalar) -> Scalar:
    """Stiffness of elements in parallel: the sum of their stiffnesses (eq. (2))."""
    total = sum(stiffnesses, start=sp.S.Zero if any(is_symbolic(k) for k in stiffnesses) else 0.0)
    return total


def arm_stiffness(k_joint: Scalar, c_link: Scalar) -> Scalar:
    """Stiffness of one arm: a joint spring in series with a link spring.

    ``K_i = 1 / (1/k_i1 + c_i2)`` (eq. (1) inverted), written as
    ``k/(1 + k c)`` after cancelling, which is finite at both limits.

    Parameters
    ----------
    k_joint : float or sympy expression
        Joint stiffness ``k_i1`` in N/m; 0 passive, ``inf``/``oo`` rigid.
    c_link : float or sympy expression
        Link compliance ``c_i2`` in m/N; 0 rigid.

    Returns
    -------
    float or sympy expression
        Arm stiffness in N/m.

    Examples
    --------
    >>> arm_stiffness(2.0, 0.5)
    1.0
    >>> arm_stiffness(math.inf, 0.5), arm_stiffness(0.0, 0.5)
    (2.0, 0.0)
    """
    k = check_stiffness("k_joint", k_joint)
    c = check_compliance("c_link", c_link)
    return reciprocal(series_compliance(reciprocal(k), c))


def two_arm_stiffness(k11: Scalar, c12: Scalar, k21: Scalar, c22: Scalar) -> Scalar:
    """Overall stiffness of the two-arm mechanism of Fig. 2 (eq. (3)).

    Parameters
    ----------
    k11, k21 : float or sympy expression
        Joint stiffnesses of arm 1 and arm 2 (N/m); 0 passive, inf rigid.
    c12, c22 : float or sympy expression
        Link compliances of arm 1 and arm 2 (m/N); 0 rigid.

    Returns
    -------
    float or sympy expression
        ``K = K_1 + K_2`` in N/m.
    """
    for name, value in (("k11", k11), ("k21", k21)):
        check_stiffness(name, value)
    for name, value in (("c12", c12), ("c22", c22)):
        check_compliance(name, value)
    return parallel_stiffness(arm_stiffness(k11, c12), arm_stiffness(k21, c22))


def substitute_limit(expr: Scalar, **values: Scalar) -> Scalar:
    """Substitute limit values into a closed form after cancelling (eq. (22)).

    The paper's recipe for a passive joint (``k = 0``) or a rigid link
    (``c = 0``): cancel the expression into one fraction first, so that the
    substitution never meets ``0/0`` or ``oo/oo``; for ``oo`` the limit is
    taken.

    Parameters
    ----------
    expr : sympy expression
        A closed form, e.g. from :func:`two_arm_stiffness`.
    **values
        Symbol names and the values to put in (``k21=0``, ``c12=0``,
        ``k11=sympy.oo``).

    Examples
    --------
    >>> k11, c12, k21, c22 = sp.symbols("k11 c12 k21 c22", nonnegative=True)
    >>> K = two_arm_stiffness(k11, c12, k21, c22)
    >>> substitute_limit(K, c12=0, k21=0)
    k11
    """
    expr = sp.cancel(sp.together(expr))
    by_name = {s.name: s for s in expr.free_symbols}
    for name, value in values.items():
        if name not in by_name:
            from .errors import InvalidParameterError
            raise InvalidParameterError(name, value, f"is not a symbol of the expression (has {sorted(by_name)})")
        sym = by_name[name]
        expr = sp.limit(expr, sym, value) if value == sp.oo else expr.subs(sym, value)
        expr = sp.cancel(expr)
    return expr
