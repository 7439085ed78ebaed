"""The eigenscrews of the 3-PUU at home against Li & Xu eq. (29) and Table 3."""
import numpy as np
import pytest

from stiffkit.papers import li_xu_puu as printed22
from stiffkit.papers import li_xu_screws as printed
from stiffkit.puu import PUU3
from stiffkit.screws import DELTA, centre_of_stiffness, compliant_axes, eigenscrews, transfer


@pytest.fixture(scope="module")
def K0():
    m = PUU3()
    return m.stiffness(m.home())


def test_eq29_and_table3(K0):
    es = eigenscrews(K0)
    half = 0.5e-4                                   # half a unit of the last printed digit
    np.testing.assert_allclose(es.eigenstiffness, printed22.EIG29_PRINTED, rtol=0, atol=half * 1e5)
    np.testing.assert_allclose(es.pitch, printed.PITCH29_PRINTED, rtol=0, atol=half)
    np.testing.assert_allclose(es.spring_constant, printed.TABLE3_K_PRINTED, rtol=0, atol=half * 1e8)
    np.testing.assert_allclose(es.helical_pitch, printed.TABLE3_P_PRINTED, rtol=0, atol=half)
    np.testing.assert_allclose(es.point, printed.TABLE3_R_PRINTED, rtol=0, atol=half)
    np.testing.assert_allclose(es.screws[:, :2], printed.SCREWS29_PRINTED[:, :2], rtol=0, atol=half)
    assert np.abs(es.stiffness() - K0).max() <= 1e-9 * np.abs(K0).max()


def test_printed_s3_s6_in_the_right_eigenspaces_but_not_reciprocal(K0):
    es = eigenscrews(K0)
    W = printed.SCREWS29_PRINTED
    lam = es.eigenstiffness

    def distance(w, basis):
        Q, _ = np.linalg.qr(basis)
        return np.linalg.norm(w - Q @ (Q.T @ w))

    for j in range(2, 6):
        same = es.screws[:, np.isclose(lam, lam[j], rtol=1e-9)]
        other = es.screws[:, np.isclose(lam, -lam[j], rtol=1e-9)]
        assert same.shape[1] == 2 and other.shape[1] == 2
        # six entries rounded to four decimals: within sqrt(6)/2 * 1e-4 of the eigenspace
        assert distance(W[:, j], same) <= 1.5e-4
        assert distance(W[:, j], other) > 1e-3
    G = W.T @ DELTA @ W
    assert abs(G[2, 4]) > 1e-3 and abs(G[3, 5]) > 1e-3


def test_centre_and_compliant_axes(K0):
    c = centre_of_stiffness(K0)
    np.testing.assert_allclose(c, printed.CENTRE_PRINTED, rtol=0, atol=0.5e-4)
    Kc = transfer(K0, c)
    assert np.abs(Kc[:3, 3:]).max() <= 1e-9 * np.abs(K0).max()
    axes = compliant_axes(K0, detail=True)
    assert sorted(a.family_dimension for a in axes) == [1, 2, 2]
    np.testing.assert_allclose(K0 @ DELTA @ np.r_[0, 0, 1.0, 0, 0, 0], printed22.EQ30_PRINTED,
                               rtol=0, atol=0.5e-4 * 1e3)
