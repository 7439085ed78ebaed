"""The planar example machines of Nagai & Liu (2008) and their printed numbers.

Machines (built with :mod:`stiffkit.planar`, lengths of Table I:
``L11 = L21 = 100 mm``, ``L12 = L22 = 120 mm``, ``E = 2.0e11 Pa``):

* :func:`fig5_mechanism` -- the 2-DOF mechanism of Fig. 5 (cases I-III).  The
  figure is missing from the text; the pose is inferred from eqs. (28)-(32):
  arm 1 runs from ``O11 = (0, 0)`` along +x to ``O12 = (L11, 0)`` and then
  along +y to ``P = (L11, L12)``; arm 2 runs from ``O21 = (L11 + L22, L12 - L21)``
  along +y to ``O22 = (L11 + L22, L12)`` and then along -x to ``P``.  Joints
  11 and 21 are active, 12, 13, 22, 23 passive (eq. (33)).
* :func:`case_iv_mechanism` -- Fig. 6, case IV (inferred): two mirror-image
  arms, each a vertical link ``L_i1`` up from the base and a horizontal link
  ``L_i2`` to ``P`` (arm 2 of Fig. 5 and its mirror image about the vertical
  through ``P``); Table V's zero (x, y) and (y, theta) entries are that
  mirror symmetry.
* :func:`case_v_mechanism` -- Fig. 6, case V (inferred): Fig. 5 mirrored
  about a vertical line (``x -> -x``); Table VI is Table II with the signs of
  the (x, y) and (y, theta) entries flipped, which is exactly what the
  reflection ``diag(-1, 1, -1)`` does to a compliance matrix.
* :func:`case_mechanism` -- the machine of a case of Table I with every joint
  rigid (Section IV compares "total link compliance ... all joints rigid").

Table I sections (:data:`TABLE_I`, height = in-plane dimension, width =
out-of-plane), read column by column: I 16x12, II 4x12, III 4x6, IV 16x12,
V 16x12 mm.  The header of the extracted table is garbled (only "Case I",
"Case II" and "Case v" survive) but it has five value columns in case order;
:func:`section_fit` checks every candidate (height, width) against the
printed FEA matrices of Tables III and IV.

Printed numbers (:data:`PRINTED`, :data:`PRINTED_EQUATIONS`) are here *for
comparison only*; nothing computed by stiffkit is ever adjusted to them.
"""
from __future__ import annotations

import itertools
import math
from typing import Any, Sequence

import numpy as np
import sympy as sp

from ..checks import check_positive
from ..display import _SUP  # superscript digits (stiffkit.display's table)
from ..errors import InvalidParameterError, UnreachableError
from ..planar import Arm, Beam, Mechanism

__all__ = [
    "E", "L11", "L12", "L21", "L22", "TABLE_I", "CASES", "PRINTED", "PRINTED_NOTES",
    "PRINTED_EQUATIONS", "SYMBOLS", "section", "l_arm", "fig5_mechanism", "case_iv_mechanism",
    "case_v_mechanism", "case_mechanism", "section_fit", "right_angle_structures",
    "matrix_scale_error", "fig5_mechanism_at", "comparison", "comparison_markdown",
    "LINK_SYMBOLS", "symbolic_links", "symbolic_joints", "symbolic_lengths", "to_paper_symbols",
    "from_paper_symbols", "stiffness_in_paper_symbols", "html_table", "comparison_rows", "comparison_html",
]

#: Young's modulus of every link (Table I), Pa.
E = 2.0e11
#: Link lengths (Table I), m.
L11 = L21 = 0.100
L12 = L22 = 0.120

#: Table I, as inferred: case -> (height, width) in m (height in the plane of motion).
TABLE_I: dict[str, tuple[float, float]] = {
    "I": (0.016, 0.012),
    "II": (0.004, 0.012),
    "III": (0.004, 0.006),
    "IV": (0.016, 0.012),
    "V": (0.016, 0.012),
}
CASES = tuple(TABLE_I)

#: Which table shows which case.
TABLE_OF_CASE = {"I": "II", "II": "III", "III": "IV", "IV": "V", "V": "VI"}

