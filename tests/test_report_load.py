"""The ``load`` block of ``stiffkit report`` (issue 16 item 5): the loaded case beside the linear result.

The numbers must be those of :mod:`stiffkit.loaded` called directly; a tangent stiffness or deformed
displacement more than 5 % from the linear one is a plausibility warning (terminal and page); a load
beyond the first limit point is a report line and a warning, not a crash; a bad ``load`` block is one
message naming the key path, exit status 2, nothing written.  One test runs a report (a kernel:
run under ``flock /tmp/stiffkit-nb.lock``); the others stop before the kernel (``--check`` or bad input).
The pages of the two loaded examples are checked in ``test_report.py``, on the runs its ``fig5`` and
``puu`` fixtures share with the other page tests.
"""
from __future__ import annotations

import contextlib
import io
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from stiffkit import loaded
from stiffkit.cli import main
from stiffkit.report import analysis, plausibility, read_results
from stiffkit.report.build import build
from stiffkit.report.schema import FORMAT, loads

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FIG5 = (EXAMPLES / "fig5-nagai-liu.yaml").read_text()
LOADED = (EXAMPLES / "fig5-loaded.yaml").read_text()
SPATIAL = (EXAMPLES / "spatial-three-rods.yaml").read_text()
PUU = (EXAMPLES / "puu3-default.yaml").read_text()
PUU_LOADED = (EXAMPLES / "puu3-loaded.yaml").read_text()
W = "stiffkit report: warning: "

#: a shallow two-bar arch (pinned at the base, welded at the plate): it snaps through at about 160 N down
ARCH = """\
kind: planar
sections: {s: {E: 200 GPa, height: 10 mm, width: 10 mm}}
arms:
  - points: [[0 m, 0 m], [1 m, 50 mm]]
    joints: [passive, rigid]
    links: [{section: s}]
  - points: [[2 m, 0 m], [1 m, 50 mm]]
    joints: [passive, rigid]
    links: [{section: s}]
"""


def with_load(text: str, block: str) -> str:
    return text.rstrip("\n") + "\n\n" + block.strip("\n") + "\n"


def check(tmp_path: Path, text: str) -> tuple[int, list[str]]:
    src = tmp_path / "d.yaml"
    src.write_text(text, encoding="utf-8")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        status = main(["report", str(src), "--check"])
    return status, err.getvalue().strip().splitlines()


# ----------------------------------------------------------------------------- schema
def test_load_block_is_read_in_si():
    d = loads(with_load(FIG5, "load: {wrench: [0.5 kN, -2 kN, 3 N*m], elements: 4}"))
    assert d["load"] == {"wrench": [500.0, -2000.0, 3.0], "elements": 4}
    assert loads(with_load(FIG5, "load: {wrench: [0, -2000, 0]}"))["load"] == {"wrench": [0.0, -2000.0, 0.0],
                                                                               "elements": 8}
    assert loads(FIG5)["load"] is None
    assert {"load", "load.wrench", "load.elements", "load.pose"} <= {row[0] for row in FORMAT}
    assert "planar only" not in " ".join(" ".join(row) for row in FORMAT if row[0].startswith("load"))


def test_puu3_load_block_is_read_in_si():
    d = loads(with_load(PUU, "load: {wrench: [20 N, -0.5 kN, 0 N, 2 N*m, 0 N*m, -1 N*m], pose: [10 mm, 0 mm, -240 mm]}"))
    assert d["load"] == {"wrench": [20.0, -500.0, 0.0, 2.0, 0.0, -1.0], "pose": [0.01, 0.0, -0.24]}
    assert loads(with_load(PUU, "load: {wrench: [20, 0, 0, 0, 0, 0]}"))["load"] == {
        "wrench": [20.0, 0.0, 0.0, 0.0, 0.0, 0.0], "pose": "home"}
    assert loads(PUU)["load"] is None
    # the example file: Li & Xu's 20 N along x at home, no map and no workspace grid (a fast report)
    d = loads(PUU_LOADED)
    assert d["load"] == {"wrench": [20.0, 0.0, 0.0, 0.0, 0.0, 0.0], "pose": "home"}
    assert d["map"] is None and d["workspace"] is None and d["poses"] == ["home"]


