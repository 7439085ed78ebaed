"""What the report notebook shows: plain-HTML tables (no MathJax), progress; the figures from ``report.figures``.

The tables are HTML strings (every user-supplied text escaped) wrapped in
``IPython.display.HTML`` by :func:`show`, each in a horizontal scroll box;
numbers are printed with 5 significant digits and their unit in every cell.
Number formatting and the matrices come from :mod:`stiffkit.display` (the
one helper of the book and the reports: ``0`` for an exact zero, never
``-0``; ``≈ 0`` for round-off with its value in the tooltip); this module
adds what only a report shows (warnings, the input as given, internal loads).
The figures are ``stiffkit.report.figures``' (``draw_*``, importable from here as well).
"""
from __future__ import annotations

import datetime
import html
import json
import platform
import sys
from typing import Any, Iterable, Sequence

import numpy as np

from .. import display as _sd
from ..display import LABELS, ROUND_OFF

__all__ = ["fmt", "matrix_html", "warnings_html", "source_html", "conditioning_html", "internal_html",
           "vector_table", "kv_table", "show", "progress", "PROTOCOL_PREFIX", "set_protocol", "header_html",
           "footer_html", "eigen_html", "deflection_html", "eigenscrew_html", "show_results", "puu_internal_html",
           "singular_html", "ellipse_html", "puu_parameters_html", "show_puu_poses", "global_html", "loaded_html"]

#: prefix of the progress lines the executor turns into a terminal progress bar
PROTOCOL_PREFIX = "\x1bstiffkit-progress "
_PROTOCOL = {"on": False}


def set_protocol(on: bool) -> None:
    """Report progress as protocol lines for :mod:`.execute` (True) or as a tqdm bar (False)."""
    _PROTOCOL["on"] = bool(on)


def progress(iterable: Iterable, total: int | None = None, desc: str = "") -> Iterable:
    """Wrap a long loop: a tqdm bar in Jupyter, or the terminal bar of ``stiffkit report``."""
    if not _PROTOCOL["on"]:
        from tqdm.auto import tqdm
        yield from tqdm(iterable, total=total, desc=desc, leave=False)
        return
    total = len(iterable) if total is None else total

    def say(n):
        sys.stderr.write(PROTOCOL_PREFIX + json.dumps({"desc": desc, "n": n, "total": total}) + "\n")
        sys.stderr.flush()
    say(0)
    for i, item in enumerate(iterable, 1):
        yield item
        say(i)


def fmt(x: Any, unit: str = "") -> str:
    """A table cell: 5 significant digits, exponent as ``<sup>``, ``0`` for zero (never ``-0``), ``—`` for None."""
    if x is None:
        return "—"
    return _sd.fmt_html(x, 5, unit)


def _cells(values: Sequence[Any], units: Sequence[str] | None = None, scale: float = 0.0,
           round_off: float = ROUND_OFF) -> list[str]:
    """Cells of a vector whose entries of one unit are compared: round-off next to the largest is "≈ 0".

    ``scale``: a size the entries are compared with as well (e.g. the stroke for actuator displacements);
    ``round_off``: the fraction of it that is round-off.
    """
    units = list(units) if units is not None else [""] * len(values)
    v = np.array([np.nan if x is None else float(x) for x in values])
    out = []
    for i, x in enumerate(v):
        same = [abs(y) for y, u in zip(v, units) if u == units[i] and np.isfinite(y)]
        ref = max(same + [scale]) if same else scale
        if np.isfinite(x) and x != 0 and abs(x) <= round_off * ref:
            out.append(f'<span title="{x:.3e} {html.escape(units[i])}">≈ 0</span>')
        else:
            out.append(fmt(None if not np.isfinite(x) else x, units[i] if units[i] else ""))
    return out


def _scroll(table_html: str) -> str:
    return f'<div class="sk-scroll" style="overflow-x:auto;max-width:100%">{table_html}</div>'


def _e(s: Any) -> str:
    return html.escape(str(s))