_e7, _e6 = 1e-7, 1e-6
#: The compliance matrices of Tables II-VI AS PRINTED (m/N, 1/N, rad/(N m)),
#: keyed by table then "proposed" / "fea".  Tables III and IV print FEA only.
PRINTED: dict[str, dict[str, np.ndarray]] = {
    "II": {
        "proposed": np.array([[1.1517, 0.2056, -5.237],
                              [0.2056, 1.5632, -12.649],
                              [-5.237, -12.649, 322.14]]) * _e7,
        "fea": np.array([[1.1171, 0.2035, -5.193],
                         [0.2035, 1.5498, -12.555],
                         [5.212, -12.475, 316.81]]) * _e7,
    },
    "III": {
        "fea": np.array([[7.0124, 1.2544, -32.025],
                         [1.2543, 9.6805, -80.025],
                         [-31.635, -79.862, 2137.5]]) * _e6,
    },
    "IV": {
        "fea": np.array([[14.165, 2.5375, -64.008],
                         [2.5372, 19.503, -160.33],
                         [-64.725, -160.25, 4132.5]]) * _e6,
    },
    "V": {
        "proposed": np.array([[0.9614, 0.0, 4.3228],
                              [0.0, 1.3551, 0.0],
                              [4.3228, 0.0, 227.88]]) * _e7,
        "fea": np.array([[0.9622, 0.0, 4.3976],
                         [0.0, 1.3423, 0.0],
                         [4.4181, 0.0, 226.25]]) * _e7,
    },
    "VI": {
        "proposed": np.array([[1.1517, -0.2056, -5.237],
                              [-0.2056, 1.5632, 12.649],
                              [-5.237, 12.649, 322.14]]) * _e7,
        "fea": np.array([[1.1171, -0.2043, -5.179],
                         [-0.2043, 1.5546, 12.56],
                         [-5.2025, 12.579, 317.2]]) * _e7,
    },
}

#: How the printed numbers were read from the (extracted) text.
PRINTED_NOTES: dict[str, str] = {
    "II": "Exponent shown as 'x10^o' in the text; 1e-7 (as Table VI, the mirror case, and as "
          "the computed matrix shows). FEA (3,1) is printed 5.212 without a minus sign; "
          "(1,3) is -5.193 and every other table has a negative (1,3)/(3,1): a lost sign.",
    "III": "The table is scrambled in the text: the tokens 7.0124, 1.2543, -31.635 (a column), "
           "1.2544, 9.6805, -79.862, -80.025, 32.025 (sign lost), 2137.5 are placed by the "
           "symmetry pattern of Table IV; the exponent ('x10^o') is 1e-6 by comparison with "
           "Table IV.  Which of -31.635/-32.025 is (1,3) or (3,1) is uncertain.",
    "IV": "Clean.",
    "V": "Clean.",
    "VI": "Clean.",
}

#: Symbols used by the printed equations.
SYMBOLS: dict[str, sp.Symbol] = {
    name: sp.Symbol(name, positive=True) for name in (
        "L11", "L12", "L21", "L22",
        "K_J11", "K_J12", "K_J13", "K_J21", "K_J22", "K_J23",
        "C_J11", "C_J12", "C_J13",
        "C_L11a", "C_L11b", "C_L11c", "C_L11d", "C_L12a", "C_L12b", "C_L12c", "C_L12d")
}


