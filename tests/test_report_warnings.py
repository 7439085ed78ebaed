"""Plausibility warnings (issue 14 item 5): each input that triggers one, and the exact lines printed.

Run through ``stiffkit report --check`` (no kernel): status 0, one warning line per finding with its key
path, then the summary line.  The same list is shown at the top of the report page (test_report.py).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from stiffkit.cli import main
from stiffkit.report import plausibility
from stiffkit.report.build import build
from stiffkit.report.schema import loads

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FIG5 = (EXAMPLES / "fig5-nagai-liu.yaml").read_text()
PUU = (EXAMPLES / "puu3-default.yaml").read_text()
W = "stiffkit report: warning: "
ARM1 = ("  - points: [[0 mm, 0 mm], [100 mm, 0 mm], [100 mm, 120 mm]]\n    joints: [rigid, rigid, rigid]\n"
        "    links: [{section: case_I}, {section: case_I}]\n")


def edit(text: str, *pairs: tuple[str, str]) -> str:
    for old, new in pairs:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


MM = edit(FIG5, ("[[0 mm, 0 mm], [100 mm, 0 mm], [100 mm, 120 mm]]", "[[0, 0], [100, 0], [100, 120]]"),
          ("[[220 mm, 20 mm], [220 mm, 120 mm], [100 mm, 120 mm]]", "[[220, 20], [220, 120], [100, 120]]"),
          ("point: [100 mm, 120 mm]", "point: [100, 120]"))

#: (id, file text, warning lines expected)
CASES = [
    ("points-in-mm", MM, [
        "arms[0].points: the bare number 120 is read as 120 m; if you meant millimetres, write '120 mm'",
        "arms[1].points: the bare number 220 is read as 220 m; if you meant millimetres, write '220 mm'",
        "point: the bare number 120 is read as 120 m; if you meant millimetres, write '120 mm'",
        "arms[0].links[0]: the link is 100 m long (points[0] to points[1]), over 10 m",
        "arms[0].links[1]: the link is 120 m long (points[1] to points[2]), over 10 m",
        "arms[1].links[0]: the link is 100 m long (points[0] to points[1]), over 10 m",
        "arms[1].links[1]: the link is 120 m long (points[1] to points[2]), over 10 m",
        "loads[0]: the predicted deflection, 11.4 km, is larger than the mechanism (220 m): a linear analysis "
        "does not hold there (check the units)",
        "loads[1]: the predicted deflection, 15.5 km, is larger than the mechanism (220 m): a linear analysis "
        "does not hold there (check the units)"]),
    ("height-16", edit(FIG5, ("height: 16 mm ", "height: 16 ")), [
        "sections.case_I.height: the bare number 16 is read as 16 m; if you meant millimetres, write '16 mm'",
        "arms[0].links[0]: the section (height 16 m) is larger than the link (100 mm long)",
        "arms[0].links[1]: the section (height 16 m) is larger than the link (120 mm long)",
        "arms[1].links[0]: the section (height 16 m) is larger than the link (100 mm long)",
        "arms[1].links[1]: the section (height 16 m) is larger than the link (120 mm long)"]),
    ("modulus-bare", edit(FIG5, ("E: 200 GPa", "E: 200")), [
        "sections.case_I.E: the bare number 200 is read as 200 Pa; for a modulus write '200 GPa' or '200 MPa'",
        "loads[0]: the predicted deflection, 11.7 km, is larger than the mechanism (220 mm): a linear analysis "
        "does not hold there (check the units)",
        "loads[1]: the predicted deflection, 15.8 km, is larger than the mechanism (220 mm): a linear analysis "
        "does not hold there (check the units)",
        "loads[2]: the predicted deflection, 1.37 km, is larger than the mechanism (220 mm): a linear analysis "
        "does not hold there (check the units)"]),
    ("identical-arms", edit(FIG5, ("arms:\n", "arms:\n" + ARM1)), [
        "arms[1]: identical to arms[0] (same points, joints and links): the arm is counted twice"]),
    ("near-singular", edit(FIG5, ("joints: [rigid, rigid, rigid]", "joints: [rigid, rigid, 1e-6 N*m/rad]"),
                           ("joints: [rigid, rigid, rigid]", "joints: [rigid, rigid, passive]")), [
        "arms: the stiffness is near-singular: condition number of K 6.1e+12 in SI units (1 scaled to a unit "
        "diagonal), over 1e+10: a direction with almost no stiffness, or a result sensitive to round-off"]),
    ("angle-bare", edit(PUU, ("theta: 0 deg ", "theta: 7 ")), [
        "parameters.theta: the bare number 7 is read as 7 rad (401.07 deg); for degrees write '7 deg'"]),
    # (without the example's leg diameter, which a 201 m^2 leg would not fit in: an error, not a warning)
    ("area-bare", edit(PUU, ("  A: 2.01e-4 m^2", "  A: 201"), ("\n  leg_diameter:", "\n  # leg_diameter:")), [
        "parameters.A: the bare number 201 is read as 201 m^2; if you meant mm^2, write '201 mm^2'"]),
]


@pytest.mark.parametrize("case,text,expected", CASES, ids=[c[0] for c in CASES])
def test_warning_lines(case, text, expected, tmp_path, capsys):
    src = tmp_path / "m.yaml"
    src.write_text(text, encoding="utf-8")
    assert main(["report", str(src), "--check"]) == 0
    lines = capsys.readouterr().err.strip().splitlines()
    n = len(expected)
    assert lines == [W + e for e in expected] + [f"{src}: ok, {n} warning{'s' if n != 1 else ''}"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]


#: examples that show a warning on purpose -> the key paths warned about (puu3-loaded: Li & Xu's 20 N
#: changes the tangent stiffness by over 5 %, the point of that example)
EXPECTED_WARNINGS = {"puu3-loaded.yaml": ["load"]}


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.name)
def test_examples_have_no_warning(path):
    d = loads(path.read_text())
    assert [w["path"] for w in plausibility.check(d, build(d))] == EXPECTED_WARNINGS.get(path.name, [])


def test_scaled_condition_ignores_units():
    import numpy as np
    K = np.array([[4e6, 1e5], [1e5, 50.0]])
    D = np.diag([1e-3, 1.0])           # the same stiffness with lengths in mm
    assert plausibility.scaled_condition(K) == pytest.approx(plausibility.scaled_condition(D @ K @ D), rel=1e-9)
    assert plausibility.scaled_condition([[1.0, 1.0], [1.0, 1.0]]) > 1e15
