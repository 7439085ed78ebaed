"""The force-redundant mechanism of Nagai & Liu §V (Fig. 7, eq. (36)): engine, joint space, PyNite."""
import math

import numpy as np
import pytest
import sympy as sp

from stiffkit import jointspace as js
from stiffkit.errors import InvalidParameterError, SingularStiffnessError, UnreachableError
from stiffkit.fea.frame import frame_stiffness, scaled_error
from stiffkit.papers import nagai_liu_redundant as nr

S = nr.SYMBOLS
LENGTHS = (S["L1"], S["L2"], S["L_T"])
ACT = (S["K_J11"], S["K_J12"], S["K_J21"], S["K_J22"])
ZERO = sp.zeros(3, 3)

#: exact poses (theta11, theta12, theta21, theta22, phi): the paper's and three others
POSES = [
    tuple(nr.PAPER_POSE[k] for k in ("theta11", "theta12", "theta21", "theta22", "phi")),
    (sp.pi / 6, sp.pi / 3, -sp.pi / 6, -sp.pi / 2, sp.pi / 4),
    (sp.atan2(4, 3), sp.pi / 2, sp.atan2(-5, 12), -sp.atan2(12, 5), sp.atan2(3, 4)),
    (sp.pi / 4, 2 * sp.pi / 3, sp.pi / 2, -sp.pi / 3, -sp.pi / 6),
]


def _diff(A, B):
    return (sp.Matrix(A) - sp.Matrix(B)).applyfunc(sp.cancel)


@pytest.fixture(scope="module")
def flexible():
    return nr.closed_form()             # flexible symbolic links, exact eq. (22), rigid limit


def test_eq36_derived_with_flexible_links_then_rigid(flexible):
    K = flexible["rigid"]
    assert _diff(K, nr.corrected_eq36()) == ZERO
    # the flexible result really depends on the sections before the limit
    assert flexible["arm_flexible"][0][0, 0].has(sp.Symbol("A_12", positive=True))


def test_eq36_every_entry_vs_printed(flexible):
    rows = {r["entry"]: r for r in nr.entry_comparison(flexible["rigid"])}
    assert set(rows) == {(1, 1), (1, 2), (1, 3), (2, 2), (2, 3), (3, 3)}
    for e in ((1, 1), (1, 2), (1, 3), (2, 2), (3, 3)):
        assert rows[e]["equal"], e
    assert not rows[(2, 3)]["equal"]
    L1, LT = S["L1"], S["L_T"]
    assert sp.cancel(rows[(2, 3)]["derived"]
                     - LT * (S["K_J11"] + S["K_J12"] - S["K_J21"] - S["K_J22"]) / (2 * L1**2)) == 0
    assert sp.cancel(rows[(2, 3)]["difference"]
                     - LT * (S["K_J12"] - S["K_J21"] - 2 * S["K_J22"]) / (2 * L1**2)) == 0
    # symmetric: the printed (3,2) is the printed (2,3)
    assert nr.PRINTED_EQ36[2, 1] == nr.PRINTED_EQ36[1, 2]


def test_printed_23_is_impossible():
    P = nr.PRINTED_EQ36
    # (a) every actuator adds k g g^T: coefficient (2,3)^2 = (2,2) * (3,3) for each actuator
    for k in ACT:
        c22, c33, c23 = (sp.diff(P[a, b], k) for a, b in ((1, 1), (2, 2), (1, 2)))
        ok = sp.cancel(c23**2 - c22 * c33) == 0
        assert ok == (k in (S["K_J11"], S["K_J22"]))       # fails for K_J12 and K_J21
        D = nr.corrected_eq36()
        d22, d33, d23 = (sp.diff(D[a, b], k) for a, b in ((1, 1), (2, 2), (1, 2)))
        assert sp.cancel(d23**2 - d22 * d33) == 0
    # (b) equal actuator stiffnesses: a y translation of P loads the two plate ends equally at
    # +-L_T/2, no moment: derived (2,3) = 0, printed L_T K / L1^2
    k = sp.Symbol("k", positive=True)
    eq = {a: k for a in ACT}
    assert nr.corrected_eq36()[1, 2].subs(eq) == 0
    assert sp.cancel(P[1, 2].subs(eq) - S["L_T"] * k / S["L1"] ** 2) == 0
    # (c) printed matrix is indefinite with only K_J12 > 0 (no spring network does that)
    num = {S["L1"]: 1, S["L2"]: 1, S["L_T"]: 1, S["K_J11"]: 0, S["K_J12"]: 1, S["K_J21"]: 0, S["K_J22"]: 0}
    assert np.linalg.eigvalsh(np.array(P.subs(num), float)).min() < -0.2
    assert np.linalg.eigvalsh(np.array(nr.corrected_eq36().subs(num), float)).min() > -1e-12


