"""Tests of the plane-stress continuum model (stiffkit.fea.continuum) and the beam corrections.

The numbers asserted here are the ones the chapter (notebooks/03-finite-elements.ipynb) reports
for Case I; the full refinement study is benchmarks/bench_fea_refinement.py.
"""
import math

import numpy as np
import pytest

from stiffkit.errors import InvalidParameterError
from stiffkit.fea.continuum import link_rectangles, solve_continuum
from stiffkit.fea.corrections import beam_compliance
from stiffkit.planar import Arm, Beam, Mechanism

E = 2.0e11


def case_one(height=0.016, width=0.012, joints=math.inf, angle=0.0):
    """Fig. 5 geometry with Case I sections (reproduces Table II's 'proposed approach')."""
    c, s = math.cos(angle), math.sin(angle)
    rot = lambda p: (c * p[0] - s * p[1], s * p[0] + c * p[1])  # noqa: E731
    beam = Beam.rectangular(E, height, width)
    a1 = Arm([rot(p) for p in [(0, 0), (0.1, 0), (0.1, 0.12)]], [joints] * 3, [beam, beam])
    a2 = Arm([rot(p) for p in [(0.22, 0.02), (0.22, 0.12), (0.1, 0.12)]], [joints] * 3, [beam, beam])
    return Mechanism([a1, a2])


@pytest.fixture(scope="module")
def case1_results():
    m = case_one()
    return m, {n: solve_continuum(m, n_thick=n) for n in (4, 8, 16)}


def test_case_one_geometry_reproduces_printed_procedure():
    # Table II, "proposed approach", x 1e-7
    printed = np.array([[1.1517, 0.2056, -5.237], [0.2056, 1.5632, -12.649], [-5.237, -12.649, 322.14]])
    np.testing.assert_allclose(case_one().compliance() * 1e7, printed, rtol=5e-4)


def test_convergence_two_finest_meshes_below_half_percent(case1_results):
    _, res = case1_results
    rel = np.abs(res[8].compliance / res[16].compliance - 1)
    assert rel.max() < 0.005
    # the figures the chapter quotes for n = 8 vs 16 (all entries, %)
    assert rel.max() == pytest.approx(0.00314, abs=0.0003)
    # monotone convergence from below (a displacement-based model is too stiff)
    for i in range(3):
        assert res[4].compliance[i, i] < res[8].compliance[i, i] < res[16].compliance[i, i]


def test_compliance_is_symmetric_and_positive(case1_results):
    _, res = case1_results
    C = res[16].compliance
    assert np.abs(C - C.T).max() <= 1e-10 * np.abs(C).max()
    assert np.all(np.linalg.eigvalsh(0.5 * (C + C.T)) > 0)


def test_agreement_with_procedure_case_one(case1_results):
    m, res = case1_results
    rel = res[16].compliance / m.compliance() - 1
    # measured on n_thick = 16 (see the chapter): procedure minus 5.3 % .. plus 3.9 %
    expected = np.array([[-5.28, 3.87, -2.50], [3.87, -1.83, -0.26], [-2.50, -0.26, 1.78]]) / 100
    np.testing.assert_allclose(rel, expected, atol=0.0005)
    assert np.abs(rel).max() < 0.06


def test_boundary_point_rotation(case1_results):
    m, res = case1_results
    r = res[16]
    np.testing.assert_array_equal(r.compliance_boundary[:2], r.compliance[:2])
    rel = r.compliance_boundary[2] / m.compliance()[2] - 1
    np.testing.assert_allclose(rel, [-0.0289, -0.0042, -0.0597], atol=0.0005)
    assert len(r.params["boundary_points"]) >= 2


def test_slender_cantilever_matches_timoshenko_beam():
    L, h, b = 0.1, 0.002, 0.01
    m = Mechanism([Arm([(0, 0), (L, 0)], [math.inf, math.inf], [Beam.rectangular(E, h, b)])])
    C = solve_continuum(m, n_thick=8).compliance
    Cb = beam_compliance(m, shear=True, end=h / 4)   # rigid core of half-size h/4 at the tip
    C0 = beam_compliance(m, shear=True)              # no rigid zone
    # the core spans only half the height, so the effective rigid zone is shorter than h/4
    for i, j in [(0, 0), (1, 1), (1, 2), (2, 2)]:
        lo, hi = sorted((Cb[i, j], C0[i, j]))
        assert lo * (1 - 1.5e-3) <= C[i, j] <= hi * (1 + 1e-4), (i, j)
    np.testing.assert_allclose(C[1, 1], Cb[1, 1], rtol=1e-3)


def test_rotated_mechanism_rotates_compliance():
    a = 0.4
    C0 = solve_continuum(case_one(), n_thick=2).compliance
    C1 = solve_continuum(case_one(angle=a), n_thick=2).compliance
    R = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
    np.testing.assert_allclose(C1, R @ C0 @ R.T, rtol=1e-7, atol=1e-9 * np.abs(C0).max())