def _table(head: Sequence[str], rows: Iterable[Sequence[str]], caption: str = "", cls: str = "") -> str:
    out = [f'<table class="sk-table {cls}">']
    if caption:
        out.append(f"<caption>{caption}</caption>")
    if any(head):
        out.append("<thead><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr></thead>")
    out.append("<tbody>")
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>")
    out.append("</tbody></table>")
    return _scroll("".join(out))


def matrix_html(M: Any, which: str = "stiffness", caption: str = "") -> str:
    """A stiffness (rows: loads, columns: displacements) or compliance matrix with the unit of every entry."""
    if M is None:
        return f"<p><em>{_e(caption)}: does not exist (the stiffness is singular).</em></p>"
    return _sd.matrix(np.asarray(M, float), kind=which, digits=5, caption=caption)._repr_html_()


def vector_table(head: Sequence[str], rows: Iterable[Sequence[Any]], caption: str = "") -> str:
    return _table([_e(h) for h in head], ([c if isinstance(c, str) else fmt(c) for c in r] for r in rows),
                  _e(caption))


def kv_table(pairs: Iterable[tuple[str, Any]], caption: str = "", raw: bool = False) -> str:
    """Key-value rows; ``raw``: the values are HTML already (formatted numbers), else they are escaped."""
    return _table(["", ""], ([f"<b>{_sd.label_html(k)}</b>", v if raw else _e(v)] for k, v in pairs), _e(caption),
                  "sk-kv")


def show(html_text: str) -> None:
    """Display an HTML string in the notebook."""
    from IPython.display import HTML, display
    display(HTML(html_text))


def header_html(desc: dict, source: str, sha256: str) -> str:
    rows = [("mechanism", desc["name"]), ("kind", desc["kind"]), ("description file", source),
            ("sha256 of the file", sha256)]
    body = f"<p>{_e(desc['description'])}</p>" if desc.get("description") else ""
    return body + kv_table(rows)


def footer_html(source: str, sha256: str) -> str:
    import matplotlib
    import scipy
    from .. import __version__
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    return (f'<footer class="sk-footer">Report by stiffkit {_e(__version__)} '
            f"(Python {_e(platform.python_version())}, numpy {_e(np.__version__)}, "
            f"scipy {_e(scipy.__version__)}, matplotlib {_e(matplotlib.__version__)}) on {_e(now)} "
            f"from <code>{_e(source)}</code>, sha256 <code>{_e(sha256)}</code>.</footer>")


def eigen_html(eig: dict, n: int, caption: str = "Eigenvalues and eigenvectors of K (SI units)") -> str:
    _, _, dl, du = LABELS[n]
    V = np.asarray(eig["vectors"])
    head = ["", "eigenvalue"] + [f"{a} ({b})" for a, b in zip(dl, du)]
    vals = _cells(eig["values"])
    rows = [[f"<b>{i + 1}</b>", vals[i]] + _cells(V[:, i]) for i in range(n)]
    return _table([_e(h) for h in head], rows, _e(caption))


def _twist_cells(t: Sequence[Any], units: Sequence[str], length: float | None) -> list[str]:
    """Cells of a twist; with ``length`` (m) translations and rotations are compared across units.

    A rotation ``θ`` moves a point ``length`` away by ``length θ``: a translation below
    :data:`.analysis.ROUND_OFF_COMPONENT` of ``max(|δp|, length |δθ|)`` (and a rotation below that over
    ``length``) is "≈ 0", also where every rotation of the twist is round-off (a pure translation under a
    pure force: C w carries the condition number of K times the machine epsilon).
    """
    from .analysis import ROUND_OFF_COMPONENT
    if length is None or any(x is None for x in t):
        return _cells(t, units)
    k = sum(1 for u in units if u == "m")
    v = np.asarray(t, float)
    ref = max(float(np.abs(v[:k]).max(initial=0.0)), length * float(np.abs(v[k:]).max(initial=0.0)))
    return (_cells(list(v[:k]), units[:k], ref, ROUND_OFF_COMPONENT)
            + _cells(list(v[k:]), units[k:], ref / length, ROUND_OFF_COMPONENT))


