"""Round-off in the report's deflection and eigenscrew tables is "≈ 0" across units, given a size of the mechanism."""
from __future__ import annotations

from stiffkit.report.display import deflection_html, eigenscrew_html


def _defl(twist):
    return [{"name": "100 N down", "wrench": [0, 0, -100.0, 0, 0, 0], "twist": twist, "note": ""}]


def test_rotations_of_a_pure_translation_are_round_off_with_a_length():
    twist = [0.0, 0.0, -4.4e-7, 1.96e-18, 2.94e-18, 0.0]     # 3-PUU, pose 1: the rotations are round-off
    without = deflection_html(_defl(twist), 6)
    assert "10<sup>-18</sup>" in without                     # compared only with each other
    with_length = deflection_html(_defl(twist), 6, length=0.22)
    assert "10<sup>-18</sup>" not in with_length and with_length.count(">≈ 0<") == 2
    assert 'title="1.960e-18 rad"' in with_length               # the value stays in the tooltip


def test_a_real_rotation_is_kept():
    twist = [1.0e-6, 0.0, 0.0, 0.0, 2.0e-6, 0.0]
    assert "2×10<sup>-6</sup>" in deflection_html(_defl(twist), 6, length=0.22)


def test_eigenscrew_points_on_the_axis_are_round_off():
    es = {"eigenstiffness": [1.0] * 6, "pitch": [0.002] * 6, "spring_constant": [1.0] * 6,
          "direction": [[0, 0, 1]] * 6, "point": [[1.99e-16, 2.33e-16, -8.5e-21]] * 3 + [[0.0, 0.0, -0.1118]] * 3}
    page = eigenscrew_html(es, 0.22)
    assert "10<sup>-16</sup>" not in page and 'title="1.990e-16 m"' in page and "-0.1118" in page
