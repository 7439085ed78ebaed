"""Side-by-side comparisons for the cases of Nagai & Liu Table I (chapter 3).

:func:`compare_case` collects, for one case, the procedure (Euler-Bernoulli
beams, joints rigid), the continuum model, the paper's printed FEA and the
corrected beam models; :func:`percent_difference` is the entry-wise measure
used throughout the chapter; :func:`height_sweep` varies the section height.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..checks import check_positive
from ..errors import InvalidParameterError
from .continuum import solve_continuum
from .corrections import beam_compliance

__all__ = ["case_with_section", "compare_case", "percent_difference", "claim_check", "height_sweep",
           "side_by_side"]


def case_with_section(case: str, height: float | None = None, width: float | None = None) -> Any:
    """The machine of a case of Table I (joints rigid) with its section, or another one.

    Parameters
    ----------
    case : {"I", "II", "III", "IV", "V"}
    height, width : float, optional
        Section dimensions in m; default Table I.
    """
    from ..papers import nagai_liu as nl
    from ..planar import Beam

    if case not in nl.TABLE_I:
        raise InvalidParameterError("case", case, f"must be one of {nl.CASES}")
    h0, w0 = nl.TABLE_I[case]
    h = h0 if height is None else float(check_positive("height", height))
    w = w0 if width is None else float(check_positive("width", width))
    build = {"IV": nl.case_iv_mechanism, "V": nl.case_v_mechanism}.get(case, nl.fig5_mechanism)
    return build(Beam.rectangular(nl.E, h, w))


def percent_difference(a: Any, b: Any, floor: float = 1e-9) -> np.ndarray:
    """Entry-wise ``100 (a - b) / b`` = ``100 (a / b - 1)`` in %; NaN where ``b`` is (printed as) zero.

    Positive when ``a`` is larger in magnitude than ``b`` (same sign), whatever
    the sign of the entry.  ``floor`` (relative to ``max|b|``) decides what
    counts as zero.
    """
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    out = np.full(b.shape, np.nan)
    nz = np.abs(b) > floor * np.abs(b).max()
    out[nz] = 100 * (a[nz] - b[nz]) / b[nz]
    return out


def claim_check(candidate: Any, reference: Any, limit: float = 3.1) -> dict:
    """Does every non-zero entry of ``candidate`` lie within ``limit`` % of ``reference``?

    Returns ``{"max": largest |difference| in %, "where": (i, j), "holds": bool}``.
    """
    d = np.abs(percent_difference(candidate, reference))
    k = int(np.nanargmax(d))
    i, j = divmod(k, 3)
    return {"max": float(d[i, j]), "where": (i, j), "holds": bool(np.nanmax(d) < limit)}


def compare_case(case: str, n_thick: int = 8, nu: float = 0.3, **kwargs: Any) -> dict:
    """Every model of one case of Table I, joints rigid.

    Returns
    -------
    dict with (3, 3) arrays (m/N, 1/N, rad/(N m))
        ``procedure`` (``Mechanism.compliance()``), ``continuum`` (rigid
        region DOFs), ``continuum_boundary`` (rotation from boundary points),
        ``timoshenko`` (procedure + shear), ``timoshenko_corners`` (+ rigid
        junction blocks at the elbows), ``fea_printed`` (the paper's table);
        and ``result`` (the :class:`~stiffkit.fea.continuum.ContinuumResult`).
    """
    from ..papers import nagai_liu as nl

    m = case_with_section(case)
    r = solve_continuum(m, n_thick=n_thick, nu=nu, **kwargs)
    return dict(
        case=case,
        procedure=np.asarray(m.compliance(), float),
        continuum=r.compliance,
        continuum_boundary=r.compliance_boundary,
        timoshenko=beam_compliance(m, shear=True, nu=nu),
        timoshenko_corners=beam_compliance(m, shear=True, nu=nu, corner=1.0),
        fea_printed=nl.PRINTED[nl.TABLE_OF_CASE[case]]["fea"],
        result=r,
    )


def height_sweep(case: str, heights: Sequence[float], n_thick: int = 3, nu: float = 0.3) -> dict:
    """Continuum and Timoshenko beam vs the procedure as the section height varies.

    Returns
    -------
    dict
        ``heights`` (m), ``continuum`` and ``timoshenko``: arrays (n, 3, 3) of
        ``100 (C / C_procedure - 1)`` in %.
    """
    cont, timo = [], []
    for h in heights:
        m = case_with_section(case, height=h)
        Cp = np.asarray(m.compliance(), float)
        cont.append(percent_difference(solve_continuum(m, n_thick=n_thick, nu=nu).compliance, Cp))
        timo.append(percent_difference(beam_compliance(m, shear=True, nu=nu), Cp))
    return dict(heights=np.asarray(heights, float), continuum=np.array(cont), timoshenko=np.array(timo))


def side_by_side(matrices: dict, scale: float, digits: int = 4, width: int = 10) -> str:
    """Text block of 3x3 matrices next to each other, all divided by ``scale``.

    Parameters
    ----------
    matrices : dict label -> (3, 3) array
    scale : float
        Common factor (for example ``1e-7``); shown in the header.
    digits : int
        Digits after the decimal point.
    width : int
        Column width.

    Returns
    -------
    str
    """
    labels = list(matrices)
    mats = [np.asarray(matrices[k], float) / scale for k in labels]
    block = 3 * width + 2
    head = "   ".join(f"{k:^{block}}" for k in labels)
    lines = [f"(all x {scale:.0e})", head]
    for i in range(3):
        row = []
        for M in mats:
            cells = "".join(("nan".rjust(width) if np.isnan(v) else f"{v:{width}.{digits}f}")
                            for v in M[i])
            row.append(f"[{cells} ]")
        lines.append("   ".join(row))
    return "\n".join(lines)