#: (id, file text, the message after "FILE: ")
BAD = [
    ("short-wrench", with_load(FIG5, "load: {wrench: [0 N, -2 kN]}"),
     "load.wrench: must hold 3 entries, not 2 (['0 N', '-2 kN'])"),
    ("wrong-unit", with_load(FIG5, "load: {wrench: [0 N, -2 kN*m, 0 N*m]}"),
     "load.wrench[1]: unit 'kN*m' is a moment (or N*m/rad), expected a force (N, kN) (got '-2 kN*m')"),
    ("force-as-moment", with_load(FIG5, "load: {wrench: [0 N, 0 N, 5 N]}"),
     "load.wrench[2]: unit 'N' is a force, expected a moment (N*m) (got '5 N')"),
    ("not-a-number", with_load(FIG5, "load: {wrench: [0 N, heavy, 0 N*m]}"), None),
    ("zero-load", with_load(FIG5, "load: {wrench: [0 N, 0 N, 0 N*m]}"),
     "load.wrench: must not be zero (the loaded case needs a load)"),
    ("missing-wrench", with_load(FIG5, "load: {elements: 8}"), "load.wrench: missing (required)"),
    ("unknown-key", with_load(FIG5, "load: {wrench: [0 N, -2 kN, 0 N*m], element: 8}"),
     "load.element: unknown key (did you mean 'elements'?); allowed here: wrench, elements"),
    ("elements-zero", with_load(FIG5, "load: {wrench: [0 N, -2 kN, 0 N*m], elements: 0}"),
     "load.elements: must be between 1 and 64 (got 0)"),
    ("not-a-mapping", with_load(FIG5, "load: [0 N, -2 kN, 0 N*m]"),
     "load: must be a mapping (key: value lines), not a list ['0 N', '-2 kN', '0 N*m']"),
    ("spatial", with_load(SPATIAL, "load: {wrench: [0 N, 0 N, -2 kN, 0 N*m, 0 N*m, 0 N*m]}"),
     "load: the loaded case is for planar and puu3 descriptions (not spatial in this version)"),
    # the puu3 form: {wrench: 6 entries, pose: home | [x, y, z]}
    ("puu3-short-wrench", with_load(PUU, "load: {wrench: [0 N, -2 kN, 0 N*m]}"),
     "load.wrench: must hold 6 entries [f_x, f_y, f_z (N), m_x, m_y, m_z (N*m)], not 3 (['0 N', '-2 kN', '0 N*m'])"),
    ("puu3-zero-load", with_load(PUU, "load: {wrench: [0 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m]}"),
     "load.wrench: must not be zero (the loaded case needs a load)"),
    ("puu3-unknown-key", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], poses: home}"),
     "load.poses: unknown key (did you mean 'pose'?); allowed here: wrench, pose"),
    ("puu3-elements", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], elements: 8}"),
     "load.elements: is for planar descriptions only (the 3-PUU's loaded case uses Li & Xu's joint-space "
     "springs, no beam elements): remove it"),
    ("puu3-force-as-moment", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 5 N, 0 N*m, 0 N*m]}"),
     "load.wrench[3]: unit 'N' is a force, expected a moment (N*m) (got '5 N')"),
    ("puu3-missing-wrench", with_load(PUU, "load: {pose: home}"), "load.wrench: missing (required)"),
    ("puu3-short-pose", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], pose: [0 mm, 0 mm]}"),
     "load.pose: must hold 3 entries, not 2 (['0 mm', '0 mm'])"),
    ("puu3-pose-word", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], pose: origin}"),
     "load.pose: must be home or [x, y, z] (m), not 'origin'"),
    ("puu3-pose-out-of-reach", with_load(PUU, "load: {wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m], pose: [0, 0, 0]}"),
     "load.pose: [0.0, 0.0, 0.0] m is out of reach: an actuator leaves its stroke |d_i| <= 0.1 m "
     "(d = [-0.123154 -0.123154 -0.123154])"),
]