def _printed_equations() -> dict[str, sp.Matrix]:
    s = SYMBOLS
    l11, l12, l21, l22 = s["L11"], s["L12"], s["L21"], s["L22"]
    k11, k12, k13, k21, k22, k23 = (s[f"K_J{a}"] for a in ("11", "12", "13", "21", "22", "23"))
    cj11, cj12, cj13 = s["C_J11"], s["C_J12"], s["C_J13"]
    a1, b1, c1, d1 = (s[f"C_L11{x}"] for x in "abcd")
    a2, b2, c2, d2 = (s[f"C_L12{x}"] for x in "abcd")
    return {
        "28_C12": sp.Matrix([[b1, 0, c1], [0, a1, 0], [c1, 0, d1 + cj12]]),
        "28_C13": sp.Matrix([[b2, 0, -c2], [0, a2, 0], [-c2, 0, d2 + cj13]]),
        "29_BC11": sp.Matrix([[l12**2 * cj11, -l11 * l12 * cj11, -l12 * cj11],
                              [-l11 * l12 * cj11, l11**2 * cj11, l11 * cj11],
                              [-l12 * cj11, l11 * cj11, cj11]]),
        "29_BC12": sp.Matrix([[a1 + l12**2 * (d1 + cj12), -l12 * c1, -l12 * (d1 + cj12)],
                              [-l12 * c1, b1, c1],
                              [-l12 * (d1 + cj12), c1, d1 + cj12]]),
        "31": sp.Matrix([[(k12 + k13) / l12**2, k12 / (l11 * l12), k13 / l12],
                         [k12 / (l11 * l12), (k11 + k12) / l11**2, 0],
                         [k13 / l12, 0, k13]]),
        # eq. (32) exactly as printed (K_J13 three times and a bare L22 at (2,3)).
        "32": sp.Matrix([[(k21 + k22) / l21**2, -k22 / (l21 * l22), 0],
                         [-k22 / (l21 * l22), (k22 + k13) / l22**2, l22],
                         [0, k13 / l22, k13]]),
        # eq. (33) as printed (its second row lost a 0 in typesetting).
        "33": sp.Matrix([[k21 / l21**2, 0, 0], [0, k11 / l11**2, 0], [0, 0, 0]]),
        "34": sp.zeros(3, 3),
        "35": sp.Matrix([[k21 / l21**2, 0, 0], [0, k11 / (l11**2 + k11 * b1), 0], [0, 0, 0]]),
    }


#: Printed equations (28), (29), (31)-(35) as sympy matrices, in the paper's symbols.
PRINTED_EQUATIONS: dict[str, sp.Matrix] = _printed_equations()

#: Section symbols ``(E_ij, A_ij, I_ij)`` of links 11, 12, 21, 22.
LINK_SYMBOLS: dict[str, tuple[sp.Symbol, sp.Symbol, sp.Symbol]] = {
    n: sp.symbols(f"E_{n} A_{n} I_{n}", positive=True) for n in ("11", "12", "21", "22")}


def symbolic_links() -> list[Beam]:
    """Symbolic sections ``Beam(E_ij, A_ij, I_ij)`` of links 11, 12, 21, 22."""
    return [Beam(*LINK_SYMBOLS[n]) for n in ("11", "12", "21", "22")]


def symbolic_joints() -> list[sp.Symbol]:
    """``[K_J11, K_J12, K_J13, K_J21, K_J22, K_J23]``."""
    return [SYMBOLS[f"K_J{a}"] for a in ("11", "12", "13", "21", "22", "23")]


def symbolic_lengths() -> list[sp.Symbol]:
    """``[L11, L12, L21, L22]``."""
    return [SYMBOLS[k] for k in ("L11", "L12", "L21", "L22")]


def _paper_map() -> dict:
    sub = {}
    for n, (E_, A, I) in LINK_SYMBOLS.items():
        Ln = SYMBOLS["L" + n]
        sub.update({Ln / (E_ * A): sp.Symbol(f"C_L{n}a", positive=True),
                    Ln**3 / (3 * E_ * I): sp.Symbol(f"C_L{n}b", positive=True),
                    Ln**2 / (2 * E_ * I): sp.Symbol(f"C_L{n}c", positive=True),
                    Ln / (E_ * I): sp.Symbol(f"C_L{n}d", positive=True)})
    for a in ("11", "12", "13", "21", "22", "23"):
        sub[1 / SYMBOLS[f"K_J{a}"]] = sp.Symbol(f"C_J{a}", positive=True)
    return sub


def from_paper_symbols(M: Any) -> sp.Matrix:
    """The inverse of :func:`to_paper_symbols`: ``C_L11b -> L11**3/(3 E_11 I_11)``, ``C_J11 -> 1/K_J11``.

    Use it to compare a printed equation with a derived one in terms of
    ``L``, ``E``, ``A``, ``I`` and ``K``.
    """
    return sp.Matrix(M).xreplace({v: k for k, v in _paper_map().items()})


