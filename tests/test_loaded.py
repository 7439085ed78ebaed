"""stiffkit.loaded: equilibrium under load, tangent stiffness, limit loads, preload, errors."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings

from stiffkit import loaded, planar
from stiffkit.errors import ConvergenceError, InvalidParameterError, LimitLoadError
from stiffkit.papers import nagai_liu as nl
from stiffkit.papers import nagai_liu_redundant as nr

from test_planar_fea import _well_posed, mechanisms

E = 2.0e11


def _rel(A, B):
    return float(np.max(np.abs(np.asarray(A) - np.asarray(B))) / np.max(np.abs(B)))


@pytest.mark.parametrize("case", nl.CASES)
def test_zero_load_is_the_msa_stiffness(case):
    m = nl.case_mechanism(case)
    assert _rel(loaded.tangent_stiffness(m), m.stiffness()) < 1e-9
    assert _rel(loaded.tangent_stiffness(m, [0.0, 0.0, 0.0]), m.stiffness()) < 1e-9


@settings(max_examples=25, derandomize=True, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(mechanisms())
def test_zero_load_is_the_msa_stiffness_on_random_mechanisms(mech):
    assume(_well_posed(mech))
    K = mech.stiffness()
    s = mech.size()
    D = np.diag([1.0, 1.0, 1.0 / s])
    A, B = D @ loaded.tangent_stiffness(mech, elements=2) @ D, D @ K @ D
    axial = max(float(b.E * b.A / L) for a in mech.arms for b, L in zip(a.links, a.lengths) if b is not None)
    assert np.max(np.abs(A - B)) / max(np.max(np.abs(B)), 1e-9 * axial) < 1e-9


@pytest.mark.parametrize("h", [1e-2, 1e-1, 1.0])
def test_tangent_stiffness_equals_finite_differences_of_the_equilibrium(h):
    """Two-sided differences of the deformed pose per load, at a loaded state: C_fd K_T = I to 1e-6."""
    m = nl.case_mechanism("I")
    w = np.array([30.0, -2000.0, 5.0])
    KT = loaded.tangent_stiffness(m, w)
    C = np.zeros((3, 3))
    scale = np.array([1.0, 1.0, 0.05])       # N, N, N m steps
    for j in range(3):
        dw = np.zeros(3)
        dw[j] = h * scale[j]
        C[:, j] = (loaded.equilibrium(m, w + dw).displacement - loaded.equilibrium(m, w - dw).displacement) / (2 * dw[j])
    assert np.max(np.abs(C @ KT - np.eye(3))) < 1e-6
    # and the load changed the stiffness by far more than that (the test sees the geometric terms)
    assert _rel(KT, m.stiffness()) > 1e-3


def test_small_load_displacement_is_the_linear_one():
    m = nl.case_mechanism("I")
    w = np.array([0.0, -20.0, 0.0])
    d = loaded.equilibrium(m, w).displacement
    lin = m.compliance() @ w
    assert _rel(d, lin) < 1e-3


def _column(L=0.3, h=0.004):
    b = planar.Beam.rectangular(E, h, 0.012)
    return planar.Mechanism([planar.Arm([(0, 0), (0, L)], [math.inf, math.inf], [b])]), b


@pytest.mark.parametrize("elements,tol", [(8, 5e-3), (16, 1.5e-3)])
def test_first_limit_load_of_a_slender_column_is_eulers(elements, tol):
    col, b = _column()
    P_euler = math.pi**2 * E * b.I / (4 * 0.3**2)          # clamped-free column
    f = loaded.limit_load_factor(col, [0.0, -P_euler, 0.0], elements=elements, max_factor=2.0)
    assert abs(f - 1.0) < tol
    # the discrete model converges from above, as a displacement-based model must
    assert f > 1.0


def test_beyond_the_limit_load_is_an_error_naming_the_factor():
    col, b = _column()
    P_euler = math.pi**2 * E * b.I / (4 * 0.3**2)
    with pytest.raises(LimitLoadError, match=r"load factor 0\.91") as exc:
        loaded.equilibrium(col, [0.0, -1.1 * P_euler, 0.0])
    assert abs(exc.value.factor * 1.1 - 1.0) < 5e-3
    # tension never buckles: the same load pulling is fine, and stiffens the column laterally
    KT = loaded.tangent_stiffness(col, [0.0, 1.1 * P_euler, 0.0])
    assert KT[0, 0] > col.stiffness()[0, 0]


def test_preload_matches_the_linear_statics_of_chapter_4():
    """Actuator offsets of the redundant mechanism: plate motion as in pin_statics (linear, small offsets)."""
    mech = nr.fig7_mechanism(links=nr.nominal_beam())
    offsets = [1e-5, 0.0, 0.0, 0.0]
    ref = nr.pin_statics(mech, offsets)
    eq = loaded.equilibrium(mech, [0.0, 0.0, 0.0],
                            preload={(0, 0): offsets[0], (0, 1): offsets[1], (1, 0): offsets[2], (1, 1): offsets[3]})
    assert _rel(eq.displacement, ref["twist"]) < 1e-3
    # the preload builds internal forces and changes the stiffness, without any external load
    K0 = mech.stiffness()
    KT = loaded.tangent_stiffness(mech, preload={(0, 0): 1e-2})
    assert _rel(KT, K0) > 1e-6
    assert np.max(np.abs(eq.member_forces[:, 0])) > 0


def test_errors_name_the_parameter():
    m = nl.case_mechanism("I")
    with pytest.raises(InvalidParameterError, match="wrench"):
        loaded.equilibrium(m, [1.0, 2.0])
    with pytest.raises(InvalidParameterError, match="wrench"):
        loaded.equilibrium(m, [1.0, float("nan"), 0.0])
    with pytest.raises(InvalidParameterError, match="elements = 0"):
        loaded.tangent_stiffness(m, elements=0)
    with pytest.raises(InvalidParameterError, match=r"preload\[\(5, 0\)\]"):
        loaded.equilibrium(m, [0, 0, 0], preload={(5, 0): 1e-3})
    with pytest.raises(InvalidParameterError, match="only a finite spring"):
        loaded.equilibrium(m, [0, 0, 0], preload={(0, 0): 1e-3})     # case I joints are rigid
    with pytest.raises(InvalidParameterError, match="mechanism"):
        loaded.equilibrium("fig5", [0, 0, 0])
    with pytest.raises(InvalidParameterError, match="no limit point"):
        loaded.limit_load_factor(m, [0.0, 1.0, 0.0], max_factor=10.0)


def test_free_plate_rotation():
    # passive joints at P: the plate turns freely; a force through P has an equilibrium (the free
    # rotation held), a moment there has none
    m = nl.fig5_mechanism(nl.section("I"), [2e4, 0, 0, 3e4, 0, 0])
    KT = loaded.tangent_stiffness(m, [0.0, -100.0, 0.0])
    # exactly free: the plate's rotation is in no constraint and no energy term (not round-off)
    for K in (KT, loaded.tangent_stiffness(m), loaded.tangent_stiffness(m, [0.0, 0.0, 0.0])):
        assert np.all(K[2, :] == 0.0) and np.all(K[:, 2] == 0.0)
    assert _rel(KT[:2, :2], m.stiffness()[:2, :2]) < 1e-3
    with pytest.raises(InvalidParameterError, match="free motion of the unloaded plate"):
        loaded.equilibrium(m, [0.0, 0.0, 1.0])


def test_newton_that_cannot_converge_is_a_convergence_error():
    m = nl.case_mechanism("II")
    with pytest.raises((ConvergenceError, LimitLoadError)):
        loaded.equilibrium(m, [0.0, -5e7, 0.0])      # tens of tonnes on 4 mm links: no equilibrium near


def _fig5_as_drawn(case):
    """Fig. 5 as drawn: joints 11 and 21 driven (2e4 N m/rad), the other four passive."""
    return nl.fig5_mechanism(nl.section(case), [2e4, 0, 0, 2e4, 0, 0])


def test_a_fold_is_a_limit_load_error_not_a_convergence_failure():
    # the slender (case II) links on their drives snap through under a downward load near 1.5 kN:
    # the plate stiffness goes to zero like sqrt(F_lim - F) and no equilibrium exists beyond
    m = _fig5_as_drawn("II")
    F = loaded.limit_load_factor(m, [0.0, -1.0, 0.0], max_factor=1e6)
    assert 1.0e3 < F < 2.0e3
    with pytest.raises(LimitLoadError, match="fold") as exc:
        loaded.equilibrium(m, [0.0, -1.2 * F, 0.0])
    assert abs(exc.value.factor * 1.2 - 1.0) < 1e-3
    # just below: an equilibrium, and a plate stiffness nearly gone
    s = m.size()
    D = np.diag([1.0, 1.0, 1.0 / s])
    lo = np.linalg.eigvalsh((D @ loaded.tangent_stiffness(m, [0.0, -0.999 * F, 0.0]) @ D)[:2, :2]).min()
    lo0 = np.linalg.eigvalsh((D @ m.stiffness() @ D)[:2, :2]).min()
    assert 0 < lo < 0.1 * lo0


def test_limit_load_factor_does_not_step_over_a_fold():
    # a first step of many times the fold load used to land on a far, stable branch
    m = _fig5_as_drawn("I")
    F = loaded.limit_load_factor(m, [0.0, -1.0, 0.0], max_factor=2e6)
    loaded.equilibrium(m, [0.0, -0.99 * F, 0.0])
    with pytest.raises(LimitLoadError):
        loaded.equilibrium(m, [0.0, -1.01 * F, 0.0])
    # nor does equilibrium itself, asked for a load far beyond the fold in one step
    with pytest.raises(LimitLoadError) as exc:
        loaded.equilibrium(m, [0.0, -3.0 * F, 0.0])
    assert abs(3.0 * exc.value.factor - 1.0) < 1e-3


def test_free_plate_rotation_with_slender_links_is_not_taken_for_a_load_along_it():
    # round-off in the free direction (slender links on stiff drives) is not a load component
    m = _fig5_as_drawn("II")
    KT = loaded.tangent_stiffness(m, [0.0, -20.0, 0.0])
    assert KT[2, 2] == pytest.approx(0.0, abs=1e-9 * np.abs(KT).max())
    assert _rel(KT[:2, :2], m.stiffness()[:2, :2]) < 2e-2
