"""Eigenscrews, centre of stiffness, compliant axes and transfer (Li & Xu §§4.2-4.3)."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from stiffkit.errors import InvalidParameterError, ShapeError, SingularStiffnessError
from stiffkit.screws import (
    DELTA,
    centre_of_compliance,
    centre_of_stiffness,
    compliant_axes,
    eigenscrews,
    skew,
    transfer,
)

N_RANDOM = 40


def random_rotation(rng):
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q * np.sign(np.diag(R))
    return Q if np.linalg.det(Q) > 0 else -Q


def rotate(K, R):
    """The stiffness in a frame rotated by R (components along R's columns -> base)."""
    B = np.block([[R, np.zeros((3, 3))], [np.zeros((3, 3)), R]])
    return B @ K @ B.T


def random_spd(rng, lin=1e8, rot=1e3):
    """A random SPD stiffness with machine-like units: N/m ~ lin, N m/rad ~ rot."""
    A = rng.normal(size=(6, 6))
    K = A @ A.T + 0.3 * np.eye(6)
    s = np.sqrt(np.r_[[lin] * 3, [rot] * 3])
    return s[:, None] * K * s[None, :]


def random_stiffnesses():
    rng = np.random.default_rng(20080207)
    return [random_spd(rng, lin=10.0 ** rng.uniform(0, 9), rot=10.0 ** rng.uniform(0, 6))
            for _ in range(N_RANDOM)]


def repeated_stiffnesses():
    """Stiffnesses with repeated eigenstiffnesses, moved off their centre and rotated."""
    rng = np.random.default_rng(7)
    out = []
    # isotropic: every line through the centre carries a screw spring (lambda triple)
    out.append(np.diag([4e7, 4e7, 4e7, 2e3, 2e3, 2e3]))
    # axisymmetric, like the 3-PUU at home (two double eigenstiffnesses)
    out.append(np.diag([9e7, 9e7, 2e8, 6e2, 6e2, 1.3e3]))
    # the same eigenstiffness from two different axis pairs: diag(a, ., ., b, ., .) with a b equal
    out.append(np.diag([1.0, 4.0, 2.0, 4.0, 1.0, 3.0]))
    # a nearly repeated case: splitting 1e-13 relative
    out.append(np.diag([4e7, 4e7 * (1 + 1e-13), 4e7, 2e3, 2e3, 2e3 * (1 - 1e-13)]))
    return [rotate(transfer(K, rng.normal(scale=0.2, size=3)), random_rotation(rng)) for K in out] + out


ALL = random_stiffnesses() + repeated_stiffnesses()


def check_decomposition(K, es):
    lam, h, W = es.eigenstiffness, es.pitch, es.screws
    scale = np.abs(K).max()
    # eq. (24): K Delta w = lambda w, for every screw
    for i in range(6):
        resid = K @ DELTA @ W[:, i] - lam[i] * W[:, i]
        assert np.abs(resid).max() <= 1e-9 * np.abs(lam).max() * np.abs(W[:, i]).max()
    # eq. (25) rebuilds K
    assert np.abs(es.stiffness() - K).max() <= 1e-9 * scale
    rebuilt = sum(lam[i] / (2 * h[i]) * np.outer(W[:, i], W[:, i]) for i in range(6))
    assert np.abs(rebuilt - K).max() <= 1e-9 * scale
    # eq. (26) pitch, eq. (27) spring constants, eq. (28) geometry
    np.testing.assert_allclose(h, 0.5 * np.einsum("ij,ik,kj->j", W, DELTA, W), rtol=1e-12, atol=0)
    np.testing.assert_allclose(es.spring_constant, lam / (2 * h), rtol=1e-15)
    assert (es.spring_constant > 0).all()
    np.testing.assert_allclose(np.linalg.norm(es.direction, axis=1), 1.0, rtol=1e-13)
    np.testing.assert_allclose(W[:3].T, es.direction, rtol=0, atol=0)
    m = np.cross(es.point, es.direction) + h[:, None] * es.direction
    np.testing.assert_allclose(m, W[3:].T, atol=1e-12 * np.abs(W[3:]).max() + 1e-15)
    np.testing.assert_allclose(np.einsum("ij,ij->i", es.point, es.direction), 0.0,
                               atol=1e-12 * (1 + np.abs(es.point).max()))
    # three positive and three negative eigenstiffnesses, pitch of the same sign
    assert (lam > 0).sum() == 3 and (lam < 0).sum() == 3
    assert (np.sign(h) == np.sign(lam)).all()
    # mutually reciprocal eigenscrews
    G = W.T @ DELTA @ W
    off = G - np.diag(np.diag(G))
    assert np.abs(off).max() <= 1e-9 * np.abs(np.diag(G)).max()


@pytest.mark.parametrize("K", ALL, ids=[f"K{i}" for i in range(len(ALL))])
def test_decomposition(K):
    check_decomposition(K, eigenscrews(K))


@pytest.mark.parametrize("K", ALL[::3], ids=[f"K{i}" for i in range(0, len(ALL), 3)])
def test_transfer_leaves_eigenstiffness_and_pitch(K):
    rng = np.random.default_rng(1)
    es = eigenscrews(K)
    for _ in range(3):
        q = rng.normal(scale=0.3, size=3)
        moved = eigenscrews(transfer(K, q))
        np.testing.assert_allclose(moved.eigenstiffness, es.eigenstiffness,
                                   rtol=1e-9, atol=1e-12 * np.abs(es.eigenstiffness).max())
        np.testing.assert_allclose(moved.pitch, es.pitch, rtol=1e-8, atol=1e-12 * np.abs(es.pitch).max())
        np.testing.assert_allclose(moved.spring_constant, es.spring_constant, rtol=1e-8)


def test_transfer_moves_each_axis_as_a_line():
    """A simple eigenstiffness: the spring axis is the same line seen from the new point."""
    K = random_stiffnesses()[0]
    q = np.array([0.05, -0.2, 0.1])
    es, moved = eigenscrews(K), eigenscrews(transfer(K, q))
    for i in range(6):
        assert abs(abs(es.direction[i] @ moved.direction[i]) - 1) < 1e-10
        # r_moved + q lies on the old axis
        d = moved.point[i] + q - es.point[i]
        assert np.linalg.norm(np.cross(d, es.direction[i])) < 1e-9


def test_transfer_definition():
    rng = np.random.default_rng(3)
    K = random_spd(rng, 1.0, 1.0)
    q = rng.normal(size=3)
    Kq = transfer(K, q)
    t_q = rng.normal(size=6)                       # twist about the new point Q = P + q
    dp, dth = t_q[:3], t_q[3:]
    t_p = np.r_[dp - np.cross(dth, q), dth]         # dp' = dp + dtheta x q
    f, m_p = np.split(K @ t_p, 2)
    np.testing.assert_allclose(Kq @ t_q, np.r_[f, m_p - np.cross(q, f)], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(transfer(transfer(K, q), -q), K, atol=1e-12)
    np.testing.assert_allclose(transfer(transfer(K, q), 2 * q), transfer(K, 3 * q), atol=1e-11)
    np.testing.assert_allclose(transfer(K, [0, 0, 0]), K)


@pytest.mark.parametrize("K", ALL[:12])
def test_centre_of_stiffness(K):
    c = centre_of_stiffness(K)
    Kc = transfer(K, c)
    K12 = Kc[:3, 3:]
    assert np.abs(K12 - K12.T).max() <= 1e-9 * np.abs(K).max()
    q = np.array([0.1, -0.3, 0.2])
    np.testing.assert_allclose(centre_of_stiffness(transfer(K, q)), c - q, atol=1e-10)
    R = random_rotation(np.random.default_rng(5))
    np.testing.assert_allclose(centre_of_stiffness(rotate(K, R)), R @ c, atol=1e-10)
    cc = centre_of_compliance(K)
    C12 = np.linalg.inv(transfer(K, cc))[:3, 3:]
    assert np.abs(C12 - C12.T).max() <= 1e-9 * np.abs(C12).max()


def test_centre_of_an_elastic_centre():
    """Decoupled at p: both centres are p, and every spring axis passes through p."""
    p = np.array([0.1, -0.05, -0.11])
    K = transfer(np.diag([9e7, 8e7, 2e8, 6e2, 7e2, 1.3e3]), -p)
    np.testing.assert_allclose(centre_of_stiffness(K), p, atol=1e-12)
    np.testing.assert_allclose(centre_of_compliance(K), p, atol=1e-12)
    es = eigenscrews(K)
    for i in range(6):
        assert np.linalg.norm(np.cross(es.point[i] - p, es.direction[i])) < 1e-10


def test_centre_needs_a_translational_stiffness():
    K = np.diag([1.0, 1, 0, 1, 1, 1])              # free to translate along z
    with pytest.raises(SingularStiffnessError, match=r"K\[:3, :3\]"):
        centre_of_stiffness(K)


def collinear_pair_exists(K, ax):
    """§4.3: two collinear eigenscrews with eigenstiffnesses +-lambda along the axis."""
    n, r = ax.direction, ax.point
    a, b = ax.translational_stiffness, ax.rotational_stiffness
    lam, h = np.sqrt(a * b), np.sqrt(b / a)
    m0 = np.cross(r, n)
    for sign in (1, -1):
        e = np.r_[n, m0 + sign * h * n]
        assert np.abs(K @ DELTA @ e - sign * lam * e).max() <= 1e-9 * lam * np.abs(e).max()
    # and the defining property: force along the line -> parallel translation,
    # rotation about the line -> parallel couple
    # (each block against its own scale: the blocks have different units)
    C = np.linalg.inv(K)
    size = 1 + np.abs(m0).max()
    t = C @ np.r_[n, m0]
    np.testing.assert_allclose(t[:3], n / a, rtol=1e-9, atol=1e-9 * np.abs(C[:3]).max() * size)
    np.testing.assert_allclose(t[3:], 0, atol=1e-9 * np.abs(C[3:]).max() * size)
    w = K @ np.r_[m0, n]
    np.testing.assert_allclose(w[:3], 0, atol=1e-9 * np.abs(K[:3]).max() * size)
    np.testing.assert_allclose(w[3:], b * n, rtol=1e-9, atol=1e-9 * np.abs(K[3:]).max() * size)
    return True


def test_no_compliant_axis_generically():
    for K in random_stiffnesses()[:10]:
        assert compliant_axes(K) == []


def test_three_compliant_axes_of_a_decoupled_stiffness():
    rng = np.random.default_rng(11)
    R, p = random_rotation(rng), np.array([0.2, 0.1, -0.3])
    K = rotate(transfer(np.diag([3e7, 5e7, 8e7, 2e3, 9e2, 4e3]), -p), R)   # centre at R p
    axes = compliant_axes(K, detail=True)
    assert len(axes) == 3
    dirs = np.array([ax.direction for ax in axes])
    np.testing.assert_allclose(np.abs(dirs @ R), np.eye(3)[np.argmax(np.abs(dirs @ R), axis=1)], atol=1e-9)
    for ax in axes:
        assert ax.family_dimension == 1
        assert np.linalg.norm(np.cross(ax.point - R @ p, ax.direction)) < 1e-9
        assert collinear_pair_exists(K, ax)
    assert len(compliant_axes(K)) == 3


def test_compliant_axis_family_of_an_axisymmetric_stiffness():
    """Like the 3-PUU at home: the z-axis and every horizontal line through the centre."""
    p = np.array([0.0, 0.0, -0.11])
    K = transfer(np.diag([9e7, 9e7, 2e8, 6e2, 6e2, 1.3e3]), -p)
    axes = compliant_axes(K, detail=True)
    dims = sorted(ax.family_dimension for ax in axes)
    assert dims == [1, 2, 2]
    for ax in axes:
        assert collinear_pair_exists(K, ax)
        np.testing.assert_allclose(np.cross(ax.point - p, ax.direction), 0, atol=1e-12)
    # any horizontal direction is one, not only the basis returned
    phi = 0.7
    n = np.array([np.cos(phi), np.sin(phi), 0.0])
    horizontal = [ax for ax in axes if ax.family_dimension == 2][0]
    assert collinear_pair_exists(K, horizontal._replace(direction=n, point=p))


def test_coupling_along_the_axis_kills_it():
    """A helical coupling f_z <-> theta_z: z is no longer a compliant axis."""
    K = np.diag([9e7, 9e7, 2e8, 6e2, 6e2, 1.3e3])
    K[2, 5] = K[5, 2] = 1e5
    dirs = compliant_axes(K)
    assert all(abs(d[2]) < 1e-9 for d in dirs)


def test_printed_basis_of_a_repeated_eigenspace_is_not_a_decomposition():
    """numpy.linalg.eig returns *some* basis of a repeated eigenspace; ours rebuilds K."""
    K = np.diag([4e7, 4e7, 4e7, 2e3, 2e3, 2e3])
    mix = np.array([[1, 0.6, 0, 0, 0, 0], [0, 0.8, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0],
                    [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1.0]])
    es = eigenscrews(K)
    W = es.screws.copy()
    plus = np.flatnonzero(es.eigenstiffness > 0)
    W[:, plus] = W[:, plus] @ mix[:3, :3]          # still eigenscrews, no longer reciprocal
    for i in plus:
        assert np.allclose(K @ DELTA @ W[:, i], es.eigenstiffness[i] * W[:, i])
    W = W / np.linalg.norm(W[:3], axis=0)
    h = 0.5 * np.einsum("ij,ik,kj->j", W, DELTA, W)
    rebuilt = (W * (es.eigenstiffness / (2 * h))) @ W.T
    assert np.abs(rebuilt - K).max() > 1e-2 * np.abs(K).max()
    assert np.abs(es.stiffness() - K).max() < 1e-9 * np.abs(K).max()


@settings(max_examples=60, derandomize=True, deadline=None, database=None)
@given(A=hnp.arrays(np.float64, (6, 6), elements=st.floats(-1, 1)),
       shift=st.floats(1e-3, 2.0),
       q=hnp.arrays(np.float64, (3,), elements=st.floats(-1, 1)))
def test_property_random_spd(A, shift, q):
    K = A @ A.T + shift * np.eye(6)
    es = eigenscrews(K)
    check_decomposition(K, es)
    moved = eigenscrews(transfer(K, q))
    np.testing.assert_allclose(np.sort(moved.eigenstiffness), np.sort(es.eigenstiffness),
                               rtol=1e-8, atol=1e-10 * np.abs(es.eigenstiffness).max())
    np.testing.assert_allclose(np.sort(moved.pitch), np.sort(es.pitch), rtol=1e-7,
                               atol=1e-9 * np.abs(es.pitch).max())
    np.testing.assert_allclose(centre_of_stiffness(transfer(K, q)), centre_of_stiffness(K) - q,
                               atol=1e-8 * (1 + np.abs(centre_of_stiffness(K)).max()))


# ---------------------------------------------------------------- bad input

GOOD = np.diag([9e7, 9e7, 2e8, 6e2, 6e2, 1.3e3])
NONSYM = GOOD.copy()
NONSYM[0, 4] = 1e5
INDEFINITE = np.diag([9e7, 9e7, 2e8, 6e2, -6e2, 1.3e3])
SINGULAR = np.diag([9e7, 9e7, 2e8, 6e2, 0.0, 1.3e3])


@pytest.mark.parametrize("func", [eigenscrews, compliant_axes, centre_of_compliance])
@pytest.mark.parametrize("bad, error, text", [
    (NONSYM, InvalidParameterError, "must be symmetric"),
    (np.eye(5), ShapeError, r"expected shape \(6, 6\)"),
    (np.ones(6), ShapeError, r"expected shape \(6, 6\)"),
    (INDEFINITE, InvalidParameterError, "indefinite"),
    (SINGULAR, SingularStiffnessError, "singular"),
    (np.zeros((6, 6)), SingularStiffnessError, "zero"),
    (np.where(np.eye(6) > 0, np.nan, 0.0), InvalidParameterError, "NaN"),
    (np.where(np.eye(6) > 0, np.inf, 0.0), InvalidParameterError, "finite"),
    ([["a"] * 6] * 6, InvalidParameterError, "real numbers"),
])
def test_bad_stiffness(func, bad, error, text):
    with pytest.raises(error, match=text) as info:
        func(bad)
    assert info.value.name == "K"
    assert str(info.value).startswith("K = ")


@pytest.mark.parametrize("bad, error", [(NONSYM, InvalidParameterError), (np.eye(3), ShapeError)])
def test_bad_stiffness_transfer_and_centre(bad, error):
    for func in (lambda K: transfer(K, [0, 0, 1]), centre_of_stiffness):
        with pytest.raises(error) as info:
            func(bad)
        assert info.value.name == "K"


def test_transfer_and_centre_accept_singular_symmetric():
    np.testing.assert_allclose(centre_of_stiffness(SINGULAR), 0.0)
    assert transfer(INDEFINITE, [0, 0, 0.1]).shape == (6, 6)


@pytest.mark.parametrize("q", [[0, 1], [[0, 0, 1]], [0, np.nan, 0]])
def test_bad_offset(q):
    with pytest.raises(InvalidParameterError) as info:
        transfer(GOOD, q)
    assert info.value.name == "q"


@pytest.mark.parametrize("kw", [dict(cluster_rtol=-1.0), dict(cluster_rtol=0.0)])
def test_bad_cluster_tolerance(kw):
    with pytest.raises(InvalidParameterError, match="cluster_rtol"):
        eigenscrews(GOOD, **kw)


def test_bad_compliant_axis_tolerance():
    with pytest.raises(InvalidParameterError, match="rtol"):
        compliant_axes(GOOD, rtol=-1e-8)


def test_skew():
    q, v = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.1, -0.7])
    np.testing.assert_allclose(skew(q) @ v, np.cross(q, v))
    with pytest.raises(ShapeError):
        skew([1, 2])


def test_results_are_read_only():
    es = eigenscrews(GOOD)
    with pytest.raises(ValueError):
        es.pitch[0] = 1.0
    with pytest.raises(AttributeError):
        es.pitch = np.zeros(6)


def test_mirror_symmetric_stiffness_has_opposite_pairs():
    """M Delta M = -Delta for the reflection y -> -y: eigenstiffnesses come in +- pairs."""
    M = np.diag([1.0, -1, 1, -1, 1, -1])
    np.testing.assert_array_equal(M @ DELTA @ M, -DELTA)
    for K in random_stiffnesses()[:5]:
        Ks = 0.5 * (K + M @ K @ M)
        lam = np.sort(eigenscrews(Ks).eigenstiffness)
        np.testing.assert_allclose(lam, -lam[::-1], rtol=1e-9)
