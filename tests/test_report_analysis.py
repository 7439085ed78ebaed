"""The report's analysis without a kernel: the numpy path it takes on a cold numba cache, the summary line."""
from __future__ import annotations

import numpy as np
import pytest

from stiffkit.report import analysis
from stiffkit.report.build import build
from stiffkit.report.schema import loads


def test_numpy_path_gives_the_indices_of_the_package(monkeypatch):
    from stiffkit.indices import eigen_map, global_extremes
    d = loads("kind: puu3\nworkspace: {edge: 40 mm, step: 10 mm}\nmap: {half: 100 mm, n: 9}\n")
    model = build(d)
    monkeypatch.setattr(analysis, "fast_path_ready", lambda: False)
    r = analysis.puu3(model, d)
    assert r["map"]["backend"] == "numpy"
    lo, hi = global_extremes(model, 0.04, 0.01)
    assert r["workspace"]["min"] == pytest.approx(lo, rel=1e-9)
    assert r["workspace"]["max"] == pytest.approx(hi, rel=1e-9)
    m = eigen_map(model, float(model.home()[2]), 0.1, 9)
    np.testing.assert_allclose(np.asarray(r["map"]["min"], float), m["min"], rtol=1e-9)
    ex = model.eigen_extremes(model.home())
    assert r["poses"][0]["extremes"] == pytest.approx(list(ex), rel=1e-9)


def test_summary_line_of_a_singular_mechanism():
    res = {"kind": "planar", "conditioning": {"k_min": None}, "eigen": {"free_motions": [[0.0, 0.0, -1.0]]}}
    assert analysis.summary_line(res) == "K singular: free motion along (0.00, 0.00, -1.00)"


def test_workspace_in_two_threads_gives_the_numbers_of_one(monkeypatch):
    """The numpy path walks the cube two slices at a time; one at a time (one core) gives the same numbers."""
    import os
    from stiffkit.puu import PUU3
    model = PUU3()
    seen = []

    def progress(it, total, desc):
        for x in it:
            seen.append(desc)
            yield x
    two = analysis.global_indices(model, 0.06, 0.005, "K", progress, "numpy")
    assert len(seen) == 13                       # every slice passed the progress bar, in order
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    one = analysis.global_indices(model, 0.06, 0.005, "K", None, "numpy")
    assert two == one
    assert two["reachable"] > 0 and two["min"] < two["max"]