def deflection_html(defl: list[dict], n: int, caption: str = "Deflections of the reference point",
                    length: float | None = None) -> str:
    """The load cases and the deflections they cause; ``length``: a size of the mechanism (m), see ``_twist_cells``."""
    if not defl:
        return "<p><em>No load cases given (key <code>loads</code>).</em></p>"
    ll, lu, dl, du = LABELS[n]
    head = ["load case"] + [f"{a} ({b})" for a, b in zip(ll, lu)] + [f"{a} ({b})" for a, b in zip(dl, du)] + ["note"]
    rows = []
    for d in defl:
        t = d["twist"] if d["twist"] is not None else [None] * n
        rows.append([_e(d["name"])] + _cells(d["wrench"], lu) + _twist_cells(t, list(du), length) + [_e(d["note"])])
    return _table([_e(h) for h in head], rows, _e(caption))


def _signed(v: float, digits: int, style: str) -> str:
    """``+0.1234`` / ``-0.5``; a value that rounds to zero is ``0`` (never ``-0.0000``)."""
    s = f"{v:+.{digits}{style}}"
    return "0" if float(s) == 0 else s


def eigenscrew_html(es: dict | None, length: float | None = None) -> str:
    """The six eigenscrew springs; ``length`` (m): a point coordinate below round-off of it is "≈ 0"."""
    if es is None:
        return "<p><em>No eigenscrew decomposition: the stiffness is not positive definite.</em></p>"
    head = ["spring", "eigenstiffness λ (N)", "pitch h (m)", "spring constant k (N/m)", "axis direction n",
            "nearest point r (m)"]
    rows = []
    size = max([abs(float(x)) for row in es["point"] for x in row] + [length or 0.0])

    def coordinate(v: float) -> str:
        if v != 0 and abs(v) <= ROUND_OFF * size:
            return f'<span title="{v:.3e} m">≈ 0</span>'
        return _sd.fmt(v, 4, sign=True)
    for i in range(6):
        n = ", ".join(_signed(v, 4, "f") for v in es["direction"][i])
        r = ", ".join(coordinate(v) for v in es["point"][i])
        rows.append([f"s{i + 1}", fmt(es["eigenstiffness"][i]), fmt(es["pitch"][i]),
                     fmt(es["spring_constant"][i]), f"({n})", f"({r})"])
    return _table([_e(h) for h in head], rows, "Eigenscrew springs (Li &amp; Xu eqs. (24)-(28))")


def show_results(results: dict) -> None:
    """Attach the results as a JSON output (read back by :func:`stiffkit.report.execute.read_results`).

    ``environment`` is added: the interpreter and the stiffkit package that computed them (kept out
    of the page, which shows no machine paths).
    """
    from IPython.display import display
    from .. import __file__ as package
    from .analysis import jsonable
    results = dict(results, environment={"python": sys.executable, "stiffkit": package})
    display({"application/json": jsonable(results), "text/plain": "(machine-readable results)"},
            raw=True, metadata={"application/json": {"stiffkit-report-results": True}})


def warnings_html(warnings: list[dict]) -> str:
    """The plausibility warnings (``plausibility``) as a box at the top of the report."""
    if not warnings:
        return ('<p class="sk-ok">No plausibility warning (units, link lengths and sections, identical arms, '
                "conditioning, size of the deflections: see <code>stiffkit.report.plausibility</code>).</p>")
    items = "".join(f"<li><code>{_e(w['path'] or '(file)')}</code>: {_e(w['message'])}</li>" for w in warnings)
    n = len(warnings)
    return (f'<div class="sk-warnings" style="border:1px solid #d9822b;background:#fff8ef;padding:.4em 1em">'
            f"<b>{n} plausibility warning{'s' if n != 1 else ''}</b> (the input is valid, but check it):"
            f"<ul>{items}</ul></div>")


def source_html(text: str, source: str) -> str:
    """The description file as given, in the user's own units."""
    if not text:
        return ""
    return (f"<details open><summary>The description file <code>{_e(source)}</code> as given (your units; "
            f"the tables below are in SI)</summary><pre>{_e(text)}</pre></details>")


