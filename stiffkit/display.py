"""How stiffkit shows numbers to a reader: one helper for the chapters and the reports.

Every matrix or comparison a reader sees goes through this module, so that a chapter, a report and an
exercise solution all look the same:

- HTML tables, each in its own horizontal scroll box (nothing is cut off at the column's edge);
- row and column labels with their units (the labels and units of the conventions page);
- a fixed number of significant digits, ``0`` for an exact zero, and ``≈ 0`` (the value in a tooltip)
  for an off-diagonal entry that is round-off next to its diagonal;
- no LaTeX inside tables (they are HTML, typeset the same with or without MathJax), and a
  typeset matrix (:func:`latex_matrix`) where a formula-like display is wanted.

Numbers for the prose go through :func:`fmt` (plain text with Unicode exponents) and
:func:`glue_number` (myst-nb ``glue`` of the formatted text, for ``{glue:text}`` roles).

Examples
--------
>>> import numpy as np
>>> from stiffkit import display
>>> display.fmt(1.23456e-7, 3, "m/N")
'1.23×10⁻⁷ m/N'
>>> display.fmt(-0.0)
'0'
>>> t = display.matrix(np.diag([2.0e6, 3.0e6, 40.0]), kind="stiffness", digits=3)
>>> "N/m" in t.html and "sk-scroll" in t._repr_html_()
True
>>> print(display.compare([1.0001, 2.0], [1.0, 2.0], labels=["a", "b"], digits=5).text)
   computed  printed  difference
a  1.0001    1        +0.01 %
b  2         2        0 %
"""
from __future__ import annotations

import html as _html
import math
import re
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

__all__ = ["ROUND_OFF", "LABELS", "stiffness_units", "compliance_units", "setup_notebook", "fmt",
           "fmt_html", "label_html", "Table", "table", "matrix", "matrix6", "compare", "latex_matrix",
           "glue_number", "show_error"]

#: an off-diagonal entry below ROUND_OFF * sqrt(abs(M_ii M_jj)) (a unit-free ratio) is shown as "≈ 0"
ROUND_OFF = 1e-12

#: (load labels, load units, displacement labels, displacement units) per size; the order is the one
#: pinned on the conventions page: planar (x, y, θ), spatial (translation, rotation) / (force, moment)
LABELS = {
    3: (["f_x", "f_y", "m_z"], ["N", "N", "N·m"], ["x", "y", "θ"], ["m", "m", "rad"]),
    6: (["f_x", "f_y", "f_z", "m_x", "m_y", "m_z"], ["N"] * 3 + ["N·m"] * 3,
        ["x", "y", "z", "θ_x", "θ_y", "θ_z"], ["m"] * 3 + ["rad"] * 3),
}
_KU = {("N", "m"): "N/m", ("N", "rad"): "N/rad", ("N·m", "m"): "N", ("N·m", "rad"): "N·m/rad"}
_CU = {("m", "N"): "m/N", ("m", "N·m"): "1/N", ("rad", "N"): "rad/N", ("rad", "N·m"): "rad/(N·m)"}
_SUP = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")
_SCROLL = '<div class="sk-scroll" style="overflow-x:auto;max-width:100%">{}</div>'
_STYLE = ("border-collapse:collapse;font-variant-numeric:tabular-nums;margin:0.3em 0;"
          "font-size:0.92em")


def stiffness_units(n: int) -> list[list[str]]:
    """Unit of each entry ``K_ij`` = load_i / displacement_j, for ``n`` = 3 (planar) or 6 (spatial)."""
    _, lu, _, du = LABELS[n]
    return [[_KU[(lu[i], du[j])] for j in range(n)] for i in range(n)]


def compliance_units(n: int) -> list[list[str]]:
    """Unit of each entry ``C_ij`` = displacement_i / load_j, for ``n`` = 3 or 6."""
    _, lu, _, du = LABELS[n]
    return [[_CU[(du[i], lu[j])] for j in range(n)] for i in range(n)]