@pytest.mark.parametrize("case,text,expected", BAD, ids=[c[0] for c in BAD])
def test_bad_load_block_gives_one_message_and_status_2(case, text, expected, tmp_path, capsys):
    src = tmp_path / "bad.yaml"
    src.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    out.mkdir()
    status = main(["report", str(src), "-o", str(out / "report.html")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert status == 2
    assert len(lines) == 1, lines
    prefix = f"stiffkit report: error: {src}: "
    if expected is None:
        assert lines[0].startswith(prefix + "load.wrench[1]: "), lines[0]
        assert "'heavy'" in lines[0]
    else:
        assert lines[0] == prefix + expected
    assert list(out.iterdir()) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "out"]


# ----------------------------------------------------------------------------- numbers
def test_loaded_case_equals_the_package_called_directly():
    d = loads(LOADED)
    mech = build(d)
    r = analysis.loaded_case(mech, d)
    w = np.array([0.0, -10e3, 0.0])
    eq = loaded.equilibrium(mech, w, elements=8)
    KT = loaded.tangent_stiffness(mech, w, elements=8)
    K = mech.stiffness()
    lin = mech.compliance() @ w
    assert r["status"] == "ok" and r["reason"] == ""
    np.testing.assert_allclose(r["deformed"], eq.displacement, rtol=1e-12, atol=0)
    np.testing.assert_allclose(r["tangent"], KT, rtol=1e-12, atol=1e-12 * np.abs(KT).max())
    np.testing.assert_allclose(r["stiffness"], K, rtol=1e-12, atol=0)
    np.testing.assert_allclose(r["linear"], lin, rtol=1e-12, atol=0)
    assert r["iterations"] == eq.iterations
    # the differences, recomputed from their definitions
    lam = np.linalg.eigvals(np.linalg.solve(K, KT)).real
    np.testing.assert_allclose(r["stiffness_ratios"], np.sort(lam), rtol=1e-9)
    assert r["stiffness_difference"] == pytest.approx(np.max(np.abs(lam - 1)), rel=1e-9)
    L = 0.22                                      # the extent of the Fig. 5 mechanism: x from 0 to 220 mm
    assert r["size"] == pytest.approx(L, rel=1e-12)
    s = np.array([1.0, 1.0, L])
    assert r["displacement_difference"] == pytest.approx(
        np.linalg.norm((eq.displacement - lin) * s) / np.linalg.norm(lin * s), rel=1e-9)
    np.testing.assert_allclose(r["component_difference"], (eq.displacement - lin) / lin, rtol=1e-9)
    # no limit point of these rigid-jointed frames up to 100 times the load (a stable post-buckling path)
    assert r["limit_factor"] is None and r["limit_search"] == analysis.LIMIT_SEARCH
    with pytest.raises(Exception, match="meets no limit point up to 100"):
        loaded.limit_load_factor(mech, w, max_factor=100.0)


def test_elements_reach_the_solver():
    d = loads(with_load(FIG5, "load: {wrench: [0 N, -20 kN, 0 N*m], elements: 2}"))
    mech = build(d)
    r = analysis.loaded_case(mech, d, limit=False)
    w = [0.0, -20e3, 0.0]
    np.testing.assert_allclose(r["deformed"], loaded.equilibrium(mech, w, elements=2).displacement, rtol=1e-12)
    assert not np.allclose(r["deformed"], loaded.equilibrium(mech, w, elements=8).displacement, rtol=1e-6, atol=0)


# ----------------------------------------------------------------------------- warnings
def test_small_load_gives_no_warning(tmp_path):
    status, lines = check(tmp_path, with_load(FIG5, "load: {wrench: [0 N, -2 kN, 0 N*m]}"))
    d = loads(with_load(FIG5, "load: {wrench: [0 N, -2 kN, 0 N*m]}"))
    r = analysis.loaded_case(build(d), d, limit=False)
    assert r["stiffness_difference"] < 0.01 and r["displacement_difference"] < 0.01
    assert status == 0
    assert lines == [f"{tmp_path / 'd.yaml'}: ok, 0 warnings"]


def test_large_load_warns_with_the_computed_percentages(tmp_path):
    text = with_load(FIG5, "load: {wrench: [0 N, -100 kN, 0 N*m]}")
    d = loads(text)
    r = analysis.loaded_case(build(d), d, limit=False)
    s, dd, lam = r["stiffness_difference"], r["displacement_difference"], r["stiffness_ratios"]
    assert s > 0.05 and dd > 0.05                # 100 kN: both over the threshold
    status, lines = check(tmp_path, text)
    assert status == 0
    assert lines == [
        f"{W}load: the tangent stiffness under the load differs from the linear stiffness by {100 * s:.3g} % "
        f"along some direction (K_T / K from {lam[0]:.4g} to {lam[-1]:.4g}), over 5 %: the linear stiffness "
        "does not hold at this load",
        f"{W}load: the deformed displacement differs from the linear one by {100 * dd:.3g} %, over 5 %: the "
        "linear deflection does not hold at this load",
        f"{tmp_path / 'd.yaml'}: ok, 2 warnings"]


def test_example_is_under_the_threshold_and_twice_its_load_over(tmp_path):
    d = loads(LOADED)
    r = analysis.loaded_case(build(d), d, limit=False)
    assert 0.01 < r["stiffness_difference"] < 0.05 and 0.01 < r["displacement_difference"] < 0.05
    assert check(tmp_path, LOADED) == (0, [f"{tmp_path / 'd.yaml'}: ok, 0 warnings"])
    twice = LOADED.replace("wrench: [0 N, -10 kN, 0 N*m]", "wrench: [0 N, -20 kN, 0 N*m]")
    assert twice != LOADED
    status, lines = check(tmp_path, twice)
    assert status == 0 and len(lines) == 2 and lines[0].startswith(f"{W}load: the tangent stiffness")


def test_load_beyond_the_limit_point_is_a_warning_not_a_crash(tmp_path):
    text = with_load(ARCH, "load: {wrench: [0 N, -1 kN, 0 N*m]}")
    d = loads(text)
    mech = build(d)
    from stiffkit.errors import LimitLoadError
    with pytest.raises(LimitLoadError) as info:
        loaded.equilibrium(mech, [0.0, -1000.0, 0.0])
    f = info.value.factor
    assert 0.1 < f < 0.2                          # about 160 N of the 1 kN
    r = analysis.loaded_case(mech, d)
    assert r["status"] == "limit" and r["limit_factor"] == f and r["tangent"] is None
    reason = (f"the load is beyond the first limit point at load factor {f:.4g}: there is no stable "
              "equilibrium under it (a buckling-type limit)")
    assert r["reason"] == reason
    assert plausibility.loaded_warnings(r) == [{"path": "load.wrench", "message": reason}]
    status, lines = check(tmp_path, text)
    assert status == 0
    assert lines == [f"{W}load.wrench: {reason}", f"{tmp_path / 'd.yaml'}: ok, 1 warning"]
    # below the limit the same arch has an equilibrium, and its limit factor is the one above, rescaled
    d2 = loads(with_load(ARCH, "load: {wrench: [0 N, -100 N, 0 N*m]}"))
    r2 = analysis.loaded_case(build(d2), d2)
    assert r2["status"] == "ok"
    assert r2["limit_factor"] == pytest.approx(10 * f, rel=1e-3)


# ----------------------------------------------------------------------------- the 3-PUU
def _puu_desc(wrench, pose="home"):
    """The puu3 example with a load block in the normalised form ``loaded_case`` reads."""
    d = loads(PUU)
    d["load"] = {"wrench": list(map(float, wrench)), "pose": pose}
    return d


def test_puu3_load_block_reaches_the_analysis():
    text = with_load(PUU, "load: {wrench: [0 N, 0 N, -200 N, 0 N*m, 0 N*m, 0 N*m], pose: [20 mm, 0 mm, -240 mm]}")
    d = loads(text)
    r = analysis.loaded_case(build(d), d, limit=False)
    assert r == analysis.loaded_case(build(d), _puu_desc([0, 0, -200, 0, 0, 0], [0.02, 0.0, -0.24]), limit=False)
    assert r["status"] == "ok" and r["pose"] == [0.02, 0.0, -0.24] and r["elements"] is None


def test_puu3_components_of_round_off_get_no_relative_difference():
    d = loads(PUU_LOADED)
    r = analysis.loaded_case(build(d), d, limit=False)
    lin = np.abs(np.array(r["linear"]) * np.array([1.0] * 3 + [r["size"]] * 3))
    small = lin <= analysis.ROUND_OFF_COMPONENT * np.linalg.norm(lin)
    assert small.tolist() == [False, True, True, True, False, True]     # x and the tilt about y only
    assert [x is None for x in r["component_difference"]] == small.tolist()
    i = [0, 4]
    np.testing.assert_allclose(np.array(r["component_difference"])[i].astype(float),
                               (np.array(r["deformed"])[i] - np.array(r["linear"])[i]) / np.array(r["linear"])[i],
                               rtol=1e-12)


def test_puu3_example_warns_with_the_computed_percentage(tmp_path):
    d = loads(PUU_LOADED)
    r = analysis.loaded_case(build(d), d, limit=False)
    s, dd, lam = r["stiffness_difference"], r["displacement_difference"], r["stiffness_ratios"]
    assert s > 0.05 and dd < 0.05                 # 20 N: the stiffness changes, the deflection hardly
    status, lines = check(tmp_path, PUU_LOADED)
    assert status == 0
    assert lines == [
        f"{W}load: the tangent stiffness under the load differs from the linear stiffness by {100 * s:.3g} % "
        f"along some direction (K_T / K from {lam[0]:.4g} to {lam[-1]:.4g}), over 5 %: the linear stiffness "
        "does not hold at this load",
        f"{tmp_path / 'd.yaml'}: ok, 1 warning"]
    # a tenth of the load: under the threshold, no warning
    small = PUU_LOADED.replace("wrench: [20 N, 0 N, 0 N,", "wrench: [1 N, 0 N, 0 N,")
    assert small != PUU_LOADED
    assert check(tmp_path, small) == (0, [f"{tmp_path / 'd.yaml'}: ok, 0 warnings"])
    # beyond the limit point (about 1.7 kN): a warning, not a crash
    big = PUU_LOADED.replace("wrench: [20 N, 0 N, 0 N,", "wrench: [3 kN, 0 N, 0 N,")
    status, lines = check(tmp_path, big)
    assert status == 0 and len(lines) == 2
    assert lines[0].startswith(f"{W}load.wrench: the load is beyond the first limit point at load factor ")


def test_puu3_loaded_case_equals_the_package_called_directly():
    from stiffkit.puu import loaded as puu_loaded
    w = [20.0, 0.0, 0.0, 0.0, 0.0, 0.0]                  # Li & Xu's 20 N
    d = _puu_desc(w)
    model = build(d)
    r = analysis.loaded_case(model, d)
    home = model.home()
    eq = puu_loaded.equilibrium(model, home, w)
    K = model.stiffness(home)
    lin = np.linalg.solve(K, w)
    assert r["status"] == "ok" and r["reason"] == "" and r["elements"] is None
    np.testing.assert_allclose(r["pose"], home, rtol=0, atol=0)
    np.testing.assert_allclose(r["deformed"], eq.x, rtol=1e-12, atol=0)
    np.testing.assert_allclose(r["tangent"], eq.tangent, rtol=1e-12, atol=0)
    np.testing.assert_allclose(r["stiffness"], K, rtol=1e-12, atol=0)
    np.testing.assert_allclose(r["linear"], lin, rtol=1e-9, atol=1e-12 * np.abs(lin).max())
    assert r["iterations"] == eq.iterations
    lam = scipy.linalg.eigh(eq.tangent, K, eigvals_only=True)
    np.testing.assert_allclose(r["stiffness_ratios"], lam, rtol=1e-9)
    assert r["stiffness_difference"] == pytest.approx(np.max(np.abs(lam - 1)), rel=1e-9)
    assert r["size"] == model.l
    s = np.array([1.0] * 3 + [model.l] * 3)
    assert r["displacement_difference"] == pytest.approx(
        np.linalg.norm((eq.x - lin) * s) / np.linalg.norm(lin * s), rel=1e-6)
    # the tilt under f_x: the plate's soft directions change by over 5 % already at 20 N (a warning)
    assert r["stiffness_difference"] > 0.05
    assert r["limit_factor"] == pytest.approx(puu_loaded.limit_load_factor(model, home, w, max_factor=100.0),
                                              rel=1e-9)
    assert 50 < r["limit_factor"] < 100                   # the fold of the tilt near 1.7 kN
    assert any(x["message"].startswith("the tangent stiffness") for x in plausibility.loaded_warnings(r))


def test_puu3_loaded_case_at_a_pose_and_beyond_the_limit():
    p = [0.02, 0.0, -0.24]
    d = _puu_desc([0.0, 0.0, -200.0, 0.0, 0.0, 0.0], p)
    r = analysis.loaded_case(build(d), d, limit=False)
    assert r["status"] == "ok" and r["pose"] == p and r["limit_factor"] is None
    d = _puu_desc([3000.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    r = analysis.loaded_case(build(d), d)
    assert r["status"] == "limit" and r["tangent"] is None and 0.4 < r["limit_factor"] < 0.7
    assert r["reason"].startswith("the load is beyond the first limit point at load factor")


# ----------------------------------------------------------------------------- the page (a kernel)
def test_report_page_of_a_load_beyond_the_limit(tmp_path):
    src = tmp_path / "arch.yaml"
    src.write_text(with_load(ARCH, "load: {wrench: [0 N, -1 kN, 0 N*m]}"), encoding="utf-8")
    out = tmp_path / "out" / "arch.html"
    out.parent.mkdir()
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["report", str(src), "-o", str(out)]) == 0
    res = read_results(out.with_suffix(".ipynb"))["loaded"]
    assert res["status"] == "limit" and res["tangent"] is None
    f = res["limit_factor"]
    lines = err.getvalue().strip().splitlines()
    assert lines[0] == (f"{W}load.wrench: the load is beyond the first limit point at load factor {f:.4g}: "
                        "there is no stable equilibrium under it (a buckling-type limit)")
    page = out.read_text()
    assert page.index("1 plausibility warning") < page.index("<h2>Under load</h2>") < page.index(
        f"<b>The load is beyond the first limit point at load factor {f:.4g}")
    assert "Traceback" not in page and "Error" not in page