def conditioning_html(c: dict | None, n_t: int) -> str:
    """The conditioning indices of :func:`.analysis.conditioning`, with their meaning."""
    if not c:
        return ""
    axes = "x, y" if n_t == 2 else "x, y, z"
    if c.get("translational") is None:
        t = ("— (a pure force at the reference point meets no stiffness in some direction)")
        kmin = "—"
    else:
        t = _sd.fmt_html(c["translational"], 4)
        d = ", ".join(_signed(v, 3, "f") for v in c["k_min_direction"])
        kmin = f"{fmt(c['k_min'], 'N/m')} along ({d}) ({axes}); largest {fmt(c['k_max'], 'N/m')}"
    sc = "∞ (singular)" if c["scaled"] is None else _sd.fmt_html(c["scaled"], 3)
    rows = [("translational conditioning κ_t", t),
            ("stiffness under a pure force", kmin),
            ("condition number of K scaled to a unit diagonal", sc)]
    return (kv_table(rows, "Conditioning", raw=True)
            + "<p>κ<sub>t</sub> is the ratio of the largest to the smallest stiffness of the reference point under "
              "pure forces (the moment left free): 1 means equally stiff in every direction, 10 that the point "
              "yields ten times more one way than another.  The scaled condition number does not depend on the "
              "units; above 10<sup>10</sup> K is near-singular and its inverse is sensitive to round-off.</p>")


def internal_html(internal: list[dict] | None, n: int) -> str:
    """Per load case: the load of every joint, the loads and the largest bending stress of every link."""
    if not internal:
        return "<p><em>No load cases given (key <code>loads</code>).</em></p>"
    spatial = n == 6
    parts = []
    for case in internal:
        parts.append(f"<h3>{_e(case['name'])}</h3>")
        if case["arms"] is None:
            parts.append("<p><em>No static equilibrium under this load (it drives a free motion): no internal "
                         "loads.</em></p>")
            continue
        jrows, lrows = [], []
        for a in case["arms"]:
            for j in a["joints"]:
                kind = j["kind"] + (f" {j['type']}" if spatial else "")
                load = _cells([j["load"]], [j["unit"]])[0] if j["kind"] != "passive" else \
                    (_cells([j["load"]], [j["unit"]])[0] if abs(j["load"]) > 0 else "0")
                motion = "—" if j["motion"] is None else fmt(j["motion"], j["motion_unit"])
                jrows.append([f"arm {a['arm'] + 1}, joint {j['index'] + 1}", _e(kind), load, motion])
            for l in a["links"]:
                sec = "rigid" if l["section"] is None else _e(l["section"])
                stress = fmt(l["bending_stress"] / 1e6, "MPa") if l["bending_stress"] is not None else \
                    ("—" if l["section"] is None else "— (outer fibre unknown: give height and width / diameter)")
                axial = fmt(l["axial_stress"] / 1e6, "MPa") if l["axial_stress"] is not None else "—"
                if spatial:
                    lrows.append([f"arm {a['arm'] + 1}, link {l['index'] + 1}", sec, fmt(l["length"], "m"),
                                  fmt(l["axial"], "N"), fmt(l["shear"], "N"), fmt(l["torsion_max"], "N·m"),
                                  fmt(l["bending_max"], "N·m"), stress, axial])
                else:
                    lrows.append([f"arm {a['arm'] + 1}, link {l['index'] + 1}", sec, fmt(l["length"], "m"),
                                  fmt(l["axial"], "N"), fmt(l["shear"], "N"), fmt(l["moment_start"], "N·m"),
                                  fmt(l["moment_end"], "N·m"), stress, axial])
        parts.append(_table(["joint", "kind", "load", "joint motion"], jrows,
                            "Joint loads (moment about a revolute axis, force along a prismatic one)"))
        if spatial:
            head = ["link", "section", "length", "axial force N", "shear |V|", "largest torsion", "largest bending "
                    "moment", "largest bending stress", "axial stress N/A"]
        else:
            head = ["link", "section", "length", "axial force N", "shear V", "moment at the base end",
                    "moment at the plate end", "largest bending stress", "axial stress N/A"]
        parts.append(_table([_e(h) for h in head], lrows, "Link loads (N &gt; 0: tension; moments about z at "
                            "each end)" if not spatial else "Link loads (N &gt; 0: tension)"))
    return "".join(parts)