def stiffness_in_paper_symbols(M: Any) -> sp.Matrix:
    """Write a stiffness in the paper's link compliances ``C_Lija``, ``C_Lijb`` (display only).

    ``E_ij`` and ``A_ij`` are eliminated through ``C_Lb = L^3/(3 E I)`` and
    ``C_La = L/(E A)`` and every entry is factored; joint stiffnesses stay
    ``K_Jij``.  (``C_Lc = 3 C_Lb / (2 L)`` and ``C_Ld = 3 C_Lb / L^2`` for an
    Euler-Bernoulli link, so two symbols per link suffice.)
    """
    sub = {}
    for n, (E_, A, I) in LINK_SYMBOLS.items():
        Ln = SYMBOLS["L" + n]
        a = sp.Symbol(f"C_L{n}a", positive=True)
        b = sp.Symbol(f"C_L{n}b", positive=True)
        sub[E_] = Ln**3 / (3 * I * b)
        sub[A] = 3 * I * b / (Ln**2 * a)
    return sp.Matrix(M).xreplace(sub).applyfunc(sp.factor)


def to_paper_symbols(M: Any) -> sp.Matrix:
    """Rewrite a result in the paper's names: ``L/(E A) -> C_La``, ..., ``1/K_Jij -> C_Jij``.

    For display only (entries are expanded, then the four link compliances and
    the joint compliances are substituted).
    """
    return sp.Matrix(M).applyfunc(sp.expand).subs(_paper_map())


# --------------------------------------------------------------------------- machines
def section(case: str, E_: Any = E) -> Beam:
    """The rectangular link section of a case of Table I (:data:`TABLE_I`)."""
    if case not in TABLE_I:
        raise InvalidParameterError("case", case, f"must be one of {CASES}")
    h, w = TABLE_I[case]
    return Beam.rectangular(E_, h, w)


def _unit(direction: Any, name: str) -> tuple[Any, Any]:
    table = {"+x": (1, 0), "-x": (-1, 0), "+y": (0, 1), "-y": (0, -1)}
    if isinstance(direction, str):
        if direction not in table:
            raise InvalidParameterError(name, direction, f"must be one of {sorted(table)} or an angle")
        return table[direction]
    a = float(direction)
    return (math.cos(a), math.sin(a))


def l_arm(P: Sequence[Any], first: Any, second: Any, lengths: Sequence[Any],
          joints: Sequence[Any], links: Sequence[Beam | None]) -> Arm:
    """A two-link arm that ends at ``P``: link 1 along ``first``, link 2 along ``second``.

    Parameters
    ----------
    P : (x, y)
        Position of the last joint (on the top plate), m.
    first, second : {"+x", "-x", "+y", "-y"} or float
        Direction of link 1 and link 2 (from base to plate), or an angle in rad.
    lengths : (L1, L2)
        Link lengths, m (numbers or sympy symbols).
    joints : 3 stiffnesses
    links : 2 of stiffkit.planar.Beam or None
    """
    u1, u2 = _unit(first, "first"), _unit(second, "second")
    L1, L2 = lengths
    O2 = (P[0] - L2 * u2[0], P[1] - L2 * u2[1])
    O1 = (O2[0] - L1 * u1[0], O2[1] - L1 * u1[1])
    return Arm([O1, O2, tuple(P)], list(joints), list(links))


def _joints_and_links(joints, links):
    if joints is None:
        joints = (math.inf,) * 6
    if len(joints) != 6:
        raise InvalidParameterError("joints", joints, "must hold 6 stiffnesses (K11, K12, K13, K21, K22, K23)")
    if links is None or isinstance(links, Beam):
        links = (links,) * 4
    if len(links) != 4:
        raise InvalidParameterError("links", links, "must be a Beam, None, or 4 of them (11, 12, 21, 22)")
    return list(joints), list(links)