def setup_notebook() -> None:
    """Prepare a chapter's kernel for readers: one-line errors, typeset sympy, quiet numpy.

    A cell that demonstrates an error then shows ``ExceptionType: message`` and nothing else (IPython's
    ``Minimal`` exception mode: no traceback, no file paths); the cell still raises, so nbval and the
    book build still check that it does. Call it in the chapter's first (hidden) cell.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython is a dependency of every notebook front end
        return
    ip = get_ipython()
    if ip is None:
        return
    ip.InteractiveTB.set_mode(mode="Minimal")      # as %xmode Minimal, without its printed notice
    import sympy as sp
    sp.init_printing(use_latex="mathjax")
    np.set_printoptions(precision=5, suppress=True)


def _num(x: Any) -> float | None:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v


def _mantissa_exponent(v: float, digits: int) -> tuple[str, int | None]:
    """``v`` to ``digits`` significant digits: (mantissa text, power of ten or None)."""
    if v == 0.0:
        return "0", None
    s = f"{v:.{digits}g}"
    if "e" in s:
        m, e = s.split("e")
        return m, int(e)
    return s, None


def fmt(x: Any, digits: int = 4, unit: str = "", *, sign: bool = False) -> str:
    """A number as plain text: ``digits`` significant digits, Unicode exponent, unit.

    Exact zeros (also ``-0.0``) are ``0``; ``None``, NaN and infinities are ``—``, ``∞``, ``-∞``.
    Sympy numbers and numpy scalars are accepted. ``sign=True`` writes ``+`` for positive numbers.

    >>> fmt(0.3712, 2), fmt(2.0105e8, 5, "N/m"), fmt(float("nan")), fmt(3, sign=True)
    ('0.37', '2.0105×10⁸ N/m', '—', '+3')
    """
    v = _num(x)
    if v is None:
        return "—" if x is None else str(x)
    if math.isnan(v):
        return "—"
    if math.isinf(v):
        return "∞" if v > 0 else "-∞"
    m, e = _mantissa_exponent(v, digits)
    s = m if e is None else f"{m}×10{str(e).translate(_SUP)}"
    if sign and v > 0:
        s = "+" + s
    return f"{s} {unit}".strip() if unit else s


def fmt_html(x: Any, digits: int = 4, unit: str = "") -> str:
    """As :func:`fmt`, with the exponent as HTML ``<sup>`` (for table cells)."""
    v = _num(x)
    if v is None or not math.isfinite(v):
        return _html.escape(fmt(x, digits, unit))
    m, e = _mantissa_exponent(v, digits)
    s = m if e is None else f"{m}×10<sup>{e}</sup>"
    return f"{s} {_html.escape(unit)}".strip() if unit else s


def label_html(label: str) -> str:
    """A label such as ``K_xx``, ``C_θθ`` or ``f_x (N)`` as HTML: the part after ``_`` as subscript.

    >>> label_html("K_xx (N/m)")
    'K<sub>xx</sub> (N/m)'
    """
    text = _html.escape(str(label))
    return re.sub(r"(?<=\w)_(\{[^}]*\}|[^\s(),]+)",
                  lambda mo: f"<sub>{mo.group(1).strip('{}')}</sub>", text)


class Table:
    """An HTML table in a scroll box, with a plain-text twin for terminals and tests.

    Attributes
    ----------
    html : str
        The bare ``<table>`` (no scroll box), for embedding in a larger HTML document (a report).
    text : str
        The same table as aligned plain text.
    """

    def __init__(self, html: str, text: str):
        self.html = html
        self.text = text

    def _repr_html_(self) -> str:
        return _SCROLL.format(self.html)

    def __repr__(self) -> str:
        return self.text


def _text_grid(head: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    grid = [list(head)] + [list(r) for r in rows]
    widths = [max(len(r[j]) for r in grid) for j in range(len(head))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in grid]
    return "\n".join(lines)


def _html_table(head: Sequence[str], rows: Sequence[Sequence[str]], caption: str, first_col_head: bool,
                cls: str = "", wrap: bool = False) -> str:
    out = [f'<table class="{("sk-table " + cls).strip()}" style="{_STYLE}">']
    if caption:
        out.append(f'<caption style="caption-side:top;text-align:left;font-weight:600">{caption}</caption>')
    th = 'style="border-bottom:1px solid #888;padding:2px 10px;text-align:right;white-space:nowrap"'
    td = 'style="padding:2px 10px;text-align:right;white-space:nowrap"'
    tl = 'style="padding:2px 10px;text-align:left;white-space:nowrap;font-weight:600"'
    if wrap:   # text tables: left-aligned cells that wrap within the column
        th = th.replace("text-align:right;white-space:nowrap", "text-align:left")
        td = 'style="padding:2px 10px;text-align:left;vertical-align:top"'
        tl = 'style="padding:2px 10px;text-align:left;vertical-align:top;font-weight:600"'
    if any(head):
        out.append("<thead><tr>" + "".join(f"<th {th}>{h}</th>" for h in head) + "</tr></thead>")
    out.append("<tbody>")
    for r in rows:
        cells = [f"<td {tl if (j == 0 and first_col_head) else td}>{c}</td>" for j, c in enumerate(r)]
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def table(rows: Iterable[Sequence[Any]], header: Sequence[str], *, units: Sequence[str] | None = None,
          digits: int = 4, caption: str = "", row_labels: bool = True, wrap: bool = False) -> Table:
    """A table of numbers and words.

    Parameters
    ----------
    rows : iterable of sequences
        One sequence per row. Numbers are formatted with ``digits`` significant digits; strings are
        escaped and shown as they are (labels with ``_`` get subscripts in the first column).
    header : sequence of str
        Column headings; put the unit in the heading, or pass ``units``.
    units : sequence of str, optional
        One unit per column ("" for none); appended to the heading as "heading (unit)".
    digits : int
        Significant digits of every number.
    caption : str
        Shown above the table.
    row_labels : bool
        The first column holds row labels (left-aligned, bold).
    wrap : bool
        A table of text: cells left-aligned and wrapping within the column (numbers stay on one line by
        default).

    Returns
    -------
    Table
    """
    header = list(header)
    if units is not None:
        if len(units) != len(header):
            from .errors import ShapeError
            raise ShapeError("units", len(units), f"one unit per column ({len(header)} columns)")
        header = [f"{h} ({u})" if u else h for h, u in zip(header, units)]
    rows = [list(r) for r in rows]
    for r in rows:
        if len(r) != len(header):
            from .errors import ShapeError
            raise ShapeError("rows", len(r), f"each row needs {len(header)} cells (the header's)")

    def cell_html(j, c):
        if isinstance(c, str):
            return label_html(c) if (j == 0 and row_labels) else _html.escape(c)
        return fmt_html(c, digits)

    def cell_text(c):
        return c if isinstance(c, str) else fmt(c, digits)
    h = _html_table([label_html(x) for x in header], [[cell_html(j, c) for j, c in enumerate(r)] for r in rows],
                    _html.escape(caption), row_labels, wrap=wrap)
    t = _text_grid(header, [[cell_text(c) for c in r] for r in rows])
    return Table(h, (caption + "\n" if caption else "") + t)


def _as_float_matrix(M: Any) -> np.ndarray:
    try:
        A = np.array(M, dtype=float)
    except (TypeError, ValueError) as exc:
        from .errors import InvalidParameterError
        raise InvalidParameterError("M", "a symbolic matrix",
                                    "a table shows numbers; use latex_matrix for a symbolic one") from exc
    if A.ndim != 2:
        from .errors import ShapeError
        raise ShapeError("M", A.shape, "must be a 2-D matrix")
    return A


def matrix(M: Any, *, kind: str | None = None, rows: Sequence[str] | None = None,
           cols: Sequence[str] | None = None, units: Sequence[Sequence[str]] | None = None,
           digits: int = 5, scale: float | None = None, caption: str = "",
           round_off: float = ROUND_OFF, entry_units: bool = True) -> Table:
    """A numeric matrix as a labelled HTML table.

    Parameters
    ----------
    M : array_like, shape (m, n)
        Numbers (numpy or sympy numbers).
    kind : {"stiffness", "compliance", None}
        For a 3x3 (planar) or 6x6 (spatial) stiffness or compliance: the rows and columns are labelled
        with the loads and displacements of the conventions page, and each entry carries its unit.
    rows, cols : sequence of str, optional
        Row and column labels (override those of ``kind``).
    units : nested sequence of str, optional
        The unit of every entry (overrides ``kind``'s).
    digits : int
        Significant digits.
    scale : float, optional
        Show ``M / scale`` and say so in the caption (``scale=1e-7``: "entries ×10⁻⁷", as Nagai & Liu's
        tables print compliance).
    entry_units : bool
        Write each entry's unit in its cell (default). ``False`` keeps the cells to numbers: the row and
        column labels carry their units (with ``kind``) and the caption says that an entry's unit is its
        row's unit per its column's.
    caption : str
        Shown above the table.
    round_off : float
        An off-diagonal entry with ``|M_ij| <= round_off * sqrt(|M_ii M_jj|)`` is shown as "≈ 0", its
        value in the tooltip. Exact zeros are shown as ``0``.

    Returns
    -------
    Table
    """
    A = _as_float_matrix(M)
    m, n = A.shape
    if kind is not None:
        if kind not in ("stiffness", "compliance"):
            from .errors import InvalidParameterError
            raise InvalidParameterError("kind", kind, 'must be "stiffness", "compliance" or None')
        if m != n or n not in LABELS:
            from .errors import ShapeError
            raise ShapeError("M", A.shape, f"a {kind} matrix is 3x3 (planar) or 6x6 (spatial)")
        ll, lu, dl, du = LABELS[n]
        if kind == "stiffness":
            r0, c0, u0 = ([f"{a} ({b})" for a, b in zip(ll, lu)], [f"{a} ({b})" for a, b in zip(dl, du)],
                          stiffness_units(n))
        else:
            r0, c0, u0 = ([f"{a} ({b})" for a, b in zip(dl, du)], [f"{a} ({b})" for a, b in zip(ll, lu)],
                          compliance_units(n))
        rows = rows if rows is not None else r0
        cols = cols if cols is not None else c0
        units = units if units is not None else u0
    rows = list(rows) if rows is not None else [str(i + 1) for i in range(m)]
    cols = list(cols) if cols is not None else [str(j + 1) for j in range(n)]
    if len(rows) != m or len(cols) != n:
        from .errors import ShapeError
        raise ShapeError("rows/cols", (len(rows), len(cols)), f"must match the matrix shape {A.shape}")
    S = A / scale if scale else A
    tiny = np.zeros(A.shape, bool)
    if m == n:
        d = np.abs(np.diag(A))
        ref = np.sqrt(np.outer(d, d))
        tiny = (np.abs(A) <= round_off * ref) & (ref > 0) & (A != 0)
        np.fill_diagonal(tiny, False)

    def unit(i, j):
        return units[i][j] if (units is not None and entry_units) else ""

    def cell_html(i, j):
        if A[i, j] == 0:
            return "0"
        if tiny[i, j]:
            return f'<span title="{A[i, j]:.3e} {_html.escape(unit(i, j))}">≈ 0</span>'
        return fmt_html(S[i, j], digits, unit(i, j))

    def cell_text(i, j):
        if A[i, j] == 0:
            return "0"
        if tiny[i, j]:
            return "≈ 0"
        return fmt(S[i, j], digits, unit(i, j))
    note = []
    if scale:
        m_, e_ = _mantissa_exponent(float(scale), 3)
        p10 = (m_ if e_ is None else ("" if m_ == "1" else m_ + "×") + "10" + str(e_).translate(_SUP))
        note.append(f"entries ×{p10}")
    if not entry_units and units is not None:
        note.append("the unit of an entry is its row's unit per its column's")
    if tiny.any():
        m_, e_ = _mantissa_exponent(float(round_off), 2)
        bound = m_ if e_ is None else ("" if m_ == "1" else m_ + "×") + "10" + str(e_).translate(_SUP)
        note.append(f"≈ 0: round-off, below {bound} √(M_ii M_jj); the value is in the tooltip")
    cap = (f"{caption} ({'; '.join(note)})" if caption else "; ".join(note)) if note else caption
    h = _html_table([""] + [label_html(c) for c in cols],
                    [[label_html(rows[i])] + [cell_html(i, j) for j in range(n)] for i in range(m)],
                    label_html(cap) if cap else "", True, "sk-matrix")
    t = _text_grid([""] + cols, [[rows[i]] + [cell_text(i, j) for j in range(n)] for i in range(m)])
    return Table(h, (cap + "\n" if cap else "") + t)


def matrix6(M: Any, kind: str = "stiffness", caption: str = "", digits: int = 4,
            scale: float | None = None) -> Table:
    """A 6x6 spatial stiffness or compliance with the units in the row and column headers.

    The table of the spatial chapters (5-8): rows and columns labelled with the loads and the
    displacements of the conventions page and their units, cells with numbers only, and the caption
    ending "entry unit = row unit / column unit".

    Parameters
    ----------
    M : array_like, shape (6, 6)
        Stiffness (wrench (N, N·m) per twist (m, rad)) or compliance (the inverse).
    kind : {"stiffness", "compliance"}
        Which of the two: a stiffness has the loads as rows, a compliance the displacements.
    caption : str
        Shown above the table (the unit rule is appended).
    digits : int
        Significant digits.
    scale : float, optional
        Show ``M / scale`` (see :func:`matrix`).

    Returns
    -------
    Table

    >>> t = matrix6(np.diag([1e6] * 3 + [1e3] * 3), caption="K")
    >>> "f_x (N)" in t.text and "θ_z (rad)" in t.text and "entry unit = row unit / column unit" in t.text
    True
    """
    loads, lu, disp, du = LABELS[6]
    heads = ([f"{a} ({b})" for a, b in zip(loads, lu)], [f"{a} ({b})" for a, b in zip(disp, du)])
    rows, cols = heads if kind == "stiffness" else heads[::-1]
    return matrix(M, kind=kind, rows=rows, cols=cols, units=[[""] * 6] * 6, digits=digits, scale=scale,
                  caption=caption + "; entry unit = row unit / column unit")


def compare(computed: Any, printed: Any, *, labels: Sequence[str] | None = None, unit: str | Sequence[str] = "",
            digits: int = 5, rtol: float | None = None, caption: str = "", absolute: bool = False) -> Table:
    """Computed values next to printed ones, with their difference.

    Parameters
    ----------
    computed, printed : array_like or mapping
        Same shape (matrices are compared entry by entry, labelled ``(i,j)`` from 1), or two mappings
        with the same keys (the keys are the labels). A printed value of ``None`` or NaN means "not
        printed" and is shown as ``—``.
    labels : sequence of str, optional
        One label per compared value.
    unit : str or sequence of str
        Unit of the values (one for all, or one per value).
    digits : int
        Significant digits of the values.
    rtol : float, optional
        If given, a last column says whether the relative difference is within ``rtol``.
    absolute : bool
        Show the absolute difference instead of the relative one (for values near zero).

    Returns
    -------
    Table
    """
    if isinstance(computed, Mapping):
        keys = list(computed)
        labels = labels if labels is not None else [str(k) for k in keys]
        c = [computed[k] for k in keys]
        p = [printed.get(k) if isinstance(printed, Mapping) else None for k in keys]
    else:
        ca = np.asarray(computed, dtype=float)
        pa = np.asarray([np.nan if v is None else v for v in np.ravel(np.asarray(printed, dtype=object))],
                        dtype=float)
        if pa.size != ca.size:
            from .errors import ShapeError
            raise ShapeError("printed", pa.size, f"must have as many values as computed ({ca.size})")
        if labels is None:
            labels = ([f"({i + 1},{j + 1})" for i in range(ca.shape[0]) for j in range(ca.shape[1])]
                      if ca.ndim == 2 else [str(i + 1) for i in range(ca.size)])
        c, p = list(ca.ravel()), list(pa)
    if len(labels) != len(c):
        from .errors import ShapeError
        raise ShapeError("labels", len(labels), f"one label per value ({len(c)})")
    units = [unit] * len(c) if isinstance(unit, str) else list(unit)
    head = ["", "computed", "printed", "difference"] + (["within"] if rtol is not None else [])
    rows_h, rows_t = [], []
    for lab, cv, pv, u in zip(labels, c, p, units):
        cv = float(cv)
        pv = None if pv is None or (isinstance(pv, float) and math.isnan(pv)) else float(pv)
        if pv is None:
            diff, ok = "—", "—"
        elif absolute:
            diff = fmt(cv - pv, 2, u, sign=True)
            ok = "—"
        elif pv == 0:
            diff = "0 %" if cv == 0 else f"{fmt(cv - pv, 2, u, sign=True)} (printed 0)"
            ok = "—" if rtol is None else ("yes" if cv == 0 else "no")
        else:
            r = (cv - pv) / abs(pv)
            diff = "0 %" if r == 0 else f"{fmt(100 * r, 2, sign=True)} %"
            ok = "yes" if (rtol is not None and abs(r) <= rtol) else "no"
        rt = [lab, fmt(cv, digits, u), fmt(pv, digits, u) if pv is not None else "—", diff]
        rh = [label_html(lab), fmt_html(cv, digits, u), fmt_html(pv, digits, u) if pv is not None else "—",
              _html.escape(diff)]
        if rtol is not None:
            rt.append(ok)
            rh.append(ok)
        rows_t.append(rt)
        rows_h.append(rh)
    cap = caption + (f" (within: |relative difference| ≤ {fmt(rtol, 2)})" if rtol is not None else "")
    h = _html_table(head, rows_h, _html.escape(cap), True, "sk-compare")
    return Table(h, (cap + "\n" if cap else "") + _text_grid(head, rows_t))


def latex_matrix(M: Any, *, digits: int = 4, name: str | None = None, scale: float | None = None,
                 round_off: float = ROUND_OFF):
    """A matrix typeset by MathJax (an ``IPython.display.Math``).

    Numeric entries get ``digits`` significant digits (exact zeros ``0``, round-off ``\\approx 0``);
    symbolic entries (sympy) are typeset by ``sympy.latex``. ``name`` is written in front
    (``name = [...]``), ``scale`` factors out a power of ten.
    """
    import sympy as sp
    from IPython.display import Math
    Ms = sp.Matrix(M)
    numeric = all(e.is_number for e in Ms)
    if numeric:
        A = np.array(Ms.evalf(), dtype=float)
        S = A / scale if scale else A
        d = np.abs(np.diag(A)) if A.shape[0] == A.shape[1] else None

        def entry(i, j):
            if A[i, j] == 0:
                return "0"
            if d is not None and i != j and abs(A[i, j]) <= round_off * math.sqrt(d[i] * d[j]):
                return r"\approx 0"
            m, e = _mantissa_exponent(float(S[i, j]), digits)
            return m if e is None else rf"{m}\times 10^{{{e}}}"
        body = r" \\ ".join(" & ".join(entry(i, j) for j in range(A.shape[1])) for i in range(A.shape[0]))
    else:
        body = r" \\ ".join(" & ".join(sp.latex(Ms[i, j]) for j in range(Ms.shape[1]))
                            for i in range(Ms.shape[0]))
    pre = f"{name} = " if name else ""
    fac = ""
    if scale:
        m, e = _mantissa_exponent(scale, 3)
        fac = (m if e is None else (rf"10^{{{e}}}" if m == "1" else rf"{m}\times 10^{{{e}}}")) + r"\,"
    return Math(pre + fac + r"\begin{bmatrix}" + body + r"\end{bmatrix}")


def glue_number(name: str, value: Any, digits: int = 3, unit: str = "", *, sign: bool = False) -> str:
    """Glue ``value``, formatted by :func:`fmt`, under ``name`` for a ``{glue:text}`name``` role.

    Gluing the formatted text (not a numpy scalar, whose text form in numpy 2 is ``np.float64(...)``,
    which ``{glue:text}`` cannot format) keeps the prose and the tables in the same digits.
    Returns the text. Outside a notebook (no myst-nb) it only returns the text.
    """
    text = fmt(value, digits, unit, sign=sign)
    try:
        from myst_nb import glue
    except ImportError:  # pragma: no cover - myst-nb is in every book environment
        return text
    glue(name, text, display=False)
    return text


def show_error(exc: BaseException) -> str:
    """The one line a reader should see for an error: ``ExceptionType: message``."""
    return f"{type(exc).__name__}: {exc}"