def puu_internal_html(res: dict) -> str:
    """Per pose and load case of a 3-PUU report: actuator, leg and U-joint loads (:mod:`.puu_loads`)."""
    if not any(r.get("internal") for r in res["poses"]):
        return "<p><em>No load cases given (key <code>loads</code>).</em></p>"
    parts = []
    for i, r in enumerate(res["poses"]):
        for case in r["internal"]:
            parts.append(f"<h3>Pose {i + 1}, {_e(case['name'])}</h3>")
            if case["legs"] is None:
                parts.append("<p><em>No static equilibrium under this load: no leg loads.</em></p>")
                continue
            ms = case["moment_scale"]
            rows, ends, joints = [], [], []
            for g in case["legs"]:
                n = g["leg"] + 1
                M, T, Mb = _cells([g["couple"], g["torsion"], g["bending_max"]], ["N·m"] * 3, ms)
                # the stress of a round-off bending moment is round-off as well
                sb = "—" if g.get("bending_stress") is None else \
                    (f'<span title="{g["bending_stress"]:.3e} Pa">≈ 0</span>' if Mb.startswith("<span")
                     else fmt(g["bending_stress"] / 1e6, "MPa"))
                rows.append([f"leg {n}", fmt(g["actuator_force"], "N"), fmt(g["actuator_deflection"], "m"),
                             fmt(g["axial"], "N"), fmt(g["axial_stress"] / 1e6, "MPa"), M, T, Mb,
                             sb,
                             # a round-off couple twists the leg by round-off
                             f'<span title="{g["twist"]:.3e} rad">≈ 0</span>' if M.startswith("<span")
                             else fmt(g["twist"], "rad")])
                vals = _cells(g["force"], ["N"] * 3) + _cells(g["moment"], ["N·m"] * 3, ms)
                ends += [[f"leg {n}, slider end C<sub>{n}</sub>"] + vals, [f"leg {n}, platform end B<sub>{n}</sub>"] + vals]
                um = _cells(g["ujoint_moments"], ["N·m"] * 4, ms)
                rail = float(np.linalg.norm(g["rail_force"]))
                joints += [[f"leg {n}, P (actuated, along the rail)", fmt(g["actuator_force"], "N") + " along h",
                            fmt(rail, "N") + " across the rail, and the couple"],
                           [f"leg {n}, U at the slider (s<sub>2</sub>, s<sub>3</sub>)", f"{um[0]}, {um[1]}",
                            "the force N k and the couple M r"],
                           [f"leg {n}, U at the platform (s<sub>4</sub>, s<sub>5</sub>)", f"{um[2]}, {um[3]}",
                            "the force N k and the couple M r"]]
            parts.append(_table(["leg", "actuator force τ<sub>a</sub>", "drive + leg deflection", "axial force N",
                                 "axial stress N/A", "couple M about r", "torsion T", "largest bending moment",
                                 "largest bending stress", "leg twist"], rows,
                                "Legs (N &gt; 0: tension; moments constant along the leg; " + _leg_stress_note(case)
                                + ")"))
            parts.append(_table(["", "f<sub>x</sub>", "f<sub>y</sub>", "f<sub>z</sub>", "m<sub>x</sub>",
                                 "m<sub>y</sub>", "m<sub>z</sub>"], ends,
                                "Force and moment at each end of each leg (of the part towards the platform on "
                                "the part towards the base; base-frame axes)"))
            parts.append(_table(["joint", "load about / along its axes", "what else it carries"], joints,
                                "Joint loads (a passive joint carries no load about its own axes)"))
            parts.append(f"<p>The legs carry J<sup>T</sup>τ = ({', '.join(_cells(case['wrench'], ['N'] * 3 + ['N·m'] * 3, ms))}): "
                         f"the load case, to a relative {_sd.fmt_html(case['residual'], 2)} (round-off).</p>")
    return "".join(parts)


