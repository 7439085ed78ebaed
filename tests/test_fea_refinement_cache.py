"""The cached refinement study (stiffkit/fea/data) agrees with a fresh coarse run.

Regenerate the cache with ``.venv/bin/python benchmarks/bench_fea_refinement.py --write-cache``.
"""
import numpy as np
import pytest

from stiffkit.fea.refinement import CACHE_PATH, load_refinement, refinement_study
from stiffkit.papers import nagai_liu as nl


@pytest.fixture(scope="module")
def cache():
    assert CACHE_PATH.exists(), "run benchmarks/bench_fea_refinement.py --write-cache"
    return load_refinement()


def test_cache_covers_all_cases_with_default_model(cache):
    assert set(cache["cases"]) == set(nl.CASES)
    p = cache["meta"]["params"]
    assert p["aspect"] == 2.0 and p["nu"] == 0.3 and p["rigid_halfsize"] is None
    for s in cache["cases"].values():
        assert s["n_thick"] == [2, 4, 8, 16, 32]
        assert s["compliance"].shape == (5, 3, 3)


@pytest.mark.parametrize("case", ["I", "IV"])
def test_fresh_coarse_run_matches_cache_and_its_trend(cache, case):
    s = cache["cases"][case]
    fresh = refinement_study(nl.case_mechanism(case), (2, 4))
    C = np.array(fresh["compliance"])
    scale = np.abs(C[-1]).max()
    np.testing.assert_allclose(C, s["compliance"][:2], rtol=1e-8, atol=1e-12 * scale)
    # the diagonal grows monotonically with refinement (a conforming model is too stiff),
    # and the cached fine meshes continue the fresh coarse trend
    for i in range(3):
        diag = np.concatenate([C[:, i, i], s["compliance"][2:, i, i]])
        assert np.all(np.diff(diag) > 0)
        step = np.abs(np.diff(diag))
        assert np.all(step[1:] < step[:-1])  # changes shrink: converging


def test_cache_converged_below_half_percent(cache):
    for case, s in cache["cases"].items():
        assert s["relative_change"] < 0.005, case
    # the figures quoted in the chapter
    assert cache["cases"]["I"]["relative_change"] == pytest.approx(0.00146, abs=5e-5)
    assert cache["cases"]["II"]["relative_change"] == pytest.approx(0.00037, abs=5e-5)
