"""The report notebooks, one template per kind, built with nbformat.

The template is code (not a packaged ``.ipynb``) so that it is always in step
with the package.  Its cell tagged ``parameters`` holds the defaults;
:func:`stiffkit.report.execute.inject` adds the cell tagged
``injected-parameters`` after it (the papermill convention) with the
normalised description, the file name and its sha256.  Every number is
computed by :mod:`.analysis`; the cells only show them.
"""
from __future__ import annotations

import json

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

__all__ = ["template", "parameters_source"]

_INTRO = """\
# Stiffness report

This page was written by `stiffkit report`, which executed a template notebook with the parameters
read from the description file named below.  The executed notebook is saved beside this page
(`.ipynb`): open it in Jupyter, change `DESCRIPTION` in the cell *injected-parameters* (SI units:
m, Pa, N, N·m, rad) and run all cells to redo the analysis.  Numbers are printed with five
significant digits, each with its unit."""

_SETUP = """\
%matplotlib inline
%config InlineBackend.figure_formats = ["png"]
import matplotlib.pyplot as plt
import numpy as np

from stiffkit.report import analysis, build, display as rd, plausibility

rd.draw_once()        # figures cropped to what is drawn, as bbox_inches="tight", in one drawing instead of two
rd.set_protocol(PROGRESS_PROTOCOL)
model = build.build(DESCRIPTION)
rd.show(rd.header_html(DESCRIPTION, SOURCE, SHA256))
rd.show(rd.warnings_html(plausibility.check(DESCRIPTION, model)))
rd.show(rd.source_html(SOURCE_TEXT, SOURCE))"""

_INTERNAL = """\
## Joint and link loads under the load cases

Each arm carries its share w_i = K_i t of the load (t the deflection above, K_i the arm's stiffness);
a serial arm passes it through every joint and link.  A joint carries the moment about its axis
(revolute) or the force along it (prismatic); a passive joint carries none, a spring joint of
stiffness k turns by load / k.  At each end of a link: the axial force N (tension > 0), the shear and
the moment of the part towards the plate on the part towards the base; the largest bending stress is
M_max c / I with the section used (c: half its height in the plane, or half the diameter), the axial
stress N / A.  Stresses in MPa; `stiffkit.report.internal`."""

_LOADED = """\
## Under load

The linear analysis above holds for small loads.  Under the load of the key `load` the mechanism
deforms, its members carry forces, and those forces change the stiffness (compression softens, tension
stiffens).  `stiffkit.loaded` finds the deformed equilibrium by Newton's method on the geometrically
nonlinear model (links split into corotational Euler-Bernoulli beam elements, rigid-body motions exact;
the load a dead load at P) and the tangent stiffness K_T there, which equals K at zero load.  Below: the
deformed displacement next to the linear C w, K_T next to K, how far they differ, and the load factor of
the first limit point (buckling-type) along the load."""

_PUU_INTERNAL = """\
## Leg, actuator and joint loads under the load cases

From the model of K above, Li & Xu's joint-space model (eqs. (17)-(21)): the platform deflects by
t = C w, the joints by Δq = J t, and carry τ = χ Δq, which balance the load (Jᵀ τ = w; τ = J⁻ᵀ w, so
the loads do not depend on the compliances, only the deflections do).  For leg i: the actuator force
τₐ (the first three entries of τ) is the force of the lead-screw drive along its rail hᵢ (the
generalised force of dᵢ); N = τₐ / (kᵢ·hᵢ) is the axial force of the leg along kᵢ, from the slider Cᵢ
to the platform joint Bᵢ (N > 0: tension); M (the last three entries of τ) is the constraint couple
about rᵢ (eq. (3)) that the two U joints pass through the leg.  Force and moment are the same at both
ends of a leg, so its torsion M (kᵢ·rᵢ) and bending moment |M| |kᵢ × rᵢ| are constant along it.  The
passive U joints carry no moment about their axes (rᵢ is perpendicular to both); the rail guide carries
the force across the rail.  The model gives the leg section by A and Iₚ only, not its outer fibre: the
axial stress is N / A, and the bending stress M_b (d/2) / I is computed only when the outer diameter d of
the round legs is given (`parameters.leg_diameter`: a tube of area A, or a solid bar).  SI units;
`stiffkit.report.puu_loads`."""