def _leg_stress_note(case: dict) -> str:
    """The caption's word on the bending stress of the legs (:func:`.puu_loads.round_leg_section`)."""
    sec = case.get("section")
    if sec is None:
        return ("no bending stress: the model gives the leg section by A and I<sub>p</sub>, no outer fibre; "
                "give <code>parameters.leg_diameter</code> for it")
    d, di = sec["diameter"], sec["inner_diameter"]
    if di ** 4 < 1e-3 * d ** 4:
        # an inner diameter this small is the rounding of the data's A (Li & Xu's 2.01e-4 m² is a 16 mm bar to
        # three digits: 0.28 mm "inside"): the leg is a solid bar, and I differs from the bar's by < 0.1 %
        tube = (f"a solid round bar: A is πd²/4 to {_sd.fmt_html((di / d) ** 2 * 100, 1)} %" if di > 0
                else "a solid round bar")
    else:
        tube = f"a tube of area A, inner diameter {fmt(di * 1e3, 'mm')}"
    return (f"bending stress M<sub>b</sub> (d/2) / I at the outer fibre of the round leg, d = "
            f"{fmt(d * 1e3, 'mm')} ({tube}), I = {fmt(sec['I'], 'm⁴')}")


def _percent(x: float | None, sign: bool = True) -> str:
    return "—" if x is None else f"{_sd.fmt(100.0 * x, 3, sign=sign)} %"


