"""What the report kernel loads while it boots, before it answers its first request.

``stiffkit report`` starts the kernel early (:func:`.execute.start_kernel`)
with ``IPKernelApp.exec_lines`` running :func:`warm` for the kind of the
description: the kernel imports the modules of the template's cells (numpy,
matplotlib, the engines and the report's display: about 0.5 s) while the
command still validates the input, builds the notebook and computes the
analysis on the other core.  (A throw-away figure drawn here
as well, to load fonts and the mathtext parser, cost more than it saved the
report's first figure: measured, dropped.)  No client is connected
meanwhile (a second client is a known way to leave a kernel idle with
nbclient waiting, ipykernel issue 1554): the kernel simply replies to
nbclient's ``kernel_info`` request once this is done.

Nothing here computes a result or changes a setting the notebook sees: the
modules are imported, not called, and the one name bound in the kernel's
namespace (``exec_lines`` runs there) is deleted again.  The one exception
changes no number: a 3-PUU kernel is started without numba, as the command
itself runs (``_without_numba``: the command computes the analysis, :mod:`.handover`).  A report executed
without the preload (a kernel started by hand, the retry after a stall)
shows the same numbers and figures.

>>> exec_line("planar")
'import stiffkit.report.preload as _skp; _skp.warm("planar"); del _skp'
>>> exec_line("puu3", load=True)
'import stiffkit.report.preload as _skp; _skp.warm("puu3", True); del _skp'
"""
from __future__ import annotations

import importlib

__all__ = ["MODULES", "LOAD_MODULES", "warm", "exec_line"]

#: the modules the template's cells import, per kind ("" = every kind)
MODULES = {
    "": ["numpy", "matplotlib.pyplot", "matplotlib_inline.backend_inline", "stiffkit.report.analysis",
         "stiffkit.report.build", "stiffkit.report.display", "stiffkit.report.plausibility",
         "IPython.display"],
    "planar": ["stiffkit.planar", "stiffkit.plotting.planar", "stiffkit.report.internal"],
    "spatial": ["stiffkit.spatial", "stiffkit.plotting.spatial", "stiffkit.plotting.screws", "stiffkit.screws",
                "stiffkit.report.internal", "mpl_toolkits.mplot3d"],
    "puu3": ["stiffkit.puu.model", "stiffkit.plotting.puu", "stiffkit.plotting.screws", "stiffkit.screws",
             "stiffkit.report.internal", "mpl_toolkits.mplot3d"],
}
# (not scipy: the eigenscrews of the springs figure need numpy only; not the workspace's modules,
# stiffkit.indices and the compiled kernels: the command computes the analysis and hands it over, .handover)

#: the modules of the loaded case (key ``load``), only when the description has one: ``stiffkit.loaded``
#: imports scipy, which a planar report without it never needs
LOAD_MODULES = {"planar": ["stiffkit.loaded"], "puu3": ["stiffkit.puu.loaded"]}


def exec_line(kind: str, load: bool = False) -> str:
    """The one line the kernel runs at start-up (``--IPKernelApp.exec_lines``) for a report of ``kind``.

    ``load``: the description has a loaded case (key ``load``).
    """
    if kind not in MODULES:
        kind = ""
    return f'import stiffkit.report.preload as _skp; _skp.warm("{kind}"{", True" if load else ""}); del _skp'


def warm(kind: str = "", load: bool = False) -> None:
    """Import the modules of a report of ``kind`` (and of its loaded case); errors are ignored.

    A module that fails to import here fails again, with its message, in the
    notebook cell that imports it.
    """
    if kind == "puu3":
        _without_numba()
    for name in MODULES[""] + MODULES.get(kind, []) + (LOAD_MODULES.get(kind, []) if load else []):
        try:
            importlib.import_module(name)
        except Exception:           # noqa: BLE001 -- the notebook's own import reports it
            pass


def _without_numba() -> None:
    """Leave numba out of a 3-PUU report's kernel (0.2-0.3 s of its start-up, 0.5 s more to load its cache).

    The kernel draws; the analysis (the workspace, where the compiled kernels would matter) is computed by
    the command, which never imports numba (``stiffkit.cli``), and handed over (:mod:`.handover`).  Without
    a handover the kernel computes it with numpy, as the command does: ``import numba`` raises
    ImportError, which ``stiffkit.puu.kernels`` expects (``HAVE_NUMBA`` False); the numbers agree with the
    compiled path to 1e-9.  The same notebook re-run in Jupyter uses numba where it is installed.  A
    kernel that has numba loaded already is left alone.
    """
    import sys
    if "numba" not in sys.modules:
        sys.modules["numba"] = None