def fig5_mechanism(links: Beam | None | Sequence[Beam | None] = None,
                   joints: Sequence[Any] | None = None,
                   lengths: Sequence[Any] = (L11, L12, L21, L22)) -> Mechanism:
    """The mechanism of Fig. 5 in the pose inferred from eqs. (28)-(32).

    Parameters
    ----------
    links : stiffkit.planar.Beam, None, or 4 of them
        Sections of links 11, 12, 21, 22 (one Beam for all; ``None`` rigid).
    joints : 6 stiffnesses, optional
        ``(K_J11, K_J12, K_J13, K_J21, K_J22, K_J23)``; default all rigid
        (the setting of Tables II-VI).  Fig. 5 itself has joints 11 and 21
        active and the other four passive (0).
    lengths : (L11, L12, L21, L22)
        m, numbers or sympy symbols.

    Returns
    -------
    stiffkit.planar.Mechanism
        Reference point ``P = (L11, L12)`` (``Sigma_T``), base at ``O11 = (0, 0)``.
    """
    joints, links = _joints_and_links(joints, links)
    l11, l12, l21, l22 = lengths
    for nm, v in zip(("L11", "L12", "L21", "L22"), lengths):
        check_positive(nm, v)
    P = (l11, l12)
    arm1 = l_arm(P, "+x", "+y", (l11, l12), joints[:3], links[:2])
    arm2 = l_arm(P, "+y", "-x", (l21, l22), joints[3:], links[2:])
    return Mechanism([arm1, arm2], P)


def case_iv_mechanism(links: Beam | None | Sequence[Beam | None] = None,
                      joints: Sequence[Any] | None = None,
                      lengths: Sequence[Any] = (L11, L12, L21, L22)) -> Mechanism:
    """Case IV (Fig. 6, inferred): two mirror-image arms, each vertical then horizontal to P.

    Arm 1 rises along +y by ``L11`` and then runs along +x by ``L12`` to
    ``P``; arm 2 rises along +y by ``L21`` and runs along -x by ``L22`` to
    ``P``.  Base of arm 1 at the origin.
    """
    joints, links = _joints_and_links(joints, links)
    l11, l12, l21, l22 = lengths
    P = (l12, l11)
    arm1 = l_arm(P, "+y", "+x", (l11, l12), joints[:3], links[:2])
    arm2 = l_arm(P, "+y", "-x", (l21, l22), joints[3:], links[2:])
    return Mechanism([arm1, arm2], P)


def case_v_mechanism(links: Beam | None | Sequence[Beam | None] = None,
                     joints: Sequence[Any] | None = None,
                     lengths: Sequence[Any] = (L11, L12, L21, L22)) -> Mechanism:
    """Case V (Fig. 6, inferred): the Fig. 5 mechanism mirrored about a vertical line.

    Arm 1 runs along -x by ``L11`` and along +y by ``L12`` to ``P``; arm 2
    along +y by ``L21`` and along +x by ``L22``.  Base of arm 1 at the origin.
    """
    joints, links = _joints_and_links(joints, links)
    l11, l12, l21, l22 = lengths
    P = (-l11, l12)
    arm1 = l_arm(P, "-x", "+y", (l11, l12), joints[:3], links[:2])
    arm2 = l_arm(P, "+y", "+x", (l21, l22), joints[3:], links[2:])
    return Mechanism([arm1, arm2], P)


def case_mechanism(case: str, joints: Sequence[Any] | None = None) -> Mechanism:
    """The machine of a case of Table I with its section; joints rigid unless given."""
    beam = section(case)
    if case in ("I", "II", "III"):
        return fig5_mechanism(beam, joints)
    if case == "IV":
        return case_iv_mechanism(beam, joints)
    return case_v_mechanism(beam, joints)


# --------------------------------------------------------------------------- inference
def matrix_scale_error(computed: Any, printed: Any) -> np.ndarray:
    """Entry-wise error ``|computed - printed| / max|printed|`` (relative to the matrix scale).

    The scale is the largest entry in magnitude of the printed matrix (its
    (theta, theta) entry here); a relative error per entry would blow up on
    the small coupling terms and on the printed zeros.
    """
    c = np.asarray(computed, float)
    p = np.asarray(printed, float)
    return np.abs(c - p) / np.max(np.abs(p))


