"""stiffkit.design.planar: least link mass of the Fig. 5 mechanism under a compliance bound."""
import numpy as np
import pytest

from stiffkit.design.planar import (K_DRIVE, closed_form_compliance, closed_form_optimum, compliance_at_P,
                                    link_mass, optimise_sections)
from stiffkit.errors import InvalidParameterError
from stiffkit.papers import nagai_liu as nl

PAPER = [nl.TABLE_I["I"]] * 4


def test_engine_equals_chapter_2_closed_form():
    rng = np.random.default_rng(0)
    for _ in range(5):
        hw = rng.uniform(0.003, 0.02, (4, 2))
        C = compliance_at_P(hw)
        cx, cy = closed_form_compliance(hw)
        np.testing.assert_allclose(np.diag(C), [cx, cy], rtol=1e-10)
        np.testing.assert_allclose(C[0, 1], 0.0, atol=1e-12 * cy)


def test_optimiser_matches_the_hand_solution_at_the_papers_compliance():
    c = max(closed_form_compliance(PAPER))
    cf = closed_form_optimum(c)
    num = optimise_sections(c, starts=1)                   # one start, from the stiffest sections
    assert cf["inside"] and num["feasible"]
    np.testing.assert_allclose(num["mass"], cf["mass"], rtol=1e-5)
    assert num["largest"] <= c * (1 + 1e-8)
    # the bending links stand at the height bound, as the hand solution says
    np.testing.assert_allclose(num["hw"][[0, 2], 0], 0.020, rtol=1e-6)
    # the optimum meets the bound with equality (the constraint is active) and is lighter than Table I
    np.testing.assert_allclose(max(closed_form_compliance(num["hw"])), c, rtol=1e-6)
    assert num["mass"] < 0.5 * link_mass(PAPER)


def test_bad_bounds():
    with pytest.raises(InvalidParameterError, match="c_max"):
        optimise_sections(1e-8)
    with pytest.raises(InvalidParameterError, match="c_max"):
        closed_form_optimum(0.5 * nl.L11 ** 2 / K_DRIVE)
    with pytest.raises(InvalidParameterError, match="sections"):
        compliance_at_P([[0.01, -0.01]] * 4)
