"""Leg, actuator and joint loads of the 3-PUU report (stiffkit.report.puu_loads; issue 14 item 7).

Pure tests (no kernel): the loads balance the load case, agree with the statically determinate
tau = J^-T w computed independently, the passive U joints carry no moment about their axes, the
leg's force and moment are those at its two ends, and the report's HTML and template show them with
the model they come from.  The end-to-end check through an executed report is in tests/test_report.py.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from stiffkit.puu import PUU3
from stiffkit.report import analysis, build, display as rd, schema, template
from stiffkit.report.puu_loads import leg_loads, puu3_internal_loads, round_leg_section

WRENCHES = [np.array(w, float) for w in ([0, 0, -100, 0, 0, 0], [100, 0, 0, 0, 0, 0], [0, 40, 0, 0, 0, 0],
                                         [0, 0, 0, 2.0, 0, 0], [10, -20, 30, 0.5, -1.5, 3.0])]


@pytest.fixture(scope="module")
def machine():
    return PUU3()


def _poses(m):
    return [m.home(), m.home() + [0.03, 0.0, -0.026], m.home() + [-0.02, 0.035, 0.02]]


@pytest.mark.parametrize("wi", range(len(WRENCHES)))
def test_loads_balance_the_load_and_are_statically_determinate(machine, wi):
    m, w = machine, WRENCHES[wi]
    for p in _poses(m):
        t = np.linalg.solve(m.stiffness(p), w)
        r = leg_loads(m, p, t)
        np.testing.assert_allclose(r["wrench"], w, rtol=1e-9, atol=1e-9 * np.abs(w).max())
        assert r["residual"] < 1e-10                      # round-off (mixed N and N·m entries)
        tau = np.linalg.solve(m.jacobian(p).T, w)            # independent of chi: tau = J^-T w
        g = m.legs(p)
        kh = np.einsum("ij,ij->i", g["k"], g["h"])
        got_a = [leg["actuator_force"] for leg in r["legs"]]
        got_c = [leg["couple"] for leg in r["legs"]]
        scale = np.abs(tau).max()
        np.testing.assert_allclose(got_a, tau[:3], rtol=1e-8, atol=1e-10 * scale)
        np.testing.assert_allclose(got_c, tau[3:], rtol=1e-8, atol=1e-10 * scale)
        np.testing.assert_allclose([leg["axial"] for leg in r["legs"]], tau[:3] / kh, rtol=1e-8,
                                   atol=1e-10 * scale)
        # the legs' forces and moments at the platform joints B_i make up the load at P
        f = sum(np.array(leg["force"]) for leg in r["legs"])
        mP = sum(np.cross(B - p, leg["force"]) + np.array(leg["moment"]) for B, leg in zip(g["B"], r["legs"]))
        np.testing.assert_allclose(np.r_[f, mP], w, rtol=1e-9, atol=1e-9 * np.abs(w).max())


def test_leg_quantities(machine):
    m = machine
    p = _poses(m)[1]
    w = WRENCHES[4]
    r = leg_loads(m, p, np.linalg.solve(m.stiffness(p), w))
    g = m.legs(p)
    for i, leg in enumerate(r["legs"]):
        k, h, rr = g["k"][i], g["h"][i], g["r"][i]
        np.testing.assert_allclose(leg["force"], leg["axial"] * k, rtol=1e-12)
        np.testing.assert_allclose(leg["moment"], leg["couple"] * rr, rtol=1e-12)
        # torsion and bending make up the couple; both constant along the leg
        assert leg["torsion"] ** 2 + leg["bending_max"] ** 2 == pytest.approx(leg["couple"] ** 2, rel=1e-12)
        assert leg["torsion"] == pytest.approx(leg["couple"] * float(k @ rr), rel=1e-12)
        # passive U joints: no moment about their own axes (r_i is perpendicular to both)
        assert max(abs(x) for x in leg["ujoint_moments"]) <= 1e-12 * r["moment_scale"]
        # the rail guide takes the leg force across the rail; the drive the part along it
        rail = np.array(leg["rail_force"])
        assert abs(rail @ h) <= 1e-12 * abs(leg["axial"])
        np.testing.assert_allclose(rail + leg["actuator_force"] * h, leg["force"], rtol=1e-12, atol=1e-12)
        assert leg["axial_stress"] == pytest.approx(leg["axial"] / m.A, rel=1e-15)
        assert leg["bending_stress"] is None                 # A and I_p only: no outer fibre
        assert leg["length"] == m.l
    # an off-centre pose under a moment: the legs carry couples
    assert max(abs(leg["couple"]) for leg in r["legs"]) > 0.01


def test_home_under_a_vertical_load_three_equal_legs_in_tension(machine):
    m = machine
    p = m.home()
    r = leg_loads(m, p, m.displacement(p, WRENCHES[0]))
    N = [leg["axial"] for leg in r["legs"]]
    k = m.legs(p)["k"]
    assert N[0] == pytest.approx(N[1], rel=1e-12) and N[0] == pytest.approx(N[2], rel=1e-12)
    assert N[0] > 0                                          # the platform hangs from the legs
    assert 3 * N[0] * abs(k[0, 2]) == pytest.approx(100.0, rel=1e-12)
    assert max(abs(leg["couple"]) for leg in r["legs"]) <= 1e-12 * r["moment_scale"]


def test_deflection_of_the_drive_and_leg_is_the_joint_space_one(machine):
    m = machine
    p = _poses(m)[2]
    t = np.linalg.solve(m.stiffness(p), WRENCHES[1])
    r = leg_loads(m, p, t)
    dq = m.jacobian(p) @ t
    np.testing.assert_allclose([leg["actuator_deflection"] for leg in r["legs"]], dq[:3], rtol=1e-12)
    np.testing.assert_allclose([leg["twist"] for leg in r["legs"]], dq[3:], rtol=1e-12, atol=1e-15)
    chi = m.joint_stiffness(p)
    np.testing.assert_allclose([leg["actuator_force"] for leg in r["legs"]], chi[:3] * dq[:3], rtol=1e-12)


def test_no_equilibrium_no_leg_loads(machine):
    out = puu3_internal_loads(machine, machine.home(), [{"name": "free", "twist": None}])
    assert out == [{"name": "free", "legs": None}]
    html = rd.puu_internal_html({"poses": [{"internal": out}]})
    assert "No static equilibrium" in html


def _example(leg_diameter=False):
    """The puu3 example file, without its leg_diameter line unless asked for."""
    text = open(schema.__file__.replace("stiffkit/report/schema.py", "examples/puu3-default.yaml")).read()
    assert "  leg_diameter: 16 mm" in text
    return text if leg_diameter else re.sub(r"\n  leg_diameter: [^\n]*", "", text)


def _desc(loads=True):
    d = schema.loads(_example())
    d["map"], d["workspace"] = None, None
    if not loads:
        d["loads"] = []
    return d


def test_analysis_carries_the_loads_of_every_pose_and_case():
    d = _desc()
    m = build.build(d)
    res = analysis.puu3(m, d)
    assert len(res["poses"]) == 2
    for rp in res["poses"]:
        assert [c["name"] for c in rp["internal"]] == ["100 N down", "100 N along x"]
        for c, dfl in zip(rp["internal"], rp["deflections"]):
            ref = leg_loads(m, rp["pose"], dfl["twist"])
            assert c["legs"] == ref["legs"]
    html = rd.puu_internal_html(res)
    for s in ("Pose 1, 100 N down", "Pose 2, 100 N along x", "actuator force τ<sub>a</sub>", "axial force N",
              "largest bending moment", "no outer fibre", "slider end C<sub>1</sub>", "platform end B<sub>3</sub>",
              "U at the slider", "the load case, to a relative"):
        assert s in html, s
    text = re.sub(r"<[^>]+>", " ", html)                      # what the reader sees (no tooltips)
    assert not re.search(r"(?<![\d.])-0(?![.\d])", text)      # never "-0"
    assert not re.search(r"\de[-+]?\d", text)                   # no raw e-notation
    assert rd.puu_internal_html(analysis.puu3(m, _desc(loads=False))).startswith("<p><em>No load cases")


def test_template_names_the_model():
    nb = template.template("puu3")
    md = [c.source for c in nb.cells if c.cell_type == "markdown" and c.source.startswith("## Leg, actuator")]
    assert len(md) == 1
    assert "Li & Xu's joint-space model" in md[0] and "τ = J⁻ᵀ w" in md[0]
    assert "bending stress M_b (d/2) / I is computed only when" in md[0] and "`parameters.leg_diameter`" in md[0]
    code = [c.source for c in nb.cells if c.cell_type == "code" and "puu_internal_html" in c.source]
    assert code == ["rd.show(rd.puu_internal_html(res))"]


# ----------------------------------------------------------------------------- the legs' bending stress
def test_leg_diameter_is_read_in_si_and_absent_by_default():
    d = _desc()
    assert "leg_diameter" not in d["parameters"]
    d = schema.loads(_example(leg_diameter=True))
    assert d["parameters"]["leg_diameter"] == pytest.approx(0.016, rel=1e-15)
    assert build.build(d).A == 2.01e-4                       # not a PUU3 parameter: the model is unchanged
    assert ("parameters.leg_diameter", "length (m)") == schema.FORMAT[[r[0] for r in schema.FORMAT].index(
        "parameters.leg_diameter")][:2]


@pytest.mark.parametrize("given,message", [
    ("leg_diameter: 15 mm", "parameters.leg_diameter: a round leg of outer diameter 15 mm has at most 0.0001767 m^2 "
                            "of section, less than A = 0.000201 m^2"),
    ("leg_diameter: -16 mm", "parameters.leg_diameter"),
    ("leg_diameter: 16 kg", "parameters.leg_diameter"),
])
def test_bad_leg_diameter_names_the_key(given, message):
    with pytest.raises(schema.DescriptionError) as info:
        schema.loads(f"kind: puu3\nparameters: {{{given}}}\nmap: false\nworkspace: false\n")
    assert str(info.value).startswith(message), str(info.value)


def test_round_leg_section_solid_and_tube():
    d = 0.016
    solid = round_leg_section(d, np.pi * d ** 2 / 4)
    assert solid["inner_diameter"] == 0.0 and solid["I"] == pytest.approx(np.pi * d ** 4 / 64, rel=1e-12)
    tube = round_leg_section(0.02, np.pi * (0.02 ** 2 - 0.016 ** 2) / 4)
    assert tube["inner_diameter"] == pytest.approx(0.016, rel=1e-12)
    assert tube["I"] == pytest.approx(np.pi * (0.02 ** 4 - 0.016 ** 4) / 64, rel=1e-12)


def test_bending_stress_of_the_legs(machine):
    """sigma = M_b (d/2) / I; a solid bar: 32 M_b / (pi d^3).  Without a diameter: None."""
    p = machine.home() + [0.03, 0.0, -0.026]
    t = np.linalg.solve(machine.stiffness(p), [10, -20, 30, 0.5, -1.5, 3.0])
    plain = leg_loads(machine, p, t)
    d = float(np.sqrt(4 * machine.A / np.pi))                 # the bar of area A
    r = leg_loads(machine, p, t, d)
    assert plain["section"] is None and all(g["bending_stress"] is None for g in plain["legs"])
    assert r["section"]["inner_diameter"] == pytest.approx(0.0, abs=1e-9)
    for g, g0 in zip(r["legs"], plain["legs"]):
        assert {k: v for k, v in g.items() if k != "bending_stress"} == \
            {k: v for k, v in g0.items() if k != "bending_stress"}   # nothing else changes
        assert g["bending_max"] > 0
        assert g["bending_stress"] == pytest.approx(32 * g["bending_max"] / (np.pi * d ** 3), rel=1e-9)
    # a tube of the same area, larger outside: stiffer in bending, lower stress
    big = leg_loads(machine, p, t, 2 * d)
    sec = big["section"]
    assert sec["inner_diameter"] > 0
    for g in big["legs"]:
        assert g["bending_stress"] == pytest.approx(g["bending_max"] * d / sec["I"], rel=1e-12)


def test_report_shows_the_bending_stress_of_the_legs():
    d = _desc()
    d["parameters"]["leg_diameter"] = 0.016
    m = build.build(d)
    res = analysis.puu3(m, d)
    case, g = max(((c, g) for rp in res["poses"] for c in rp["internal"] for g in c["legs"]),
                  key=lambda cg: cg[1]["bending_max"])
    assert g["bending_max"] > 1e-3
    assert g["bending_stress"] == pytest.approx(g["bending_max"] * 0.008 / case["section"]["I"], rel=1e-12)
    html = rd.puu_internal_html(res)
    assert "outer fibre of the round leg, d = 16 mm" in html and "no outer fibre" not in html
    assert f"{rd.fmt(g['bending_stress'] / 1e6, 'MPa')}" in html
    assert rd.fmt(0.016, "m") in rd.puu_parameters_html(d)


def test_leg_caption_calls_the_rounded_bar_a_solid_bar_and_a_real_tube_a_tube():
    # Li & Xu's A = 2.01e-4 m^2 is a 16 mm bar to three digits: the 0.28 mm "inside" is rounding, not a tube
    from stiffkit.report.display import _leg_stress_note
    rounded = _leg_stress_note({"section": round_leg_section(0.016, 2.01e-4)})
    assert "a solid round bar: A is πd²/4 to 0.03 %" in rounded and "tube" not in rounded
    exact = _leg_stress_note({"section": round_leg_section(0.016, math.pi * 0.016 ** 2 / 4)})
    assert "(a solid round bar)" in exact
    tube = _leg_stress_note({"section": round_leg_section(0.016, 1.0e-4)})
    assert "a tube of area A, inner diameter 11.3" in tube
