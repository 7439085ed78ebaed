"""Nagai & Liu's planar example: eqs. (28)-(35), Tables II, V, VI, Table I and Fig. 6 inference.

Tolerance of the tables: every entry within 5e-4 of the matrix scale, the
scale being the largest printed entry in magnitude (the (theta, theta) term):
``|C_ij - printed_ij| / max|printed| < 5e-4`` (:func:`matrix_scale_error`).
The non-zero entries are also checked one by one to 5e-4 of themselves
(the printed numbers have 4-5 significant digits).
"""
import numpy as np
import pytest
import sympy as sp

from stiffkit.papers import nagai_liu as nl
from stiffkit.planar import Beam

S = nl.SYMBOLS
L = [S[k] for k in ("L11", "L12", "L21", "L22")]
K = [S[f"K_J{a}"] for a in ("11", "12", "13", "21", "22", "23")]
PE = nl.PRINTED_EQUATIONS


def _link_symbols():
    """Symbolic sections of links 11, 12, 21, 22 and the map C_L11a.. -> L/(EA), ..."""
    eai = {n: sp.symbols(f"E{n} A{n} I{n}", positive=True) for n in ("11", "12", "21", "22")}
    sub = {}
    for n in ("11", "12"):
        E, A, I = eai[n]
        Ln = S["L" + n]
        sub.update({S[f"C_L{n}a"]: Ln / (E * A), S[f"C_L{n}b"]: Ln**3 / (3 * E * I),
                    S[f"C_L{n}c"]: Ln**2 / (2 * E * I), S[f"C_L{n}d"]: Ln / (E * I)})
    sub.update({S["C_J11"]: 1 / K[0], S["C_J12"]: 1 / K[1], S["C_J13"]: 1 / K[2]})
    return [Beam(*eai[n]) for n in ("11", "12", "21", "22")], sub


BEAMS, SUB = _link_symbols()


def same(a, b):
    return (sp.Matrix(a) - sp.Matrix(b).subs(SUB)).applyfunc(sp.cancel) == sp.zeros(3, 3)


@pytest.fixture(scope="module")
def fig5_symbolic():
    return nl.fig5_mechanism(BEAMS, K, L)


def test_eq28_element_compliances(fig5_symbolic):
    m = fig5_symbolic
    assert m.element_compliance(0, 0) == sp.diag(0, 0, 1 / K[0])          # C*_11 = C*_J11
    assert same(m.element_compliance(0, 1), PE["28_C12"])
    assert same(m.element_compliance(0, 2), PE["28_C13"])


def test_eq29_module_compliances(fig5_symbolic):
    m = fig5_symbolic
    assert same(m.module_compliance(0, 0), PE["29_BC11"])
    assert same(m.module_compliance(0, 1), PE["29_BC12"])
    assert same(m.module_compliance(0, 2), m.element_compliance(0, 2))     # ^B C*_13 = C*_13


def test_eq30_arm_compliance_is_the_sum(fig5_symbolic):
    m = fig5_symbolic
    total = sum((m.module_compliance(0, j) for j in range(3)), sp.zeros(3, 3))
    assert (m.arm_compliance(0) - total).applyfunc(sp.cancel) == sp.zeros(3, 3)


@pytest.fixture(scope="module")
def fig5_rigid_links():
    return nl.fig5_mechanism(None, K, L)


def test_eq31_arm1_rigid_links(fig5_rigid_links):
    assert same(fig5_rigid_links.arm_stiffness(0), PE["31"])


def test_eq32_is_misprinted_and_its_correction(fig5_rigid_links):
    K2 = fig5_rigid_links.arm_stiffness(1)
    k21, k22, k23 = K[3:]
    l21, l22 = L[2:]
    corrected = sp.Matrix([[(k21 + k22) / l21**2, -k22 / (l21 * l22), 0],
                           [-k22 / (l21 * l22), (k22 + k23) / l22**2, k23 / l22],
                           [0, k23 / l22, k23]])
    assert same(K2, corrected)
    assert not same(K2, PE["32"])
    assert K[2] not in K2.free_symbols            # arm 2 cannot depend on K_J13 of arm 1


def test_eq33_passive_joints():
    m = nl.fig5_mechanism(None, [K[0], 0, 0, K[3], 0, 0], L)
    assert same(m.stiffness(), PE["33"])
    assert same(m.stiffness_by_substitution(), PE["33"])


def test_eq34_all_joints_passive():
    for links in (None, BEAMS):
        m = nl.fig5_mechanism(links, [0] * 6, L)
        assert m.stiffness() == sp.zeros(3, 3)


def test_eq35_only_link11_flexible():
    m = nl.fig5_mechanism([BEAMS[0], None, None, None], [K[0], 0, 0, K[3], 0, 0], L)
    assert same(m.stiffness(), PE["35"])


@pytest.mark.parametrize("case, table", [("I", "II"), ("IV", "V"), ("V", "VI")])
def test_tables_proposed_approach(case, table):
    C = nl.case_mechanism(case).compliance()
    printed = nl.PRINTED[table]["proposed"]
    assert np.max(nl.matrix_scale_error(C, printed)) < 5e-4
    nz = printed != 0
    np.testing.assert_allclose(C[nz], printed[nz], rtol=5e-4)
    np.testing.assert_allclose(C[~nz], 0, atol=1e-12 * np.max(np.abs(C)))


def test_table_vi_is_table_ii_mirrored():
    M = np.diag([-1.0, 1.0, -1.0])       # reflection x -> -x (theta changes sign)
    C1 = nl.case_mechanism("I").compliance()
    C5 = nl.case_mechanism("V").compliance()
    np.testing.assert_allclose(C5, M @ C1 @ M, rtol=1e-12, atol=1e-22)


@pytest.mark.parametrize("table", ["II", "V", "VI"])
def test_fig6_structures_are_unique_among_right_angle_arms(table):
    found = nl.right_angle_structures(nl.PRINTED[table]["proposed"])
    assert len(found) == 1
    expected = {"II": ("+x", "+y", "+y", "-x"), "V": ("+y", "+x", "+y", "-x"),
                "VI": ("-x", "+y", "+y", "+x")}[table]
    assert set([found[0][:2], found[0][2:4]]) == set([expected[:2], expected[2:]])


@pytest.mark.parametrize("case", ["II", "III"])
def test_table_i_sections_fit_the_fea_tables_best(case):
    ranking = nl.section_fit(case)
    assert ranking[0][:2] == nl.TABLE_I[case]
    assert ranking[0][2] < 0.05 < ranking[1][2]


@pytest.mark.parametrize("case", nl.CASES)
def test_fea_tables_within_a_few_percent(case):
    """The paper's FEA differs from the beam model by a few percent of the scale."""
    C = nl.case_mechanism(case).compliance()
    assert np.max(nl.matrix_scale_error(C, nl.PRINTED[nl.TABLE_OF_CASE[case]]["fea"])) < 0.045