def test_paper_way_substitution_equals_exact_rigid_links():
    r = nr.closed_form(flexible=False, method="substitution")
    assert r["arm_star"][0].has(S["K_J13"]) and r["arm_star"][1].has(S["K_J23"])
    assert _diff(r["rigid"], nr.corrected_eq36()) == ZERO


@pytest.mark.parametrize("pose", POSES, ids=["paper", "pi6", "pythagorean", "pi4"])
def test_two_methods_equal_symbolically(pose):
    m = nr.fig7_mechanism(*pose, lengths=LENGTHS, joints=ACT)
    assert _diff(js.stiffness(m), m.stiffness()) == ZERO


def test_paper_pose_angles_and_geometry():
    m = nr.fig7_mechanism(**nr.PAPER_POSE, lengths=LENGTHS, joints=ACT)
    L1, L2, LT = LENGTHS
    assert m.arms[0].points == [(LT / 2 - L1, -L2), (LT / 2, -L2), (LT / 2, 0)]
    assert m.arms[1].points == [(-LT / 2 - L1, L2), (-LT / 2, L2), (-LT / 2, 0)]
    assert tuple(m.arms[0].points[0]) == nr.base_positions(LENGTHS)[0]
    a = nr.pose_angles(nr.fig7_mechanism())
    np.testing.assert_allclose([a["theta11"], a["theta12"], a["theta21"], a["theta22"], a["phi"]],
                               [0, math.pi / 2, 0, -math.pi / 2, 0], atol=1e-12)
    # relative and absolute conventions coincide at the paper's pose, not elsewhere
    rel = nr.fig7_mechanism(0.3, 1.0, 0.2, -1.2, 0.1)
    ab = nr.fig7_mechanism(0.3, 1.0, 0.2, -1.2, 0.1, convention="absolute")
    assert not np.allclose(rel.arms[0].points[0], ab.arms[0].points[0])
    np.testing.assert_allclose(nr.fig7_mechanism(convention="absolute").stiffness(),
                               nr.fig7_mechanism().stiffness())


@pytest.mark.parametrize("pose", [((0.0, 0.0), 0.0), ((0.015, -0.01), 0.3), ((-0.02, 0.02), -0.25)])
def test_engine_equals_pynite_flexible_links(pose):
    P, phi = pose
    m = nr.fig7_mechanism_at(P, phi, joints=(1.5e4, 2e4, 2.5e4, 3e4), links=nr.nominal_beam())
    assert scaled_error(m.stiffness(), frame_stiffness(m)) < 1e-9
    mr = nr.fig7_mechanism_at(P, phi, joints=(1.5e4, 2e4, 2.5e4, 3e4))
    assert scaled_error(js.stiffness(mr), frame_stiffness(mr)) < 1e-9


def test_fixed_bases_ik_returns_paper_pose():
    m = nr.fig7_mechanism_at((0.0, 0.0), 0.0)
    m0 = nr.fig7_mechanism()
    for a, b in zip(m.arms, m0.arms):
        np.testing.assert_allclose(np.array(a.points, float), np.array(b.points, float), atol=1e-14)
    with pytest.raises(UnreachableError, match="plate joint"):
        nr.fig7_mechanism_at((0.5, 0.0))


def test_singular_design_compliance_raises_stiffness_returned():
    m = nr.fig7_mechanism(lengths=(0.1, 0.12, 0.0))       # L_T = 0: plate joints at P
    K = m.stiffness()
    np.testing.assert_allclose(K[2], 0, atol=1e-6)
    with pytest.raises(SingularStiffnessError, match="singular"):
        m.compliance()
    with pytest.raises(SingularStiffnessError, match="parallel singularity"):
        js.compliance(m)
    # type II singular pose of the non-redundant variant (K_J22 = 0), engine
    m3 = nr.fig7_mechanism(0, math.pi / 2, 0, -math.pi / 2, -math.pi / 2, joints=(2e4, 2e4, 2e4, 0),
                           links=nr.nominal_beam())
    # flexible links add compliance, never stiffness: the pose stays singular, the stiffness is returned
    K3 = m3.stiffness()
    assert np.all(np.isfinite(K3)) and np.linalg.eigvalsh(K3)[0] < 1e-9 * np.max(K3)
    with pytest.raises(SingularStiffnessError, match="singular"):
        m3.compliance()
    m3r = nr.fig7_mechanism(0, math.pi / 2, 0, -math.pi / 2, -math.pi / 2, joints=(2e4, 2e4, 2e4, 0))
    assert m3r.stiffness().shape == (3, 3)
    with pytest.raises(SingularStiffnessError):
        m3r.compliance()


