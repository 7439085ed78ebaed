"""What the report kernel loads while it boots, before it answers its first request.

``stiffkit report`` starts the kernel early (:func:`.execute.start_kernel`)
with ``IPKernelApp.exec_lines`` running :func:`warm` for the kind of the
description: the kernel imports the modules of the template's cells and
draws a throw-away figure (fonts, the mathtext parser, the Agg renderer)
while the command still validates the input and builds the notebook on the
other core.  No client is connected meanwhile (a second client is a known way
to leave a kernel idle with nbclient waiting, ipykernel issue 1554): the
kernel simply replies to nbclient's ``kernel_info`` request once this is done.

Nothing here computes a result or changes a setting the notebook sees: the
figure is drawn on a bare Agg canvas, outside pyplot (the inline backend
never shows it), and every name is deleted again from the kernel's namespace
(``exec_lines`` runs there).  A report executed without the preload (a kernel
started by hand, the retry after a stall) shows the same numbers and figures.

>>> exec_line("planar")
'import stiffkit.report.preload as _skp; _skp.warm("planar"); del _skp'
"""
from __future__ import annotations

import importlib

__all__ = ["MODULES", "warm", "exec_line"]

#: the modules the template's cells import, per kind ("" = every kind)
MODULES = {
    "": ["numpy", "matplotlib.pyplot", "matplotlib_inline.backend_inline", "stiffkit.report.analysis",
         "stiffkit.report.build", "stiffkit.report.display", "stiffkit.report.plausibility",
         "IPython.display"],
    "planar": ["stiffkit.planar", "stiffkit.plotting.planar", "stiffkit.report.internal", "stiffkit.loaded"],
    "spatial": ["stiffkit.spatial", "stiffkit.plotting.spatial", "stiffkit.plotting.screws", "stiffkit.screws",
                "stiffkit.report.internal", "mpl_toolkits.mplot3d"],
    "puu3": ["stiffkit.puu.model", "stiffkit.puu.kernels", "stiffkit.indices", "stiffkit.plotting.puu",
             "stiffkit.plotting.screws", "stiffkit.screws", "stiffkit.report.internal", "mpl_toolkits.mplot3d"],
}


def exec_line(kind: str) -> str:
    """The one line the kernel runs at start-up (``--IPKernelApp.exec_lines``) for a report of ``kind``."""
    if kind not in MODULES:
        kind = ""
    return f'import stiffkit.report.preload as _skp; _skp.warm("{kind}"); del _skp'


def _draw_once() -> None:
    # a bare Figure on an Agg canvas: not known to pyplot, so the inline backend never shows it
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    import io
    fig = Figure(figsize=(2, 2), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], label="a")
    ax.set_xlabel("$x$ (m)")
    ax.set_title(r"$\theta_1$ · $10^{3}$")
    ax.legend(fontsize=7)
    fig.savefig(io.BytesIO(), format="png", bbox_inches="tight")


def warm(kind: str = "") -> None:
    """Import the modules of a report of ``kind`` and draw one throw-away figure; errors are ignored.

    A module that fails to import here fails again, with its message, in the
    notebook cell that imports it.
    """
    for name in MODULES[""] + MODULES.get(kind, []):
        try:
            importlib.import_module(name)
        except Exception:           # noqa: BLE001 -- the notebook's own import reports it
            pass
    try:
        _draw_once()
    except Exception:               # noqa: BLE001
        pass