def section_fit(case: str, candidates: Sequence[tuple[float, float]] | None = None
                ) -> list[tuple[float, float, float, float]]:
    """Rank candidate sections of a case against its printed FEA matrix.

    Parameters
    ----------
    case : str
        "I" ... "V".
    candidates : sequence of (height, width), m, optional
        Default: every ordered pair of the dimensions that appear in Table I
        (4, 6, 12, 16 mm).

    Returns
    -------
    list of (height, width, max scale error, max entry relative error)
        Sorted best first.  The entry error of an entry is
        ``|computed - FEA| / |FEA|`` over the non-zero printed entries.
    """
    if candidates is None:
        dims = (0.004, 0.006, 0.012, 0.016)
        candidates = list(itertools.product(dims, dims))
    printed = PRINTED[TABLE_OF_CASE[case]]["fea"]
    build = {"IV": case_iv_mechanism, "V": case_v_mechanism}.get(case, fig5_mechanism)
    rows = []
    for h, w in candidates:
        C = build(Beam.rectangular(E, h, w)).compliance()
        mask = printed != 0
        rel = np.max(np.abs(C - printed)[mask] / np.abs(printed)[mask])
        rows.append((h, w, float(np.max(matrix_scale_error(C, printed))), float(rel)))
    rows.sort(key=lambda r: r[2])
    return rows


def right_angle_structures(printed: Any, beam: Beam | None = None,
                           lengths: Sequence[float] = (L11, L12, L21, L22),
                           tol: float = 5e-4) -> list[tuple[str, str, str, str, float]]:
    """Every two-arm, two-link structure with axis-parallel links that reproduces ``printed``.

    Each arm is a link of length ``L_i1`` along one of +-x, +-y followed by a
    perpendicular link ``L_i2`` to the common point ``P``; all joints rigid.

    Returns
    -------
    list of (arm1 first, arm1 second, arm2 first, arm2 second, max scale error)
        The structures whose compliance matches ``printed`` within ``tol``
        (relative to the largest printed entry).
    """
    beam = section("I") if beam is None else beam
    dirs = ("+x", "-x", "+y", "-y")
    perp = {d: [e for e in dirs if e[1] != d[1]] for d in dirs}
    out = []
    seen = set()
    for f1 in dirs:
        for s1 in perp[f1]:
            for f2 in dirs:
                for s2 in perp[f2]:
                    key = frozenset([(f1, s1), (f2, s2)])
                    if key in seen or (f1, s1) == (f2, s2):
                        continue
                    seen.add(key)
                    P = (0.0, 0.0)
                    a1 = l_arm(P, f1, s1, lengths[:2], [math.inf] * 3, [beam, beam])
                    a2 = l_arm(P, f2, s2, lengths[2:], [math.inf] * 3, [beam, beam])
                    C = Mechanism([a1, a2], P).compliance()
                    err = float(np.max(matrix_scale_error(C, printed)))
                    if err <= tol:
                        out.append((f1, s1, f2, s2, err))
    return out


# --------------------------------------------------------------------------- other poses
def _two_link_ik(base, target, L1, L2, name):
    dx, dy = target[0] - base[0], target[1] - base[1]
    r2 = dx * dx + dy * dy
    c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if not -1.0 <= c2 <= 1.0:
        raise UnreachableError(name, tuple(target), f"is out of reach of an arm of links {L1}, {L2} m")
    q2 = math.acos(c2)                      # elbow as in Fig. 5 (+90 deg at the nominal pose)
    q1 = math.atan2(dy, dx) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
    return (base[0] + L1 * math.cos(q1), base[1] + L1 * math.sin(q1))


def fig5_mechanism_at(P: Sequence[float], links: Beam | None | Sequence[Beam | None] = None,
                      joints: Sequence[Any] | None = None,
                      lengths: Sequence[float] = (L11, L12, L21, L22)) -> Mechanism:
    """The Fig. 5 mechanism moved so that its plate point is at ``P`` (numeric).

    The bases stay where they are at the pose of Fig. 5 (``O11 = (0, 0)``,
    ``O21 = (L11 + L22, L12 - L21)``); each arm takes the elbow-up solution of
    Fig. 5 (relative angle +90 degrees at the nominal pose).

    Raises
    ------
    UnreachableError
        If ``P`` is out of reach of an arm.
    """
    joints, links = _joints_and_links(joints, links)
    l11, l12, l21, l22 = (float(v) for v in lengths)
    P = (float(P[0]), float(P[1]))
    B1, B2 = (0.0, 0.0), (l11 + l22, l12 - l21)
    E1 = _two_link_ik(B1, P, l11, l12, "P")
    E2 = _two_link_ik(B2, P, l21, l22, "P")
    arm1 = Arm([B1, E1, P], joints[:3], links[:2])
    arm2 = Arm([B2, E2, P], joints[3:], links[2:])
    return Mechanism([arm1, arm2], P)


