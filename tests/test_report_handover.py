"""The analysis handed from ``stiffkit report`` to its kernel (stiffkit.report.handover): only for its own description."""
from __future__ import annotations

import pickle

import pytest

from stiffkit.report import handover


@pytest.fixture
def desc():
    return {"kind": "planar", "name": "demo", "loads": [{"force": [0.0, 100.0], "moment": 0.0}]}


def test_the_same_description_receives_the_result(tmp_path, monkeypatch, desc):
    path = tmp_path / "analysis.pickle"
    handover.write(path, "planar", desc, {"answer": 42})
    monkeypatch.setenv(handover.ENV, str(path))
    same = {"name": "demo", "loads": [{"moment": 0.0, "force": [0.0, 100.0]}], "kind": "planar"}  # key order
    assert handover.received("planar", same) == {"answer": 42}


@pytest.mark.parametrize("change", [
    lambda d: d.update(name="other"),                      # another description
    lambda d: d["loads"][0].update(moment=1.0),            # a changed number
])
def test_another_description_computes_its_own(tmp_path, monkeypatch, desc, change):
    path = tmp_path / "analysis.pickle"
    handover.write(path, "planar", desc, {"answer": 42})
    monkeypatch.setenv(handover.ENV, str(path))
    other = pickle.loads(pickle.dumps(desc))
    change(other)
    assert handover.received("planar", other) is None
    assert handover.received("spatial", desc) is None     # another kind


def test_another_version_computes_its_own(tmp_path, monkeypatch, desc):
    path = tmp_path / "analysis.pickle"
    handover.write(path, "planar", desc, {"answer": 42})
    monkeypatch.setenv(handover.ENV, str(path))
    import stiffkit
    monkeypatch.setattr(stiffkit, "__version__", stiffkit.__version__ + ".post1")
    assert handover.received("planar", desc) is None


@pytest.mark.parametrize("content", [None, b"", b"not a pickle", pickle.dumps([1, 2])])
def test_no_variable_or_a_bad_file_computes(tmp_path, monkeypatch, desc, content):
    if content is None:
        monkeypatch.delenv(handover.ENV, raising=False)
    else:
        path = tmp_path / "analysis.pickle"
        path.write_bytes(content)
        monkeypatch.setenv(handover.ENV, str(path))
    assert handover.received("planar", desc) is None


def test_the_decorated_analysis_computes_without_a_handover(monkeypatch, desc):
    monkeypatch.delenv(handover.ENV, raising=False)
    calls = []

    @handover.handed_over("planar")
    def analysis(model, d):
        calls.append(d)
        return {"computed": True}

    assert analysis(None, desc) == {"computed": True} and calls == [desc]
