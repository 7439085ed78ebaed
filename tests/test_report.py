"""End-to-end: ``stiffkit report`` on the examples (and a spatial description).

Every report run starts a kernel (a few seconds each), so the tests share
runs: each module-scoped fixture below is one report, read by every test
that needs that page or its numbers.

* ``fig5``: Fig. 5 of Nagai & Liu with the load block of ``fig5-loaded.yaml``
  (the linear results and the loaded case of one page), run while a user-level
  kernelspec called ``python3`` points at ``/bin/false`` (the report must not
  use it);
* ``puu``: the 3-PUU example on a coarse workspace grid (the file itself asks
  for the paper's 51^3 poses) with the load block of ``puu3-loaded.yaml``;
* ``spatial``, ``fig5p`` (Fig. 5 with passive joints: singular), and one run
  each for the cantilever, the bare-number warnings and the free plate.

The numbers read back from the executed notebooks are compared with the
package's own results.
"""
from __future__ import annotations

import contextlib
import html.parser
import io
import json
import math
import re
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

from stiffkit import __version__
from stiffkit.cli import main
from stiffkit.report import read_results
from stiffkit.report.display import PROTOCOL_PREFIX
from stiffkit.report.execute import sha256_of

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

SPATIAL = (EXAMPLES / "spatial-three-rods.yaml").read_text()
FIG5 = (EXAMPLES / "fig5-nagai-liu.yaml").read_text()
FIG5P = FIG5.replace("joints: [rigid, rigid, rigid]", "joints: [2e4 N*m/rad, passive, passive]")
W = "stiffkit report: warning: "


def _block(path: Path, key: str) -> str:
    """The top-level block ``key:`` of an example file, as written there (up to the next blank line)."""
    text = path.read_text()
    start = text.index(f"\n{key}:") + 1
    end = text.find("\n\n", start)
    return text[start:end if end >= 0 else len(text)].rstrip("\n") + "\n"


#: the load blocks of the two loaded examples
FIG5_LOAD = _block(EXAMPLES / "fig5-loaded.yaml", "load")
PUU_LOAD = _block(EXAMPLES / "puu3-loaded.yaml", "load")


def _run(tmp: Path, name: str, text: str, *extra: str) -> tuple[Path, dict]:
    src = tmp / f"{name}.yaml"
    src.write_text(text, encoding="utf-8")
    out = tmp / "out" / f"{name}.html"
    out.parent.mkdir(exist_ok=True)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["report", str(src), "-o", str(out), *extra]) == 0
    (tmp / "stderr.txt").write_text(err.getvalue())
    return out, read_results(out.with_suffix(".ipynb"))


def _messages(out: Path) -> list[str]:
    """The command's own lines on stderr (warnings, errors, the summary), without progress bars."""
    text = (out.parent.parent / "stderr.txt").read_text()
    return [line for line in text.splitlines() if line.startswith(("stiffkit report:", "wrote "))]