_PUU_LOADED = """\
## Under load

The stiffness above is that of the unloaded machine.  Under the wrench of the key `load` (a dead load at
the platform centre P, at the pose given there) the platform moves, the joint-space springs of Li & Xu's
model carry forces, and the Jacobian changes with the pose; `stiffkit.puu.loaded` finds the deformed
equilibrium by Newton's method on that model with exact kinematics (the springs of the nominal pose) and
the tangent stiffness K_T there (Chen & Kao's conservative congruence transformation,
K_T = Jᵀ χ J + Σ τᵢ ∂²ρᵢ/∂x²), which equals K at zero load.  Below: the deformed twist (translation,
rotation) next to the linear C w, K_T next to K, how far they differ, and the load factor of the first
limit point along the load.  Like Li & Xu's, the model has straight legs that do not bend, so no leg
buckles here."""

_FOOTER = "rd.show(rd.footer_html(SOURCE, SHA256))"

_RESULTS = "rd.show_results(res)"


def parameters_source(desc: dict | None = None, source: str = "", sha256: str = "",
                      protocol: bool = False, source_text: str = "") -> str:
    """Source of a parameters cell (the defaults when called without arguments)."""
    d = "None" if desc is None else "json.loads(" + repr(json.dumps(desc, indent=1, ensure_ascii=False)) + ")"
    return ("import json\n\n"
            "# the normalised description (SI units, defaults filled in) -- edit and re-run\n"
            f"DESCRIPTION = {d}\n"
            f"SOURCE = {source!r}\n"
            f"SHA256 = {sha256!r}\n"
            f"SOURCE_TEXT = {source_text!r}   # the file as given (shown in the report, not analysed)\n"
            f"PROGRESS_PROTOCOL = {bool(protocol)!r}   # True: progress lines for the stiffkit report command")


def _planar_cells() -> list:
    return [
        new_markdown_cell("## The mechanism\n\nLinks as drawn from the model (grey bars: flexible, width "
                          "after the section height; black double lines: rigid), joints by kind, the D-H "
                          "frames of the procedure (x red, y green) and the reference point P of the plate."),
        new_code_cell("ax = rd.draw_planar(model)\nplt.show()"),
        new_markdown_cell("## Stiffness and compliance\n\nAbout the reference point P, base-frame axes: "
                          "displacement (x, y, θ), load (f_x, f_y, m_z) (Nagai & Liu eqs. (20)-(22), "
                          "passive joints by the exact limit). K maps displacement to load, C = K⁻¹ load "
                          "to displacement."),
        new_code_cell('res = analysis.planar(model, DESCRIPTION)\n'
                      'rd.show(rd.matrix_html(res["stiffness"], "stiffness", "Stiffness K about P"))\n'
                      'rd.show(rd.matrix_html(res["compliance"], "compliance", "Compliance C = K⁻¹ about P"))\n'
                      'rd.show(rd.singular_html(res))\n'
                      'rd.show(rd.conditioning_html(res["conditioning"], 2))'),
        new_markdown_cell("## Eigenvalues and directions\n\nK mixes units (N/m, N/rad, N·m/rad), so its "
                          "eigenvalues depend on the unit of length; they are given in SI.  The compliance "
                          "ellipse below is unit-consistent: its semi-axes are the eigenvalues (m/N) of the "
                          "2×2 compliance of P under pure forces (the moment left free)."),
        new_code_cell('rd.show(rd.eigen_html(res["eigen"], 3))'),
        new_markdown_cell("## Compliance ellipse\n\nThe deflections of P under forces of one magnitude in "
                          "every direction, drawn at P on the mechanism (scaled to be visible; the scale is "
                          "in the legend) and on its own."),
        new_code_cell('rd.show(rd.ellipse_html(res))\nfig = rd.draw_planar_ellipse(model, res)\nplt.show()'),
        new_markdown_cell("## Deflections under the load cases\n\nThe load acts at P (force, moment); the "
                          "deflection is C w."),
        new_code_cell('rd.show(rd.deflection_html(res["deflections"], 3))'),
        new_markdown_cell(_INTERNAL),
        new_code_cell('rd.show(rd.internal_html(res["internal"], 3))'),
        new_markdown_cell(_LOADED),
        new_code_cell('rd.show(rd.loaded_html(res["loaded"]))'),
    ]


