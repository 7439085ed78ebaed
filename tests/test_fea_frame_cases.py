"""The PyNite frame model (stiffkit.fea.frame) equals the procedure on the five cases of Table I."""
import numpy as np
import pytest

from stiffkit.fea.frame import frame_compliance
from stiffkit.papers import nagai_liu as nl


@pytest.mark.parametrize("case", nl.CASES)
def test_frame_equals_procedure_on_table_I_cases(case):
    m = nl.case_mechanism(case)
    Cp = np.asarray(m.compliance(), float)
    Cf = frame_compliance(m)
    scale = np.abs(Cp).max()
    assert np.abs(Cf - Cp).max() <= 1e-9 * scale
    nz = np.abs(Cp) > 1e-9 * scale
    np.testing.assert_allclose(Cf[nz], Cp[nz], rtol=1e-9)     # entry by entry, relative
    assert np.all(np.abs(Cf[~nz]) <= 1e-9 * scale)             # the symmetric zeros of case IV


@pytest.mark.parametrize("case", ["I", "IV"])
def test_frame_equals_procedure_with_elastic_joints(case):
    # joints elastic (not welded): the frame model has torsion-member springs
    m = nl.case_mechanism(case, joints=(2e4, 5e3, 1e4, 3e4, 7e3, 9e3))
    Cp = np.asarray(m.compliance(), float)
    np.testing.assert_allclose(frame_compliance(m), Cp, rtol=1e-9, atol=1e-9 * np.abs(Cp).max())