def loaded_html(ld: dict | None, kind: str = "planar") -> str:
    """The loaded case (:func:`.analysis.loaded_case`): deformed next to linear displacement, K_T next to K.

    Planar (3-vectors, 3x3) or puu3 (6-vectors, twist (translation, rotation), wrench (force, moment),
    6x6, with the pose and no beam elements); ``kind`` only chooses the example of the note shown when
    ``ld`` is None.
    """
    if ld is None:
        example = ("load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], pose: home}" if kind == "puu3" else
                   "load: {wrench: [0 N, -2 kN, 0 N*m]}")
        return f"<p><em>No loaded case given (key <code>load</code>, e.g. <code>{example}</code>).</em></p>"
    n = len(ld["wrench"])
    ll, lu, dl, du = LABELS[n]
    lab = _sd.label_html
    w = ", ".join(f"{lab(a)} = {fmt(v, u)}" for a, v, u in zip(ll, ld["wrench"], lu))
    if ld["limit_factor"] is not None:
        limit = (f"{_sd.fmt_html(ld['limit_factor'], 4)} × the load (the first limit point: the tangent "
                 "stiffness stops being positive definite)")
    elif ld["status"] == "ok" and ld["limit_search"] is not None:
        limit = f"none up to {_sd.fmt_html(ld['limit_search'], 3)} × the load"
    else:
        limit = "not searched"
    rows = [("load at P", w)]
    if ld.get("pose") is not None:
        rows.append(("pose of P (unloaded)", "(" + ", ".join(_cells(ld["pose"], ["m"] * 3)) + ")"))
    if ld.get("elements") is not None:
        rows.append(("beam elements per flexible link", str(ld["elements"])))
    rows += [("Newton iterations", "—" if ld["iterations"] is None else str(ld["iterations"])),
             ("limit-load factor", limit)]
    parts = [kv_table(rows, "The loaded case", raw=True)]
    if ld["status"] != "ok":
        parts.append(f'<p class="sk-warnings" style="border:1px solid #d9822b;background:#fff8ef;padding:.4em 1em">'
                     f"<b>{_e(ld['reason'][:1].upper() + ld['reason'][1:])}.</b> The linear result above stands "
                     "alone; there is no tangent stiffness at this load.</p>")
        return "".join(parts)
    head = [""] + [lab(f"{a} ({b})") for a, b in zip(dl, du)]
    lin = ld["linear"] if ld["linear"] is not None else [None] * n
    drows = [["<b>linear, C w</b>"] + _cells(lin, du), ["<b>deformed equilibrium</b>"] + _cells(ld["deformed"], du),
             ["<b>relative difference</b>"] + [_percent(x) for x in (ld["component_difference"] or [None] * n)]]
    parts.append(_table(head, drows, "Displacement of P: linear and under load"))
    parts.append('<div style="display:flex;flex-wrap:wrap;gap:1.5em">'
                 f'<div>{matrix_html(ld["stiffness"], "stiffness", "Linear stiffness K")}</div>'
                 f'<div>{matrix_html(ld["tangent"], "stiffness", "Tangent stiffness K_T under the load")}</div>'
                 "</div>")
    K, KT = np.asarray(ld["stiffness"], float), np.asarray(ld["tangent"], float)
    diag = ", ".join(f"{lab(a)}: {_percent((KT[i, i] - K[i, i]) / K[i, i]) if K[i, i] else '—'}"
                     for i, a in enumerate(dl))
    lam = ld["stiffness_ratios"]
    ratios = "— (K is not positive definite)" if lam is None else \
        (f"{_sd.fmt_html(lam[0], 4)} to {_sd.fmt_html(lam[-1], 4)}; largest change "
         f"{_percent(ld['stiffness_difference'], sign=False)}")
    rows = [("displacement difference (norm, below)", _percent(ld["displacement_difference"], sign=False)),
            ("stiffness ratios K_T / K (generalised eigenvalues)", ratios),
            ("diagonal entries, K_T vs K", diag)]
    parts.append(kv_table(rows, "How far the linear result holds", raw=True))
    if n == 3:
        norm = "√(x² + y² + (Lθ)²)"
        what = "the extent of the mechanism"
        cause = "(compressed members)"
    else:
        norm = "√(x² + y² + z² + L²(θ<sub>x</sub>² + θ<sub>y</sub>² + θ<sub>z</sub>²))"
        what = "the leg length l"
        cause = "(the forces of the joint-space springs under the changed geometry)"
    parts.append(f"<p>The displacement difference is ‖d − d<sub>lin</sub>‖ / ‖d<sub>lin</sub>‖ in the norm "
                 f"{norm} with L = {fmt(ld['size'], 'm')}, {what} (unit-free); a relative difference per "
                 "component is left out (—) where the linear component is zero or round-off.  A stiffness ratio "
                 "λ solves K<sub>T</sub> v = λ K v: the loaded over "
                 "the linear stiffness along the displacement direction v, whatever the units; λ &lt; 1 softens "
                 f"{cause}, λ &gt; 1 stiffens.  More than 5 % is reported as a plausibility warning "
                 "at the top of the page.</p>")
    return "".join(parts)


# ----------------------------------------------------------------------------- kind-specific pieces
def singular_html(res: dict) -> str:
    """A note on the free motions when the stiffness is singular (empty otherwise)."""
    if res.get("compliance") is not None:
        return ""
    n = len(res["stiffness"])
    _, _, dl, du = LABELS[n]
    rows = [[f"{i + 1}"] + [fmt(v) for v in f] for i, f in enumerate(res["eigen"]["free_motions"])]
    return (f"<p><b>The stiffness is singular</b> ({_e(res.get('singular', ''))}): the plate can move "
            "freely along the directions below (unit eigenvectors of K with eigenvalue 0), so there is no "
            "compliance matrix.</p>"
            + _table(["free motion"] + [_e(f"{a} ({b})") for a, b in zip(dl, du)], rows))