def test_redistribution_keeps_diagonal():
    k = sp.Symbol("S", positive=True)
    s = sp.Symbol("s", real=True)
    k12, k22 = nr.redistribute(k, s)
    K = nr.corrected_eq36().subs({S["K_J12"]: k12, S["K_J22"]: k22})
    K0 = nr.corrected_eq36().subs({S["K_J12"]: k / 2, S["K_J22"]: k / 2})
    D = _diff(K, K0)
    assert [D[i, i] for i in range(3)] == [0, 0, 0] and D[0, 2] == 0
    assert D[0, 1] != 0 and D[1, 2] != 0


def test_pin_statics_matches_joint_space_and_engine():
    m = nr.fig7_mechanism(joints=(1e4, 2e4, 3e4, 4e4))
    off = (1e-4, -2e-4, 0.5e-4, 0.0)
    r = nr.pin_statics(m, off)
    rj = js.offset_statics(m, off)
    np.testing.assert_allclose(r["stiffness"], m.stiffness(), rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(r["twist"], rj["twist"], rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(r["torques"], rj["torques"], rtol=1e-9, atol=1e-12)
    # self-equilibrated: F1 = -F2, along the plate
    np.testing.assert_allclose(r["forces"][0], -r["forces"][1], atol=1e-9)
    assert abs(r["forces"][0][1]) < 1e-9 * abs(r["tension"])
    # rigid links: internal force grows linearly with the actuator stiffness; flexible: bounded
    t = [nr.pin_statics(nr.fig7_mechanism(joints=(k,) * 4), (1e-4, 0, 0, 0))["tension"] for k in (1e4, 1e6)]
    assert t[1] / t[0] == pytest.approx(100, rel=1e-9)
    b = nr.nominal_beam()
    tf = [nr.pin_statics(nr.fig7_mechanism(joints=(k,) * 4, links=b), (1e-4, 0, 0, 0))["tension"]
          for k in (1e6, math.inf)]
    assert abs(tf[1]) < 1.05 * abs(tf[0]) and abs(tf[1]) < abs(t[1])


def test_bad_input():
    with pytest.raises(InvalidParameterError, match="joints"):
        nr.fig7_mechanism(joints=(1, 2, 3))
    with pytest.raises(InvalidParameterError, match="K_J12"):
        nr.fig7_mechanism(joints=(1, -2, 3, 4))
    with pytest.raises(InvalidParameterError, match="L_T"):
        nr.fig7_mechanism(lengths=(0.1, 0.1, -0.1))
    with pytest.raises(InvalidParameterError, match="L1"):
        nr.fig7_mechanism(lengths=(0.0, 0.1, 0.1))
    with pytest.raises(InvalidParameterError, match="convention"):
        nr.fig7_mechanism(convention="clockwise")
    with pytest.raises(InvalidParameterError, match="links"):
        nr.fig7_mechanism(links=(None, None))
    with pytest.raises(InvalidParameterError, match="theta12"):
        nr.fig7_mechanism(theta12="a")
    with pytest.raises(InvalidParameterError, match="method"):
        nr.closed_form(method="guess")
    with pytest.raises(InvalidParameterError, match="offsets"):
        nr.pin_statics(nr.fig7_mechanism(), (0, 0))


def test_geometry_candidates_two_placements():
    c = nr.geometry_candidates()
    assert [x["end"] for x in c] == [1, -1]
    assert c[0]["d"] == 0 and sp.cancel(c[1]["d"] - S["L_T"] * S["L2"] / S["L1"]) == 0
    assert _diff(c[0]["K"], nr.corrected_eq36()) == ZERO
    assert all(sp.cancel(x["K"][1, 2] - nr.PRINTED_EQ36[1, 2]) != 0 for x in c)
    k = sp.Symbol("k", positive=True)
    assert all(x["K"][1, 2].subs({a: k for a in ACT}) == 0 for x in c)
