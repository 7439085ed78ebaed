"""Bad description files: one message naming the key path, exit status 2, nothing written.

Every case is a small edit of an example file; none reaches the notebook
kernel (validation and the model check come first), so these tests are fast.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from stiffkit.cli import main
from stiffkit.report import DescriptionError, loads
from stiffkit.report.units import UnitError, parse_quantity

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FIG5 = (EXAMPLES / "fig5-nagai-liu.yaml").read_text()
PUU = (EXAMPLES / "puu3-default.yaml").read_text()
SPATIAL = (EXAMPLES / "spatial-three-rods.yaml").read_text()
ARM1_LINKS = "    links: [{section: case_I}, {section: case_I}]\n  - points: [[220"
ARM2_LINKS = "    links: [{section: case_I}, {section: case_I}]\n\npoint"


def edit(text: str, old: str, new: str, count: int = 1) -> str:
    assert old in text, old
    return text.replace(old, new, count)


#: (id, file text, expected message after "FILE: ")
CASES = [
    ("yaml-syntax", edit(FIG5, "point: [100 mm, 120 mm]", "point: [100 mm, 120 mm"),
     "line 30, column 1: YAML syntax error: expected ',' or ']', but got '<scalar>' "
     "(while parsing a flow sequence that starts at line 28, column 8)"),
    ("yaml-indent", edit(FIG5, "  - name: 100 N along y", " - name: 100 N along y"),
     "line 33, column 2: YAML syntax error: expected <block end>, but found '<block sequence start>' "
     "(while parsing a block mapping that starts at line 7, column 1)"),
    ("duplicate-key", edit(FIG5, "point: [100 mm, 120 mm]", "point: [100 mm, 120 mm]\npoint: [0, 0]"),
     "line 29, column 1: point: duplicate key"),
    ("unknown-key-top", edit(FIG5, "point:", "piont:"),
     "piont: unknown key (did you mean 'point'?); allowed here: kind, arms, stiffkit, name, description, "
     "sections, point, loads"),
    ("unknown-key-nested", edit(FIG5, ARM1_LINKS, ARM1_LINKS.replace("links:", "link:")),
     "arms[0].link: unknown key (did you mean 'links'?); allowed here: points, joints, links"),
    ("missing-key", edit(FIG5, "    joints: [rigid, rigid, rigid]\n" + ARM2_LINKS, ARM2_LINKS),
     "arms[1].joints: missing (required)"),
    ("missing-kind", edit(FIG5, "kind: planar\n", ""), "kind: missing (required): one of planar, spatial, puu3"),
    ("unknown-kind", edit(FIG5, "kind: planar", "kind: planer"),
     "kind: must be one of planar, spatial, puu3 (got 'planer')"),
    ("wrong-type", edit(FIG5, "[220 mm, 120 mm], [100", "220 mm, [100"),
     "arms[1].points[1]: must be a list, not the string '220 mm'"),
    ("wrong-unit-section", edit(FIG5, "E: 200 GPa", "E: 200 mm"),
     "sections.case_I.E: unit 'mm' is a length, expected a pressure (Pa, MPa, GPa) (got '200 mm')"),
    ("wrong-unit-inline", edit(FIG5, ARM2_LINKS, ARM2_LINKS.replace("{section: case_I}, ",
                                                                    "{E: 200 GPa, height: 200 GPa, width: 12 mm}, ")),
     "arms[1].links[0].height: unit 'GPa' is a pressure, expected a length (m, mm, ...) (got '200 GPa')"),
    ("unknown-unit", edit(FIG5, "width: 12 mm", "width: 12 furlongs"),
     "sections.case_I.width: unknown unit 'furlongs' (known: GPa, MN, MPa, N, Pa, cm, deg, kN, kPa, km, m, "
     "mN, mm, mrad, rad, um, °, µm) (got '12 furlongs')"),
    ("negative-height", edit(FIG5, ARM2_LINKS, ARM2_LINKS.replace("{section: case_I}, ",
                                                                  "{E: 200 GPa, height: -16 mm, width: 12 mm}, ")),
     "arms[1].links[0].height: must be > 0 (got '-16 mm')"),
    ("negative-joint", edit(FIG5, "joints: [rigid, rigid, rigid]", "joints: [-5 N*m/rad, rigid, rigid]"),
     "arms[0].joints[0]: must be >= 0 (got '-5 N*m/rad'; 0 or 'passive' is a passive joint, 'rigid' a rigid one)"),
    ("misspelt-joint", edit(FIG5, "joints: [rigid, rigid, rigid]", "joints: [Rigid, rigid, rigid]"),
     "arms[0].joints[0]: must be 'passive', 'rigid' or a stiffness such as '1e4 N*m/rad' (got 'Rigid')"),
    ("wrong-type-bool", edit(FIG5, "width: 12 mm", "width: yes"),
     "sections.case_I.width: must be a length (a number in m or a string such as '16 mm'), not the boolean True"),
    ("coincident-points", edit(FIG5, "[[0 mm, 0 mm], [100 mm, 0 mm]", "[[0 mm, 0 mm], [0 mm, 0 mm]"),
     "arms[0].points[1]: coincides with points[0]: link 0 has length 0"),
    ("unknown-section", edit(FIG5, "{section: case_I}", "{section: case_1}"),
     "arms[0].links[0].section: unknown section 'case_1' (sections: case_I)"),
    ("link-count", edit(FIG5, "links: [{section: case_I}, {section: case_I}]", "links: [{section: case_I}]"),
     "arms[0].links: must hold one link between consecutive points: 3 points need 2 links, not 1"),
    ("load-length", edit(FIG5, "force: [100 N, 0 N]", "force: [100 N, 0 N, 0 N]"),
     "loads[0].force: must hold 2 entries, not 3 (['100 N', '0 N', '0 N'])"),
    ("rigid-mechanism", FIG5.replace("links: [{section: case_I}, {section: case_I}]", "links: [rigid, rigid]"),
     None),
    ("spatial-joint-type", edit(SPATIAL, "type: P", "type: S"), "arms[2].joints[0].type: must be one of R, P (got 'S')"),
    ("spatial-axis-unit", edit(SPATIAL, "axis: [1, 0, 0]", "axis: [1 mm, 0, 0]"),
     "arms[1].joints[1].axis[0]: unit 'mm' is a length, expected a plain number (no unit) (got '1 mm')"),
    ("spatial-y-axis", edit(SPATIAL, "y_axis: [0, 0, 1]", "y_axis: [0, 1, 0]"),
     "sections.flat.y_axis: must be perpendicular to the link [0.0, -0.3, 0.0] (cosine -1)"),
    ("spatial-missing-y-axis", edit(SPATIAL, ", y_axis: [0, 0, 1]", ""),
     "sections.flat.y_axis: missing: required when Iy != Iz (the section's principal y direction, base frame)"),
    ("puu-angle", edit(PUU, "alpha: 45 deg", "alpha: 95 deg"), "parameters.alpha: must be below 90 deg (got '95 deg')"),
    ("puu-angle-bare-number", edit(PUU, "alpha: 45 deg", "alpha: 45"),
     "parameters.alpha: must be below 90 deg: the bare number 45 is read as radians (2578.3 deg); "
     "for degrees write '45 deg'"),
    ("confusable-key", edit(PUU, "  E: 203 GPa", "  \u0415: 203 GPa"),
     "parameters.\u0415: unknown key (contains U+0415 CYRILLIC CAPITAL LETTER IE) (did you mean 'E', typed with "
     "Latin letters?); allowed here: a, b, l, alpha, theta, K_alpha, mu_c, d_s, lead, E, G, A, I_p, stroke, cone, "
     "ujoint, leg_diameter"),
    ("format-version", edit(FIG5, "stiffkit: 1", "stiffkit: 2"),
     "stiffkit: format version 2 is not known: this stiffkit reads format 1"),
    ("too-many-loads", FIG5 + "".join(f"  - {{name: case {i}, force: [1 N, 0 N]}}\n" for i in range(98)),
     "loads: 101 load cases; at most 100 are accepted (split the file into several reports)"),
    ("too-many-poses", edit(PUU, "  - [30 mm, 0 mm, -250 mm]\n", "  - [30 mm, 0 mm, -250 mm]\n" * 20),
     "poses: 21 poses; at most 20 are accepted (the maps cover the workspace)"),
    ("puu-unknown-parameter", edit(PUU, "mu_c:", "mu:"),
     "parameters.mu: unknown key (did you mean 'mu_c'?); allowed here: a, b, l, alpha, theta, K_alpha, mu_c, "
     "d_s, lead, E, G, A, I_p, stroke, cone, ujoint, leg_diameter"),
    ("puu-short-leg", edit(PUU, "l: 300 mm ", "l: 150 mm "),
     "parameters.l: must exceed |OA_i - PB_i| = 0.2 m so that the home pose d_i = 0 exists"),
    ("puu-unreachable-pose", edit(PUU, "[30 mm, 0 mm, -250 mm]", "[300 mm, 0 mm, -250 mm]"),
     "poses[1]: [0.3, 0.0, -0.25] m is out of reach: an actuator leaves its stroke |d_i| <= 0.1 m "
     "(d = [-0.063492 0.291977 0.291977])"),
    ("puu-grid", edit(PUU, "step: 2 mm", "step: 200 mm"),
     "workspace.step: must not exceed workspace.edge = 0.1 m (got 0.2 m)"),
    ("puu-wrong-type", edit(PUU, "n: 61", "n: many"), "map.n: must be a whole number, not the string 'many'"),
    ("empty-file", "", "the file is empty (it needs at least 'kind:')"),
    ("not-a-mapping", "- 1\n- 2\n", "the file must be a mapping of keys (kind: ..., arms: ...), not a list"),
]


@pytest.mark.parametrize("case,text,expected", CASES, ids=[c[0] for c in CASES])
def test_bad_file_gives_one_message_and_status_2(case, text, expected, tmp_path, capsys):
    src = tmp_path / "bad.yaml"
    src.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    out.mkdir()
    status = main(["report", str(src), "-o", str(out / "report.html")])
    err = capsys.readouterr().err
    assert status == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    prefix = f"stiffkit report: error: {src}: "
    assert lines[0].startswith(prefix)
    if expected is None:     # an infinitely stiff mechanism: the engine's reason follows
        assert lines[0].startswith(prefix + "arms: the stiffness cannot be computed")
    else:
        assert lines[0] == prefix + expected
    assert list(out.iterdir()) == []                 # no output, not even a temporary file
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "out"]


def test_at_least_ten_malformed_cases():
    assert len(CASES) >= 10


def test_missing_file_and_usage(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nope.yaml"), "-o", str(tmp_path / "r.html")]) == 2
    assert "file not found" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["report"])
    assert exc.value.code == 2
    assert main([]) == 2
    assert list(tmp_path.iterdir()) == []


def test_output_must_be_html(tmp_path, capsys):
    src = tmp_path / "m.yaml"
    src.write_text(FIG5)
    assert main(["report", str(src), "-o", str(tmp_path / "r.pdf")]) == 2
    assert "the output must be an .html file" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]


def test_check_only(tmp_path, capsys):
    src = tmp_path / "m.yaml"
    src.write_text(FIG5)
    assert main(["report", str(src), "--check"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]


def test_failed_notebook_leaves_nothing(tmp_path, monkeypatch, capsys):
    from stiffkit.report import execute

    def boom(nb, cwd, timeout=900, progress=None, km=None):
        raise execute.ReportError("the report notebook failed: RuntimeError: boom")
    monkeypatch.setattr(execute, "execute", boom)
    monkeypatch.setattr(execute, "start_kernel", lambda cwd, kind="", load=False, handover=None: None)
    src = tmp_path / "m.yaml"
    src.write_text(FIG5)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 1
    assert "boom" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]


def test_file_over_the_size_limit_is_refused_unread(tmp_path, capsys):
    big = tmp_path / "big.yaml"
    big.write_text(FIG5 + "#" * 1_000_000)
    assert main(["report", str(big), "--check"]) == 2
    assert capsys.readouterr().err == f"stiffkit report: error: {big}: the file is 1 MB; at most 1 MB is accepted\n"
    assert main(["report", str(big), "-o", str(tmp_path / "r.html")]) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.yaml"]


def test_latin1_file_names_the_line(tmp_path, capsys):
    f = tmp_path / "latin1.yaml"
    f.write_bytes(FIG5.replace('name: "Nagai', 'name: "Nagai (\u00e9t\u00e9)').encode("latin-1"))
    assert main(["report", str(f), "--check"]) == 2
    assert capsys.readouterr().err == (f"stiffkit report: error: {f}: line 9, column 15: not UTF-8 text "
                                       "(byte 0xe9); save the file as UTF-8\n")


def test_largest_accepted_file_passes_check(tmp_path, capsys):
    """100 load cases and nearly 1 MB are accepted (its --check time is measured in benchmarks/bench_report.py)."""
    text = FIG5 + "".join(f"  - {{name: case {i}, force: [{i} N, 0 N]}}\n" for i in range(97))
    text += "#" * (999_000 - len(text.encode())) + "\n"
    f = tmp_path / "big.yaml"
    f.write_text(text)
    assert main(["report", str(f), "--check"]) == 0
    assert capsys.readouterr().err == f"{f}: ok, 0 warnings\n"


def test_description_error_attributes():
    with pytest.raises(DescriptionError) as exc:
        loads("kind: planar\narms: [\n")
    assert (exc.value.line, exc.value.column, exc.value.path) == (3, 1, "")
    with pytest.raises(DescriptionError) as exc:
        loads(FIG5.replace("height: 16 mm", "height: 0 mm"))
    assert exc.value.path == "sections.case_I.height" and exc.value.reason == "must be > 0 (got '0 mm')"


def test_defaults_and_normalisation():
    d = loads("kind: puu3\nworkspace: false\nmap: false\n")
    assert d["workspace"] is None and d["map"] is None and d["poses"] == ["home"] and d["loads"] == []
    assert d["parameters"]["ujoint"] == "normal" and d["parameters"]["l"] == 0.3
    d = loads(FIG5)
    assert d["arms"][0]["joints"] == ["rigid"] * 3
    assert d["arms"][0]["links"][0] == {"E": 2e11, "height": 0.016, "width": 0.012, "name": "case_I"}
    assert d["point"] == [0.1, 0.12]
    assert d["loads"][2] == {"name": "1 N*m about z", "wrench": [0.0, 0.0, 1.0]}
    # YAML 1.1 reads 2e11 as a string: still a plain SI number
    d = loads(FIG5.replace("E: 200 GPa", "E: 2e11"))
    assert d["sections"]["case_I"]["E"] == 2e11
    d = loads(FIG5.replace("joints: [rigid, rigid, rigid]", "joints: [0, .inf, 1e3 N*m/rad]", 1))
    assert d["arms"][0]["joints"] == ["passive", "rigid", 1000.0]


@pytest.mark.parametrize("text,quantity,value", [
    ("16 mm", "length", 0.016), ("200 GPa", "pressure", 2e11), ("2.01e-4 m^2", "area", 2.01e-4),
    ("3.22e-9 m^4", "second_moment", 3.22e-9), ("1.45e6 N*m/rad", "rot_stiffness", 1.45e6),
    ("1.45e6 N·m", "rot_stiffness", 1.45e6), ("2 N/mm", "lin_stiffness", 2000.0), ("100 mm2", "area", 1e-4),
    ("5 kN", "force", 5000.0), ("2 N*m", "moment", 2.0), (0.5, "length", 0.5), ("180 deg", "angle", 3.141592653589793),
])
def test_units(text, quantity, value):
    assert parse_quantity(text, quantity) == pytest.approx(value, rel=1e-12)


@pytest.mark.parametrize("text,quantity", [("16 N", "length"), ("1 N/m/s", "force"), ("3 m^", "area"),
                                           ("abc", "length"), ("1 N/", "force")])
def test_bad_units(text, quantity):
    with pytest.raises(UnitError):
        parse_quantity(text, quantity)


def test_python_dash_m(tmp_path):
    """The real entry point (``python -m stiffkit``): status and message through a subprocess."""
    import subprocess
    import sys
    bad = tmp_path / "bad.yaml"
    bad.write_text(FIG5.replace("E: 200 GPa", "E: -200 GPa"))
    run = subprocess.run([sys.executable, "-m", "stiffkit", "report", str(bad), "-o", str(tmp_path / "r.html")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert run.stderr == f"stiffkit report: error: {bad}: sections.case_I.E: must be > 0 (got '-200 GPa')\n"
    ok = subprocess.run([sys.executable, "-m", "stiffkit", "report", str(EXAMPLES / "puu3-default.yaml"), "--check"],
                        capture_output=True, text=True, timeout=120)
    assert ok.returncode == 0 and ok.stderr.endswith(": ok, 0 warnings\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]