@pytest.fixture(scope="module")
def fig5(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fig5")
    # a user-level kernelspec called python3 that points elsewhere: never used (issue 14 item 2)
    spec = tmp / "jupyter" / "kernels" / "python3"
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(json.dumps({"argv": ["/bin/false", "-f", "{connection_file}"],
                                                  "display_name": "another python", "language": "python"}))
    text = FIG5.rstrip("\n") + "\n\n" + FIG5_LOAD
    assert "load:" in text and "elements: 8" in text
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("JUPYTER_PATH", str(tmp / "jupyter"))
        mp.setenv("JUPYTER_DATA_DIR", str(tmp / "jupyter"))
        return _run(tmp, "fig5", text)


@pytest.fixture(scope="module")
def puu(tmp_path_factory):
    text = (EXAMPLES / "puu3-default.yaml").read_text()
    coarse = text.replace("step: 2 mm", "step: 10 mm").replace("n: 61", "n: 21")
    assert coarse != text
    coarse = coarse.rstrip("\n") + "\n\n" + PUU_LOAD
    return _run(tmp_path_factory.mktemp("puu"), "puu3", coarse, "--progress")


@pytest.fixture(scope="module")
def spatial(tmp_path_factory):
    return _run(tmp_path_factory.mktemp("spatial"), "spatial", SPATIAL)


@pytest.fixture(scope="module")
def fig5p(tmp_path_factory):
    """Fig. 5 with its real joints (11, 21 active, the others passive): the plate turns freely about P."""
    assert FIG5P != FIG5
    return _run(tmp_path_factory.mktemp("fig5p"), "fig5p", FIG5P)


# ----------------------------------------------------------------------------- numbers
def test_fig5_numbers_match_the_package(fig5):
    from stiffkit.papers import nagai_liu as nl
    _, r = fig5
    mech = nl.case_mechanism("I")
    K, C = mech.stiffness(), mech.compliance()
    # the file gives 220 mm where the package computes L11 + L22: equal to round-off only
    np.testing.assert_allclose(r["stiffness"], K, rtol=1e-12, atol=1e-12 * np.abs(K).max())
    np.testing.assert_allclose(r["compliance"], C, rtol=1e-12, atol=1e-12 * np.abs(C).max())
    # Table II as printed (proposed method), to the printed digits
    assert np.max(nl.matrix_scale_error(np.array(r["compliance"]), nl.PRINTED["II"]["proposed"])) < 2e-4
    np.testing.assert_allclose(r["point"], [nl.L11, nl.L12])
    Ct = mech.translational_compliance()
    np.testing.assert_allclose(r["translational_compliance"], Ct, rtol=1e-12, atol=1e-12 * np.abs(Ct).max())
    np.testing.assert_allclose(r["ellipse"]["semi_axes"], np.linalg.eigvalsh(Ct)[::-1], rtol=1e-12)
    np.testing.assert_allclose(r["eigen"]["values"], np.linalg.eigvalsh(mech.stiffness()), rtol=1e-9)
    assert [d["name"] for d in r["deflections"]] == ["100 N along x", "100 N along y", "1 N*m about z"]
    for d, w in zip(r["deflections"], ([100, 0, 0], [0, 100, 0], [0, 0, 1])):
        np.testing.assert_allclose(d["wrench"], w)
        t = C @ np.array(w, float)
        np.testing.assert_allclose(d["twist"], t, rtol=1e-12, atol=1e-12 * np.abs(t).max())


def test_puu3_numbers_match_the_package(puu):
    from stiffkit import indices
    from stiffkit.puu import PUU3
    _, r = puu
    m = PUU3()
    np.testing.assert_allclose(r["home"], m.home(), atol=1e-15)
    poses = [m.home(), np.array([0.03, 0.0, -0.25])]
    assert len(r["poses"]) == 2
    for rp, p in zip(r["poses"], poses):
        np.testing.assert_allclose(rp["pose"], p, atol=1e-15)
        K = m.stiffness(p)
        np.testing.assert_allclose(rp["stiffness"], K, rtol=1e-12, atol=1e-9 * np.abs(K).max())
        np.testing.assert_allclose(rp["d"], m.ik(p), atol=1e-15)
        np.testing.assert_allclose(rp["extremes"], m.eigen_extremes(p), rtol=1e-9)
        for d, w in zip(rp["deflections"], ([0, 0, -100, 0, 0, 0], [100, 0, 0, 0, 0, 0])):
            t = m.displacement(p, w)
            np.testing.assert_allclose(d["twist"], t, rtol=1e-8, atol=1e-10 * np.abs(t).max())
    lo, hi = indices.global_extremes(m, edge=0.1, step=0.01)
    ws = r["workspace"]
    assert (ws["edge"], ws["step"], ws["points"]) == (0.1, 0.01, 11 ** 3)
    np.testing.assert_allclose([ws["min"], ws["max"]], [lo, hi], rtol=1e-12)
    em = indices.eigen_map(m, m.home()[2], 0.15, 21)
    np.testing.assert_allclose(np.array(r["map"]["min"], dtype=float), em["min"], rtol=1e-12, equal_nan=True)
    np.testing.assert_allclose(np.array(r["map"]["max"], dtype=float), em["max"], rtol=1e-12, equal_nan=True)


def test_puu3_leg_loads_in_the_report(puu):
    """Issue 14 item 7: actuator, leg and joint loads of every pose and load case, from Li & Xu's model."""
    from stiffkit.puu import PUU3
    from stiffkit.report.puu_loads import leg_loads
    out, r = puu
    m = PUU3()
    for rp in r["poses"]:
        assert [c["name"] for c in rp["internal"]] == ["100 N down", "100 N along x"]
        for c, d in zip(rp["internal"], rp["deflections"]):
            ref = leg_loads(m, rp["pose"], d["twist"])
            for got, want in zip(c["legs"], ref["legs"]):
                for key in ("actuator_force", "axial", "couple", "torsion", "bending_max", "axial_stress"):
                    assert got[key] == pytest.approx(want[key], rel=1e-9, abs=1e-9 * ref["moment_scale"]), key
                # the example gives leg_diameter: 16 mm (a solid bar: A is its area to 3 digits)
                assert got["bending_stress"] == pytest.approx(
                    got["bending_max"] * 0.008 / c["section"]["I"], rel=1e-12, abs=1e-300)
                assert c["section"]["diameter"] == pytest.approx(0.016, rel=1e-15)
            np.testing.assert_allclose(c["wrench"], d["wrench"], rtol=1e-9, atol=1e-9)
    page = out.read_text()
    assert "Leg, actuator and joint loads under the load cases" in page
    assert "Li &amp; Xu&#x27;s joint-space model" in page or "Li &amp; Xu's joint-space model" in page
    assert page.count("Force and moment at each end of each leg") == 2 * 2       # poses x load cases
    assert page.count("outer fibre of the round leg, d = 16 mm") == 2 * 2


def test_spatial_numbers_match_the_package(spatial):
    from stiffkit.screws import eigenscrews
    from stiffkit.spatial import Arm, Beam, Joint, Mechanism
    _, r = spatial
    rod = Beam.circular(210e9, 81e9, 0.012)
    flat = Beam(210e9, 81e9, 1.2e-4, 1.0e-9, 4.0e-9, 2.5e-9, y_axis=(0, 0, 1))
    z, x, y = (0, 0, 1), (1, 0, 0), (0, 1, 0)
    P = (0.3, 0, 0)
    arms = [Arm([(0, 0, 0), P], [Joint("R", z, math.inf), Joint("R", z, math.inf)], [rod]),
            Arm([(0.3, 0.3, 0), P], [Joint("R", z, 2e4), Joint("R", x, 0)], [flat]),
            Arm([(0.3, 0, -0.3), P], [Joint("P", z, 1e6), Joint("R", y, math.inf)], [rod])]
    mech = Mechanism(arms, P)
    K = mech.stiffness()
    np.testing.assert_allclose(r["stiffness"], K, rtol=1e-12, atol=1e-12 * np.abs(K).max())
    C = mech.compliance()
    np.testing.assert_allclose(r["compliance"], C, rtol=1e-10, atol=1e-12 * np.abs(C).max())
    es = eigenscrews(K)
    np.testing.assert_allclose(r["eigenscrews"]["eigenstiffness"], es.eigenstiffness, rtol=1e-9)
    np.testing.assert_allclose(r["eigenscrews"]["spring_constant"], es.spring_constant, rtol=1e-9)
    t = C @ [0, 0, -10, 0, 0, 0]
    np.testing.assert_allclose(r["deflections"][0]["twist"], t, rtol=1e-10, atol=1e-10 * np.abs(t).max())


# ----------------------------------------------------------------------------- the pages
class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.urls, self.tags, self.imgs = [], [], 0

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        for k, v in attrs:
            if k in ("src", "href", "srcset", "data", "action", "poster"):
                self.urls.append((tag, v or ""))
        if tag == "img":
            self.imgs += 1


@pytest.mark.parametrize("which", ["fig5", "puu", "spatial"])
def test_html_is_self_contained(which, request):
    out, _ = request.getfixturevalue(which)
    text = out.read_text(encoding="utf-8")
    p = _Links()
    p.feed(text)
    external = [(t, u) for t, u in p.urls if not u.startswith(("data:", "#"))]
    assert external == []
    assert "script" not in p.tags and "iframe" not in p.tags and "link" not in p.tags
    assert not re.search(r"url\(\s*['\"]?(https?:)?//", text)      # no CSS fetches
    assert "@import" not in text
    assert p.imgs >= 2
    assert "<main>" in text


@pytest.mark.parametrize("which,src", [("fig5", "fig5.yaml"), ("puu", "puu3.yaml")])
def test_footer_traces_the_input(which, src, request):
    out, _ = request.getfixturevalue(which)
    text = out.read_text(encoding="utf-8")
    sha = sha256_of(out.parent.parent / src)
    assert f"stiffkit {__version__}" in text and sha in text
    nb = nbformat.read(str(out.with_suffix(".ipynb")), as_version=4)
    injected = [c for c in nb.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert len(injected) == 1 and sha in injected[0].source
    assert "PROGRESS_PROTOCOL = False" in injected[0].source      # re-runs in Jupyter use tqdm


def test_executed_notebook_is_clean(puu):
    out, _ = puu
    nb = nbformat.read(str(out.with_suffix(".ipynb")), as_version=4)
    for c in nb.cells:
        for o in c.get("outputs", []):
            assert o["output_type"] != "error"
            assert PROTOCOL_PREFIX not in str(o.get("text", ""))
    assert sorted(p.name for p in out.parent.iterdir()) == ["puu3.html", "puu3.ipynb"]   # no temp files


def test_progress_bar_on_stderr(puu):
    out, _ = puu
    err = (out.parent.parent / "stderr.txt").read_text()
    assert "usable workspace" in err and "/11 [" in err        # tqdm over the 11 z-slices
    assert f"wrote {out}" in err


def test_singular_planar_report(fig5p):
    """Fig. 5 with its real joints (11, 21 active, the others passive): the plate turns freely about P."""
    from stiffkit.papers import nagai_liu as nl
    out, r = fig5p
    mech = nl.fig5_mechanism(nl.section("I"), joints=[2e4, 0, 0, 2e4, 0, 0])
    K = mech.stiffness()
    np.testing.assert_allclose(r["stiffness"], K, rtol=1e-12, atol=1e-12 * np.abs(K).max())
    assert r["compliance"] is None and "singular" in r["singular"]
    np.testing.assert_allclose(np.abs(r["eigen"]["free_motions"]), [[0, 0, 1]], atol=1e-12)
    Ct = mech.translational_compliance()
    np.testing.assert_allclose(r["translational_compliance"], Ct, rtol=1e-12, atol=1e-12 * np.abs(Ct).max())
    fx, fy, mz = r["deflections"]
    np.testing.assert_allclose(fx["twist"][:2], Ct @ [100, 0], rtol=1e-12, atol=1e-12 * np.abs(Ct).max() * 100)
    assert fx["note"].startswith("minimum-norm")
    assert mz["twist"] is None and mz["note"].startswith("no static equilibrium")
    assert "The stiffness is singular" in out.read_text()


# ----------------------------------------------------------------------------- issue 14: what an engineer signs
def test_internal_loads_balance_the_load(fig5):
    """The arms' shares add up to the applied load; each joint carries the arm wrench about itself."""
    _, r = fig5
    for case, d in zip(r["internal"], r["deflections"]):
        total = np.sum([a["wrench"] for a in case["arms"]], axis=0)
        np.testing.assert_allclose(total, d["wrench"], atol=1e-9 * max(1.0, np.abs(d["wrench"]).max()))
        for a in case["arms"]:
            f, m = np.asarray(a["wrench"][:2]), a["wrench"][2]
            for link in a["links"]:
                assert link["force"] == pytest.approx(f.tolist(), rel=1e-12, abs=1e-9)
            # the last joint sits at P: it carries the arm's moment about P
            assert a["joints"][-1]["load"] == pytest.approx(m, rel=1e-9, abs=1e-9)


def test_bending_stress_of_a_cantilever(tmp_path):
    """One clamped link of Fig. 5's section, 100 N across its tip: M = F L at the base, sigma = M (h/2) / I."""
    text = ("kind: planar\nsections: {s: {E: 200 GPa, height: 16 mm, width: 12 mm}}\n"
            "arms:\n  - points: [[0 mm, 0 mm], [100 mm, 0 mm]]\n    joints: [rigid, rigid]\n"
            "    links: [{section: s}]\nloads:\n  - {name: tip, force: [0 N, 100 N]}\n")
    out, r = _run(tmp_path, "cantilever", text)
    link = r["internal"][0]["arms"][0]["links"][0]
    I = 0.012 * 0.016 ** 3 / 12
    assert link["moment_start"] == pytest.approx(100 * 0.1, rel=1e-12)
    assert link["moment_end"] == pytest.approx(0.0, abs=1e-12)
    assert link["bending_stress"] == pytest.approx(10.0 * 0.008 / I, rel=1e-12)     # 19.53 MPa
    assert "19.531 MPa" in out.read_text()


def test_passive_joints_carry_no_load(fig5p):
    _, r = fig5p
    fx = r["internal"][0]
    for a in fx["arms"]:
        for j in a["joints"]:
            if j["kind"] == "passive":
                assert abs(j["load"]) <= 1e-9 * 100 * 0.22
            else:
                assert j["motion"] == pytest.approx(j["load"] / 2e4, rel=1e-12)
    assert r["internal"][2]["arms"] is None              # the moment has no equilibrium: no internal loads


def test_spatial_internal_loads_and_stress(spatial):
    _, r = spatial
    for case, d in zip(r["internal"], r["deflections"]):
        total = np.sum([a["wrench"] for a in case["arms"]], axis=0)
        np.testing.assert_allclose(total, d["wrench"], atol=1e-9 * max(1.0, np.abs(d["wrench"]).max()))
        passive = [j for a in case["arms"] for j in a["joints"] if j["kind"] == "passive"]
        assert passive and all(abs(j["load"]) < 1e-9 for j in passive)
    rod = r["internal"][0]["arms"][0]["links"][0]
    d = 0.012
    assert rod["bending_stress"] == pytest.approx(rod["bending_max"] * (d / 2) / (math.pi * d ** 4 / 64), rel=1e-12)


def test_warnings_at_the_top_of_the_page_and_on_the_terminal(tmp_path):
    text = (EXAMPLES / "fig5-nagai-liu.yaml").read_text().replace("height: 16 mm ", "height: 16 ")
    out, _ = _run(tmp_path, "h16", text)
    page = out.read_text()
    assert "5 plausibility warnings" in page
    assert page.index("5 plausibility warnings") < page.index("The mechanism")
    assert "sections.case_I.height" in page
    err = (tmp_path / "stderr.txt").read_text().splitlines()
    assert err[0] == ("stiffkit report: warning: sections.case_I.height: the bare number 16 is read as 16 m; "
                      "if you meant millimetres, write '16 mm'")
    assert re.fullmatch(rf"wrote {re.escape(str(out))}: K_min \S+ N/m along \(-?\d\.\d\d, -?\d\.\d\d\), "
                        r"5 warnings \(.*\)", err[-1])


def test_page_shows_input_conditioning_and_clean_numbers(fig5, puu):
    out, r = fig5
    page = out.read_text()
    assert "height: 16 mm" in page                     # the input echoed in the user's own units
    assert "Conditioning" in page and "κ<sub>t</sub>" in page
    c = r["conditioning"]
    C = np.asarray(r["translational_compliance"])
    w = np.linalg.eigvalsh(C)
    assert c["translational"] == pytest.approx(w[-1] / w[0], rel=1e-12)
    assert c["k_min"] == pytest.approx(1 / w[-1], rel=1e-12)
    for o, _ in (fig5, puu):
        text = o.read_text()
        assert "^" not in re.sub(r"<pre>.*?</pre>", "", text, flags=re.S)     # no raw caret exponents
        assert not re.search(r">-0(\.0*)?( |<)", text)                       # no "-0" / "-0.0" cell
        assert "sk-scroll" in text                                           # tables scroll, never overflow


def test_singular_report_has_no_empty_ellipse_section(tmp_path):
    """Arm 1 all passive, arm 2 pinned at both ends of its last link: P slides freely along y."""
    text = (EXAMPLES / "fig5-nagai-liu.yaml").read_text().replace(
        "joints: [rigid, rigid, rigid]", "joints: [passive, passive, passive]", 1).replace(
        "joints: [rigid, rigid, rigid]", "joints: [rigid, passive, passive]", 1)
    out, r = _run(tmp_path, "free", text)
    assert r["deflections"][0]["twist"] is not None          # 100 N along x: a finite deflection
    assert r["deflections"][1]["twist"] is None              # 100 N along y drives the free motion
    assert r["translational_compliance"] is None and r["ellipse"] is None
    page = out.read_text()
    part = page[page.index("Compliance ellipse</h2>"):page.index("Deflections under the load cases")]
    assert "No compliance ellipse" in part and "moves freely along" in part and "<img" not in part


def test_kernel_is_this_interpreter_whatever_kernelspecs_exist(fig5):
    """The fig5 run had a user-level kernelspec called python3 pointing at /bin/false: it was not used."""
    out, r = fig5
    spec = out.parent.parent / "jupyter" / "kernels" / "python3" / "kernel.json"
    assert json.loads(spec.read_text())["argv"][0] == "/bin/false"
    import stiffkit
    assert r["environment"]["python"] == sys.executable
    assert r["environment"]["stiffkit"] == stiffkit.__file__


# ----------------------------------------------------------------------------- the loaded case on the page
def test_report_page_shows_the_loaded_case(fig5):
    from stiffkit import loaded
    from stiffkit.report.build import build
    from stiffkit.report.schema import loads
    out, res = fig5
    lines = _messages(out)
    assert len(lines) == 1 and ", 0 warnings (" in lines[0], lines
    mech = build(loads((EXAMPLES / "fig5-loaded.yaml").read_text()))    # the same mechanism
    w = [0.0, -10e3, 0.0]
    np.testing.assert_allclose(res["loaded"]["deformed"], loaded.equilibrium(mech, w).displacement, rtol=1e-10)
    np.testing.assert_allclose(res["loaded"]["tangent"], loaded.tangent_stiffness(mech, w), rtol=1e-10,
                               atol=1e-10 * np.abs(res["loaded"]["tangent"]).max())
    page = out.read_text()
    assert page.index("No plausibility warning") < page.index("<h2>The mechanism</h2>") < page.index(
        "<h2>Under load</h2>")
    for text in ("under the load</caption>", "Linear stiffness K", "deformed equilibrium",
                 "linear, C w", "How far the linear result holds", "none up to 100 × the load"):
        assert text in page, text


def test_report_page_shows_the_puu3_loaded_case(puu):
    from stiffkit.display import fmt_html
    from stiffkit.puu import loaded as puu_loaded
    from stiffkit.report import analysis
    from stiffkit.report.build import build
    from stiffkit.report.schema import loads
    out, r = puu
    lines = _messages(out)
    assert len(lines) == 2 and lines[0].startswith(f"{W}load: the tangent stiffness under the load differs")
    assert ", 1 warning (" in lines[1], lines
    res = r["loaded"]
    d = loads((out.parent.parent / "puu3.yaml").read_text())
    assert res == analysis.jsonable(analysis.loaded_case(build(d), d))
    model = build(d)
    eq = puu_loaded.equilibrium(model, model.home(), [20.0, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(res["deformed"], eq.x, rtol=1e-10)
    page = out.read_text()
    assert page.index("1 plausibility warning") < page.index("<h2>The machine</h2>") < page.index(
        "<h2>Under load</h2>")
    assert page.index("<h2>Under load</h2>") < page.index("Displacement of P: linear and under load")
    for text in ("Tangent stiffness K<sub>T</sub> under the load", "Linear stiffness K", "deformed equilibrium",
                 "linear, C w",
                 "How far the linear result holds", "pose of P", "f<sub>z</sub>", "θ<sub>y</sub> (rad)",
                 "the leg length l", f"{fmt_html(res['limit_factor'], 4)} × the load (the first limit point"):
        assert text in page, text
    assert "beam elements per flexible link" not in page
    assert "Traceback" not in page and "array(" not in page


def test_the_handed_over_analysis_leaves_no_file(tmp_path, monkeypatch):
    # the command computes the analysis while the kernel boots and hands it over in a private temporary
    # folder (stiffkit.report.handover): gone when the command returns, and the numbers are the package's
    import tempfile
    private = tmp_path / "tmp"
    private.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(private))
    out, res = _run(tmp_path, "fig5", (EXAMPLES / "fig5-nagai-liu.yaml").read_text())
    assert list(private.iterdir()) == []
    from stiffkit.report import analysis, build, schema
    desc, _, _ = schema.read_description(tmp_path / "fig5.yaml")
    direct = analysis.planar.__wrapped__(build.build(desc), desc)
    assert np.allclose(np.array(res["stiffness"], float), np.array(direct["stiffness"], float), rtol=1e-12)
