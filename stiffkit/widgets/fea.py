"""Slider panel of chapter 3: section height, procedure vs continuum on a coarse mesh."""
from __future__ import annotations

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..fea.compare import case_with_section, percent_difference
from ..fea.continuum import solve_continuum
from ..fea.corrections import beam_compliance

__all__ = ["DEFAULTS", "section_figure", "section_panel"]

#: default slider values: case, section height (mm), elements across the height
DEFAULTS = dict(case="I", height_mm=16.0, n_thick=3)

_ENTRIES = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
_NAMES = "x y θ".split()


def section_figure(case: str = "I", height_mm: float = 16.0, n_thick: int = 3):
    """Bars of ``100 (C / C_procedure - 1)`` for the continuum and the Timoshenko beam.

    Parameters
    ----------
    case : str
        Case of Table I (its geometry and width; the height is replaced).
    height_mm : float
        Section height in mm.
    n_thick : int
        Elements across the height (3 is coarse: about 1 % low, see the chapter).

    Returns
    -------
    matplotlib Figure
    """
    m = case_with_section(case, height=height_mm * 1e-3)
    Cp = np.asarray(m.compliance(), float)
    cont = percent_difference(solve_continuum(m, n_thick=n_thick).compliance, Cp)
    timo = percent_difference(beam_compliance(m, shear=True), Cp)
    fig, ax = plt.subplots(figsize=(7, 3.4), layout="constrained")
    x = np.arange(len(_ENTRIES))
    vals_c = [cont[i, j] for i, j in _ENTRIES]
    vals_t = [timo[i, j] for i, j in _ENTRIES]
    ax.bar(x - 0.2, np.nan_to_num(vals_c), 0.4, label=f"continuum (n={n_thick})")
    ax.bar(x + 0.2, np.nan_to_num(vals_t), 0.4, label="Timoshenko beams")
    ax.axhline(0, color="k", lw=0.8)
    for s in (-3.1, 3.1):
        ax.axhline(s, color="tab:red", lw=0.8, ls="--")
    ax.set_xticks(x, [f"C[{_NAMES[i]},{_NAMES[j]}]" for i, j in _ENTRIES])
    ax.set_ylabel("difference from procedure (%)")
    ax.set_title(f"Case {case} geometry, height {height_mm:g} mm "
                 f"(h/L = {height_mm / 100:.2f}); dashed: ±3.1 %")
    ax.legend(fontsize=8)
    return fig


def _show(case, height_mm, n_thick):
    section_figure(case, height_mm, n_thick)
    plt.show()


def section_panel() -> widgets.interactive:
    """Case, section height and mesh sliders redrawing :func:`section_figure`.

    Returns
    -------
    ipywidgets.interactive
        ``.kwargs`` holds the current values.
    """
    return widgets.interactive(
        _show,
        case=widgets.Dropdown(options=["I", "II", "III", "IV", "V"], value=DEFAULTS["case"],
                              description="case"),
        height_mm=widgets.FloatSlider(value=DEFAULTS["height_mm"], min=2.0, max=30.0, step=1.0,
                                      description="height (mm)", continuous_update=False),
        n_thick=widgets.IntSlider(value=DEFAULTS["n_thick"], min=1, max=6,
                                  description="n across", continuous_update=False),
    )
