"""What the report kernel loads while it boots, before it answers its first request.

``stiffkit report`` starts the kernel early (:func:`.execute.start_kernel`)
with ``IPKernelApp.exec_lines`` running :func:`warm` for the kind of the
description: the kernel imports the modules of the template's cells (about
2 s of a report's time: numpy, sympy and scipy through the engines,
matplotlib, numba for the 3-PUU) while the command still validates the input
and builds the notebook on the other core.  (A throw-away figure drawn here
as well, to load fonts and the mathtext parser, cost more than it saved the
report's first figure: measured, dropped.)  No client is connected
meanwhile (a second client is a known way to leave a kernel idle with
nbclient waiting, ipykernel issue 1554): the kernel simply replies to
nbclient's ``kernel_info`` request once this is done.

Nothing here computes a result or changes a setting the notebook sees: the
modules are imported, not called, and the one name bound in the kernel's
namespace (``exec_lines`` runs there) is deleted again.  A report executed
without the preload (a kernel started by hand, the retry after a stall)
shows the same numbers and figures.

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


def warm(kind: str = "") -> None:
    """Import the modules of a report of ``kind``; errors are ignored.

    A module that fails to import here fails again, with its message, in the
    notebook cell that imports it.
    """
    for name in MODULES[""] + MODULES.get(kind, []):
        try:
            importlib.import_module(name)
        except Exception:           # noqa: BLE001 -- the notebook's own import reports it
            pass