# --------------------------------------------------------------------------- comparison
def comparison(case: str) -> dict[str, Any]:
    """Computed compliance of a case beside the printed matrices, with errors.

    Returns
    -------
    dict
        ``table``, ``computed`` (3x3, m/N...), ``printed`` (dict of the printed
        matrices), ``scale_error`` and ``entry_error`` (dicts of 3x3 arrays:
        ``|C - printed| / max|printed|`` and ``|C - printed| / |printed|``, NaN
        where the printed entry is 0).
    """
    table = TABLE_OF_CASE[case]
    C = case_mechanism(case).compliance()
    printed = PRINTED[table]
    scale_err, entry_err = {}, {}
    for k, M in printed.items():
        scale_err[k] = matrix_scale_error(C, M)
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.abs(C - M) / np.abs(M)
        e[M == 0] = np.nan
        entry_err[k] = e
    return dict(table=table, computed=C, printed=printed, scale_error=scale_err, entry_error=entry_err)


def html_table(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    """A plain HTML table (rendered by the book, unlike markdown tables in outputs)."""
    import html as _html
    head = "".join(f"<th>{_html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{_html.escape(str(v))}</td>" for v in r) + "</tr>"
                   for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def comparison_rows(case: str, unit: float | None = None) -> tuple[list[str], list[list[str]]]:
    """Header and rows of :func:`comparison` as strings (errors in %)."""
    r = comparison(case)
    if unit is None:
        unit = 1e-7 if case in ("I", "IV", "V") else 1e-6
    exp = int(round(math.log10(unit)))
    names = ("x", "y", "θ")
    cols = [k for k in ("proposed", "fea") if k in r["printed"]]
    header = ["entry", f"computed (×10{str(exp).translate(_SUP)})"]
    for k in cols:
        header += [f"printed {k}", f"Δ/scale {k}", f"Δ/entry {k}"]
    rows = []
    for i in range(3):
        for j in range(3):
            row = [f"C_{names[i]}{names[j]}", f"{r['computed'][i, j] / unit:.5g}"]
            for k in cols:
                ee = r["entry_error"][k][i, j]
                row += [f"{r['printed'][k][i, j] / unit:.5g}",
                        f"{100 * r['scale_error'][k][i, j]:.3f} %",
                        "—" if np.isnan(ee) else f"{100 * ee:.2f} %"]
            rows.append(row)
    return header, rows


def comparison_html(case: str, unit: float | None = None) -> str:
    """:func:`comparison` as an HTML table."""
    return html_table(*comparison_rows(case, unit))


def comparison_markdown(case: str, unit: float | None = None) -> str:
    """A markdown table: entry, computed, printed proposed, printed FEA, errors (in %)."""
    r = comparison(case)
    if unit is None:
        unit = 1e-7 if case in ("I", "IV", "V") else 1e-6
    exp = int(round(math.log10(unit)))
    names = ("x", "y", "θ")
    cols = [k for k in ("proposed", "fea") if k in r["printed"]]
    head = f"| entry | computed (×10^{exp}) | " + " | ".join(
        f"printed {k} | Δ/scale {k} | Δ/entry {k}" for k in cols) + " |"
    sep = "|" + "---|" * (2 + 3 * len(cols))
    lines = [head, sep]
    for i in range(3):
        for j in range(3):
            row = [f"C_{names[i]}{names[j]}", f"{r['computed'][i, j] / unit:.5g}"]
            for k in cols:
                pe = r["printed"][k][i, j] / unit
                ee = r["entry_error"][k][i, j]
                row += [f"{pe:.5g}", f"{100 * r['scale_error'][k][i, j]:.3f} %",
                        "—" if np.isnan(ee) else f"{100 * ee:.2f} %"]
            lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)