def ellipse_html(res: dict) -> str:
    e = res.get("ellipse")
    if e is None:
        free = (res.get("eigen") or {}).get("free_motions") or []
        where = ""
        if free:      # the free motion that moves P most (a rotation about P does not)
            v = np.asarray(max(free, key=lambda f: float(np.hypot(f[0], f[1]))), float)
            where = f" along ({_signed(v[0], 3, 'f')}, {_signed(v[1], 3, 'f')}, {_signed(v[2], 3, 'f')}) in (x, y, θ)"
        return ("<p><em>No compliance ellipse: a pure force at P meets no stiffness in some direction (the plate "
                f"moves freely{where}).  A load case that does no work on that free motion still has a "
                "deflection (the minimum-norm one in the table below); one that does has no equilibrium."
                "</em></p>")
    V = np.asarray(e["directions"])
    rows = [[name, fmt(e["semi_axes"][i], "m/N"), fmt(1.0 / e["semi_axes"][i], "N/m"),
             f"({V[0, i]:+.4f}, {V[1, i]:+.4f})"] for i, name in enumerate(("major", "minor"))]
    return _table(["axis", "compliance (semi-axis)", "stiffness under a pure force", "direction (x, y)"], rows,
                  f"Compliance ellipse of P: major axis at {e['angle_deg']:.4g}° from x")


def puu_parameters_html(desc: dict) -> str:
    import math
    p = desc["parameters"]
    deg = {"alpha", "theta", "cone"}
    from .schema import PUU3_PARAMETERS
    from .units import DIMENSIONS
    rows = []
    for k, v in p.items():
        if k in deg:
            rows.append((k, _e(_sd.fmt(math.degrees(v), 6, "deg"))))
        elif isinstance(v, str):
            rows.append((k, _e(v)))
        else:
            q = PUU3_PARAMETERS[k][0]
            unit = DIMENSIONS[q][1].replace("*", "·").replace("^2", "²").replace("^4", "⁴") if q != "dimensionless" else ""
            rows.append((k, fmt(v, unit)))
    return kv_table(rows, "PUU3 parameters (SI; angles in degrees)", raw=True)


def show_puu_poses(res: dict, desc: dict | None = None) -> None:
    stroke = desc["parameters"]["stroke"] if desc else 0.0
    size = float(np.linalg.norm(res["home"])) or None     # base centre to the platform at home (m)
    for i, r in enumerate(res["poses"]):
        p = np.round(np.asarray(r["pose"]) * 1e3, 9) + 0.0
        show(f"<h3>Pose {i + 1}: P = ({_sd.fmt(p[0], 4)}, {_sd.fmt(p[1], 4)}, {_sd.fmt(p[2], 4)}) mm</h3>"
             + _table(["", "d_1 (m)", "d_2 (m)", "d_3 (m)"],
                      [["actuator displacements"] + _cells(r["d"], ["m"] * 3, stroke)]))
        show(matrix_html(r["stiffness"], "stiffness", f"Stiffness K at pose {i + 1}"))
        show(matrix_html(r["compliance"], "compliance", f"Compliance C = K⁻¹ at pose {i + 1}"))
        show(singular_html(r))
        show(conditioning_html(r["conditioning"], 3))
        show(eigen_html(r["eigen"], 6, f"Eigenvalues and eigenvectors of K at pose {i + 1} (SI units)"))
        show(eigenscrew_html(r["eigenscrews"], size))
        show(deflection_html(r["deflections"], 6, f"Deflections of P at pose {i + 1}", size))


def global_html(res: dict) -> str:
    w = res.get("workspace")
    if w is None:
        return "<p><em>No usable workspace asked for (<code>workspace: false</code>).</em></p>"
    n = round(w["edge"] / w["step"]) + 1
    rows = [("usable cube", f"edge {w['edge'] * 1e3:.4g} mm centred at home, step {w['step'] * 1e3:.4g} mm "
                            f"({n}³ = {w['points']} poses)"),
            ("reachable poses", f"{w['reachable']} of {w['points']}"),
            ("matrix", w["variant"]),
            ("global minimum stiffness", fmt(w["min"])),
            ("global maximum stiffness", fmt(w["max"]))]
    return kv_table([(k, v if k.startswith("global") else _e(v)) for k, v in rows], "Global indices (SI units)",
                    raw=True)


# the figures (a module of their own, documented there), importable from here as the template's cells call
# them (``rd.draw_*``)
from .figures import (draw_once, draw_planar, draw_planar_ellipse, draw_puu, draw_puu_maps, draw_spatial,  # noqa: E402
                      draw_springs)