def test_corrections_reduce_to_procedure():
    m = case_one()
    np.testing.assert_allclose(beam_compliance(m), m.compliance(), rtol=1e-12, atol=0)
    # shear adds compliance, rigid zones remove some
    assert beam_compliance(m, shear=True)[0, 0] > m.compliance()[0, 0]
    assert beam_compliance(m, corner=1.0)[0, 0] < m.compliance()[0, 0]


# ---- bad input -------------------------------------------------------------------------------

def test_rigid_link_has_no_continuum_model():
    beam = Beam.rectangular(E, 0.016, 0.012)
    a1 = Arm([(0, 0), (0.1, 0), (0.1, 0.12)], [math.inf] * 3, [beam, None])
    a2 = Arm([(0.22, 0.02), (0.22, 0.12), (0.1, 0.12)], [math.inf] * 3, [beam, beam])
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[1\].*rigid link has no section"):
        solve_continuum(Mechanism([a1, a2]))


def test_beam_without_section_dimensions_is_refused():
    plain = Beam(E, 1.92e-4, 4.096e-9)
    m = Mechanism([Arm([(0, 0), (0.1, 0)], [math.inf] * 2, [plain])])
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[0\].*height/width"):
        solve_continuum(m)
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[0\]"):
        beam_compliance(m)


def test_elastic_or_passive_joint_needs_weld_joints():
    m = case_one(joints=0.0)
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.joints\[0\].*weld_joints=True"):
        solve_continuum(m)
    C = solve_continuum(m, n_thick=2, weld_joints=True).compliance
    np.testing.assert_allclose(C, solve_continuum(case_one(), n_thick=2).compliance, rtol=1e-12)


def test_oblique_links_are_refused_by_the_mesher():
    beam = Beam.rectangular(E, 0.01, 0.01)
    m = Mechanism([Arm([(0, 0), (0.1, 0), (0.15, 0.1)], [math.inf] * 3, [beam, beam])])
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[1\].*parallel or perpendicular"):
        solve_continuum(m)


@pytest.mark.parametrize("kw, name", [({"n_thick": 0}, "n_thick"), ({"n_thick": 2.5}, "n_thick"),
                                      ({"nu": 0.5}, "nu"), ({"aspect": -1}, "aspect"),
                                      ({"rigid_halfsize": 0.0}, "rigid_halfsize"),
                                      ({"rigid_halfsize": 0.5}, "rigid_halfsize")])
def test_bad_parameters(kw, name):
    with pytest.raises(InvalidParameterError, match=name):
        solve_continuum(case_one(), **kw)


def test_link_rectangles_names_and_sizes():
    rects, point, ends = link_rectangles(case_one())
    assert [r.name for r in rects] == ["arms[0].links[0]", "arms[0].links[1]",
                                       "arms[1].links[0]", "arms[1].links[1]"]
    assert [r.at_base for r in rects] == [True, False, True, False]
    np.testing.assert_allclose(point, [0.1, 0.12])
    assert len(ends) == 2


def test_top_plate_and_collinear_links_slender_limit():
    # slender links (h/L = 0.02): the continuum approaches the procedure
    h = 0.002
    b = Beam.rectangular(E, h, 0.01)
    plate = Mechanism([Arm([(0, 0), (0, 0.1)], [math.inf] * 2, [b]),
                       Arm([(0.1, 0), (0.1, 0.1)], [math.inf] * 2, [b])], point=(0.05, 0.1))
    chain = Mechanism([Arm([(0, 0), (0.05, 0), (0.1, 0), (0.1, 0.05)], [math.inf] * 4, [b, b, b])])
    for m in (plate, chain):
        Cp = m.compliance()
        C = solve_continuum(m, n_thick=4).compliance
        scale = np.abs(Cp).max()
        nz = np.abs(Cp) > 1e-9 * scale
        assert np.all(np.abs(C / np.where(nz, Cp, 1) - 1)[nz] < 0.006)
        assert np.all(np.abs(C[~nz]) < 1e-9 * scale)


def test_symbolic_section_is_refused():
    import sympy as sp

    hs = sp.Symbol("h", positive=True)
    m = Mechanism([Arm([(0, 0), (0.1, 0)], [math.inf] * 2, [Beam.rectangular(E, hs, 0.01)])])
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links\[0\]\.height.*numeric"):
        solve_continuum(m)


def test_arm_without_links_is_refused():
    b = Beam.rectangular(E, 0.01, 0.01)
    m = Mechanism([Arm([(0.1, 0)], [math.inf], []), Arm([(0, 0), (0.1, 0)], [math.inf] * 2, [b])],
                  point=(0.1, 0))
    with pytest.raises(InvalidParameterError, match=r"arms\[0\]\.links.*without links"):
        solve_continuum(m)