def _spatial_cells() -> list:
    return [
        new_markdown_cell("## The mechanism\n\nBeams as lines (dotted: rigid), joints by kind with their "
                          "axes (red passive, green spring, grey rigid), the plate and the reference point."),
        new_code_cell("ax = rd.draw_spatial(model)\nplt.show()"),
        new_markdown_cell("## Stiffness and compliance\n\nAbout the reference point, base-frame axes: twist "
                          "(translation, rotation), wrench (force, moment) (Nagai & Liu eqs. (10)-(22), "
                          "passive joints by the exact limit)."),
        new_code_cell('res = analysis.spatial(model, DESCRIPTION)\n'
                      'rd.show(rd.matrix_html(res["stiffness"], "stiffness", "Stiffness K about the reference point"))\n'
                      'rd.show(rd.matrix_html(res["compliance"], "compliance", "Compliance C = K⁻¹"))\n'
                      'rd.show(rd.singular_html(res))\n'
                      'rd.show(rd.conditioning_html(res["conditioning"], 3))'),
        new_markdown_cell("## Eigenvalues and directions\n\nK mixes units, so its eigenvalues are given in "
                          "SI and depend on the unit of length; the eigenscrew springs below do not."),
        new_code_cell('rd.show(rd.eigen_html(res["eigen"], 6))'),
        new_markdown_cell("## Eigenscrew springs\n\nThe body held by K behaves as if suspended by six screw "
                          "springs (Li & Xu eqs. (24)-(28), `stiffkit.screws`): axis direction n, nearest "
                          "point r to the reference point, pitch h, spring constant k."),
        new_code_cell('rd.show(rd.eigenscrew_html(res["eigenscrews"]))\n'
                      'rd.draw_springs(res["stiffness"], res["point"])\nplt.show()'),
        new_markdown_cell("## Deflections under the load cases\n\nThe wrench acts at the reference point; "
                          "the twist is C w."),
        new_code_cell('rd.show(rd.deflection_html(res["deflections"], 6))'),
        new_markdown_cell(_INTERNAL),
        new_code_cell('rd.show(rd.internal_html(res["internal"], 6))'),
    ]


def _puu3_cells() -> list:
    return [
        new_markdown_cell("## The machine\n\nThe 3-PUU of Li & Xu (2008) with the given parameters "
                          "(`stiffkit.puu.PUU3`), drawn at each pose analysed."),
        new_code_cell("rd.show(rd.puu_parameters_html(DESCRIPTION))\nrd.draw_puu(model, DESCRIPTION)\nplt.show()"),
        new_markdown_cell("## Stiffness at the poses\n\nK = Jᵀ χ J (Li & Xu eq. (21)) at the platform centre "
                          "P, twist (translation, rotation), wrench (force, moment), base-frame axes; its "
                          "eigenvalues (SI, mixed units as in the paper), the eigenscrew springs and the "
                          "deflections under the load cases at every pose."),
        new_code_cell("res = analysis.puu3(model, DESCRIPTION, progress=rd.progress)\n"
                      "rd.show_puu_poses(res, DESCRIPTION)"),
        new_markdown_cell(_PUU_INTERNAL),
        new_code_cell("rd.show(rd.puu_internal_html(res))"),
        new_markdown_cell("The eigenscrew springs of K at the first pose, drawn about the platform centre "
                          "(Li & Xu Fig. 9):"),
        new_code_cell('rd.draw_springs(res["poses"][0]["stiffness"], res["poses"][0]["pose"])\nplt.show()'),
        new_markdown_cell("## Minimum and maximum stiffness maps\n\nThe smallest and largest eigenvalue of K "
                          "over a horizontal section of the workspace (Li & Xu Fig. 7); blank where the pose "
                          "is out of reach."),
        new_code_cell("rd.draw_puu_maps(res)\nplt.show()"),
        new_markdown_cell("## Global indices of the usable workspace\n\nThe minimum of the minimum "
                          "eigenvalues and the maximum of the maximum ones over the reachable poses of the "
                          "usable cube centred at home (Li & Xu section 4.1, Fig. 8)."),
        new_code_cell("rd.show(rd.global_html(res))"),
        new_markdown_cell(_PUU_LOADED),
        new_code_cell('rd.show(rd.loaded_html(res["loaded"], kind="puu3"))'),
    ]


def template(kind: str) -> nbformat.NotebookNode:
    """The report notebook of one kind (``planar``, ``spatial``, ``puu3``), not executed."""
    body = {"planar": _planar_cells, "spatial": _spatial_cells, "puu3": _puu3_cells}[kind]()
    cells = [new_markdown_cell(_INTRO),
             new_code_cell(parameters_source(), metadata={"tags": ["parameters"]}),
             new_code_cell(_SETUP)]
    cells += body
    cells += [new_markdown_cell("## Results as data\n\nThe numbers above, machine-readable "
                                "(`stiffkit.report.read_results`)."),
              new_code_cell(_RESULTS, metadata={"tags": ["report-results"]}),
              new_code_cell(_FOOTER, metadata={"tags": ["footer"]})]
    nb = new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "language_info": {"name": "python"}})
    return nb
