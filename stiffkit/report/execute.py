"""Running a report: validate, inject the parameters, execute (nbclient), write all or nothing.

:func:`run` is the whole of ``stiffkit report``: it checks the output target
(``output.check_target``) and reads and validates the description
(:mod:`.schema`) before any work, starts a fresh kernel of the interpreter
that runs this code (``sys.executable``, whatever kernelspecs are installed),
which imports the report's modules while it boots (:mod:`.preload`), builds
and evaluates the model once meanwhile (:func:`.build.check_model`) so that
bad input fails before anything is executed (the kernel is then killed),
fills the template (:mod:`.template`), computes the report's analysis and
hands it to the kernel (:mod:`.handover`: the notebook's analysis cell then
returns it instead of computing it again; a re-run computes it), executes
the notebook in that kernel, and
writes ``REPORT.html`` and ``REPORT.ipynb`` with ``output.write_all``: both
or neither, no temporary file left.

Where the time of a report goes (2-core machine, warm, wheel installed in a
fresh venv; ``benchmarks/bench_report.py`` prints the figures): the command
starts the kernel 0.2 s in (its own imports, jupyter_client's); the kernel
boots in about 0.8 s (ipykernel 0.3 s, its set-up 0.2 s, the preloaded
modules 0.3-0.6 s) while the command validates, checks the model and builds
the notebook on the other core, and computes the analysis there (for the
3-PUU the usable workspace, 0.3-0.5 s with numpy: handed over, no longer on
the kernel's path); then the cells, 1-1.5 s, mostly the figures (0.25-0.4 s
each, drawn once and cropped: :func:`.figures.png_once`); then 0.1 s for the page,
the kernel's shutdown beside it, and the exit.  Measured and dropped: merging
cells (2 ms per cell of round trip), a throw-away figure in the preload.
"""
from __future__ import annotations

import copy
import hashlib
import json
import os
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any

from .output import OutputError, check_target, sibling_notebook, write_all
from .handover import ENV as HANDOVER_ENV
from .preload import exec_line
from .schema import DescriptionError, read_description

__all__ = ["ReportError", "OutputError", "inject", "start_kernel", "execute", "run", "read_results", "results_of", "sha256_of",
           "show_outputs", "kernel_manager_class", "default_output"]


class ReportError(RuntimeError):
    """The report notebook failed to execute (a bug or an environment problem, not bad input)."""


def sha256_of(path: str | os.PathLike) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def inject(nb: Any, desc: dict, source: str, sha256: str, protocol: bool = False, source_text: str = "") -> Any:
    """A copy of ``nb`` with an ``injected-parameters`` cell after the ``parameters`` cell."""
    import nbformat
    from .template import parameters_source
    nb = copy.deepcopy(nb)
    idx = next(i for i, c in enumerate(nb.cells) if "parameters" in c.metadata.get("tags", []))
    cell = nbformat.v4.new_code_cell(parameters_source(desc, source, sha256, protocol, source_text),
                                     metadata={"tags": ["injected-parameters"]})
    nb.cells.insert(idx + 1, cell)
    return nb


def kernel_manager_class():
    """A jupyter_client ``KernelManager`` whose kernel is ``sys.executable -m ipykernel_launcher``.

    The report runs in the interpreter (and so the stiffkit) of the command
    that started it, never in whatever kernelspec happens to be called
    ``python3`` in the user's Jupyter directories.
    """
    from jupyter_client.kernelspec import KernelSpec, KernelSpecManager
    from jupyter_client.manager import KernelManager
    from traitlets import default

    class _ThisInterpreter(KernelSpecManager):
        def get_kernel_spec(self, kernel_name):
            return KernelSpec(argv=[sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                              display_name=f"Python {sys.version.split()[0]} ({sys.executable})",
                              language="python", resource_dir="", metadata={"debugger": False})

        def find_kernel_specs(self):
            return {"python3": ""}

    class ThisInterpreterKernelManager(KernelManager):
        @default("kernel_spec_manager")
        def _kernel_spec_manager_default(self):
            return _ThisInterpreter()

        @default("client_factory")
        def _client_factory_default(self):
            return _ready_client_class()

        async def _async_wait(self, pollinterval: float = 0.1) -> None:
            # jupyter_client polls the killed kernel every 0.1 s (a tenth of a second of every report, on
            # average half of it): every 5 ms here, the same loop
            await super()._async_wait(pollinterval=min(pollinterval, 0.005))

    return ThisInterpreterKernelManager


def _ready_client_class():
    """jupyter_client's blocking client whose ``wait_for_ready`` returns as soon as the kernel has answered.

    jupyter_client's own ``wait_for_ready`` waits for ``kernel_info_reply``
    on the shell channel and one message on IOPub (the channel is
    connected), then reads IOPub until it has been quiet for 0.2 s: a fixed
    0.2 s of every report.  nbclient reads only the IOPub messages whose
    parent is the cell it executes, so the leftover status messages of the
    ``kernel_info`` requests need no flushing: this one skips that last wait
    and is otherwise the same loop.
    """
    from queue import Empty
    import time as _time

    from jupyter_client.blocking.client import BlockingKernelClient

    class _ReadyClient(BlockingKernelClient):
        def wait_for_ready(self, timeout=None):
            deadline = _time.monotonic() + (float("inf") if timeout is None else timeout)
            while True:
                self.kernel_info()
                try:
                    msg = self.shell_channel.get_msg(timeout=1)
                except Empty:
                    pass
                else:
                    if msg["msg_type"] == "kernel_info_reply":
                        try:        # IOPub connected: it carries the status messages of the request
                            self.iopub_channel.get_msg(timeout=0.2)
                        except Empty:
                            pass
                        else:
                            self._handle_kernel_info_reply(msg)
                            return
                if not self.is_alive():
                    raise RuntimeError("Kernel died before replying to kernel_info")
                if _time.monotonic() > deadline:
                    raise RuntimeError(f"Kernel didn't respond in {timeout:.0f} seconds")

    return _ReadyClient


def _client(nb: Any, cwd: str, timeout: int, bar_factory: Any, km: Any = None):
    from nbclient import NotebookClient
    from .display import PROTOCOL_PREFIX

    class _Client(NotebookClient):
        """Turns the template's progress lines into a terminal bar instead of notebook output."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.bars = {}

        def output(self, outs, msg, display_id, cell_index):
            if msg["msg_type"] == "stream" and msg["content"].get("name") == "stderr":
                txt = msg["content"].get("text", "")
                if PROTOCOL_PREFIX in txt:
                    rest = []
                    for line in txt.splitlines(keepends=True):
                        if line.startswith(PROTOCOL_PREFIX):
                            self._progress(json.loads(line[len(PROTOCOL_PREFIX):]))
                        else:
                            rest.append(line)
                    if not "".join(rest):
                        return None
                    msg = copy.deepcopy(msg)
                    msg["content"]["text"] = "".join(rest)
            return super().output(outs, msg, display_id, cell_index)

        def _progress(self, info):
            if bar_factory is None:
                return
            key = info["desc"]
            bar = self.bars.get(key)
            if bar is None:
                bar = self.bars[key] = bar_factory(total=info["total"], desc=key)
            bar.update(info["n"] - bar.n)
            if info["n"] >= info["total"]:
                bar.close()
                self.bars.pop(key, None)

    # startup_timeout: the kernel answers its first request after the preloaded imports (start_kernel)
    return _Client(nb, km=km, timeout=timeout, startup_timeout=max(120, timeout), kernel_name="python3",
                   kernel_manager_class=kernel_manager_class(),
                   resources={"metadata": {"path": cwd}})


def start_kernel(cwd: str, kind: str = "", load: bool = False, handover: str | None = None):
    """Start a kernel of ``sys.executable`` in ``cwd`` (it boots while the caller goes on).

    With ``kind`` (``planar``, ``spatial``, ``puu3``) the kernel imports the
    modules of that report's cells (with ``load``, those of the loaded case as
    well) while it boots (:mod:`.preload`, run by
    the kernel itself as ``IPKernelApp.exec_lines``), and answers its first
    request when they are loaded.  Only one client ever talks to it
    (nbclient's): a second connection that sends a request and goes away is a
    known way to leave a kernel idle with its client waiting (ipykernel issue
    1554).

    ``handover``: the path of the file where the command will put the analysis it computes meanwhile
    (:mod:`.handover`), given to the kernel in its environment.

    Returns
    -------
    jupyter_client.KernelManager
        Started; :func:`execute` shuts it down.
    """
    km = kernel_manager_class()(kernel_name="python3")
    # the modules of the report's cells, imported by the kernel itself before it serves (.preload)
    extra = [f"--IPKernelApp.exec_lines={exec_line(kind, load)}"] if kind else []
    # no IPython history: the report's cells do not belong in the user's ~/.ipython (and no sqlite at start-up)
    extra.append("--HistoryManager.enabled=False")
    # the kernel's own stderr (its start-up warnings) is not the user's business
    env = dict(os.environ)
    env.pop(HANDOVER_ENV, None)
    if handover:
        env[HANDOVER_ENV] = handover
    km.start_kernel(cwd=cwd, stderr=subprocess.DEVNULL, extra_arguments=extra, env=env)
    return km


def _shutdown(km: Any) -> None:
    try:
        km.shutdown_kernel(now=True)
    except Exception:
        pass


#: ``_DEFERRED.threads``, set by :func:`run` in its own thread while it runs: the kernel's shutdown (about
#: 0.1 s: interrupt, kill, wait for the process) goes on in a thread while the page is written, and ``run``
#: joins it before it returns or raises
_DEFERRED = threading.local()


def _stop(km: Any) -> None:
    """Shut ``km`` down: at once, or (inside :func:`run`) in a thread that ``run`` joins."""
    threads = getattr(_DEFERRED, "threads", None)
    if threads is None:
        _shutdown(km)
        return
    t = threading.Thread(target=_shutdown, args=(km,), name="stiffkit-kernel-shutdown")
    t.start()
    threads.append(t)


def execute(nb: Any, cwd: str, timeout: int = 900, progress: Any = None, km: Any = None) -> Any:
    """Execute ``nb`` in a fresh kernel of ``sys.executable`` with working directory ``cwd``.

    ``progress`` is a tqdm-like factory ``(total=, desc=) -> bar`` for the
    template's long loops, or None.  ``km``: a kernel already started by
    :func:`start_kernel` (shut down here when done), or None for a new one.

    Raises
    ------
    ReportError
        When a cell raises; the message carries the cell's error.
    """
    from nbclient.exceptions import CellExecutionError, CellTimeoutError
    fresh = copy.deepcopy(nb)
    try:
        if km is None:
            km = start_kernel(cwd)
        try:
            _client(nb, cwd, timeout, progress, km).execute()
        except (CellTimeoutError, TimeoutError, RuntimeError) as exc:
            if isinstance(exc, RuntimeError) and "didn't respond" not in str(exc):
                raise
            # a kernel that went idle with nbclient still waiting (CONTRIBUTING: the stalled-execution
            # trap): once more in a new kernel
            _shutdown(km)
            km = start_kernel(cwd)
            nb.cells = fresh.cells
            _client(nb, cwd, timeout, progress, km).execute()
    except CellExecutionError as exc:
        raise ReportError(f"the report notebook failed: {exc.ename}: {_one_line(exc.evalue)}") from None
    except Exception as exc:        # a dead kernel, no ipykernel, ...: not the user's input
        raise ReportError(f"the report notebook could not be run: {type(exc).__name__}: {_one_line(exc)}") from None
    finally:
        if km is not None:
            _stop(km)
    return nb


def _one_line(x: Any) -> str:
    return " ".join(str(x).split())


def default_output(description: str | os.PathLike) -> Path:
    """``NAME.yaml`` -> ``NAME.html`` in the current directory."""
    return Path.cwd() / (Path(description).stem + ".html")


def run(description: str | os.PathLike, output: str | os.PathLike | None = None, *,
        progress: Any = None, timeout: int = 900, force: bool = False) -> dict:
    """Produce the report of one description file.

    Parameters
    ----------
    description : path
        The YAML description file (UTF-8, at most :data:`.schema.MAX_FILE_BYTES`).
    output : path, optional
        The HTML page to write; the executed notebook goes beside it with the
        suffix ``.ipynb``.  Default: ``NAME.html`` in the current directory.
    progress : callable, optional
        tqdm-like factory ``(total=, desc=)`` for the terminal progress bar.
    timeout : int
        Seconds per cell.
    force : bool
        Replace an existing read-only page or notebook.

    Returns
    -------
    dict
        ``html`` and ``ipynb`` (the paths written), ``results`` (the numbers
        of the report, see :func:`read_results`), ``description`` (normalised),
        ``warnings`` (the plausibility warnings, also at the top of the page).

    Raises
    ------
    OutputError
        The page cannot be written there (checked first; nothing is written).
    DescriptionError
        Bad input (nothing is written).
    ReportError
        The notebook failed, or writing failed (nothing is written).
    """
    _DEFERRED.threads = []
    try:
        return _run(description, output, progress=progress, timeout=timeout, force=force)
    finally:
        stopping, _DEFERRED.threads = _DEFERRED.threads, None
        for t in stopping:              # the kernel is gone when run returns or raises: no orphan
            t.join()


def _run(description, output, *, progress, timeout, force) -> dict:
    src = Path(description)
    out = Path(output) if output is not None else default_output(src)
    check_target(out, force)
    desc, text, sha = read_description(src)   # bad syntax, keys, units fail here: no kernel started
    cwd = str(out.parent.resolve())
    import shutil
    import tempfile
    private = tempfile.mkdtemp(prefix="stiffkit-report-")     # mode 0700; removed before returning
    try:
        return _run_with(src, out, desc, text, sha, cwd, os.path.join(private, "analysis.pickle"),
                         progress=progress, timeout=timeout)
    finally:
        shutil.rmtree(private, ignore_errors=True)


def _run_with(src, out, desc, text, sha, cwd, handover, *, progress, timeout) -> dict:
    # the kernel boots and imports (.preload) on the other core while the model is checked here and the
    # analysis computed and handed over (.handover); a model the engines refuse kills it before it has
    # loaded anything
    km = start_kernel(cwd, desc["kind"], load=desc.get("load") is not None, handover=handover)
    try:
        from .build import check_model
        model = check_model(desc)
        from .plausibility import check
        found = check(desc, model)
        from .template import parameters_source, template
        nb = inject(template(desc["kind"]), desc, src.name, sha, protocol=True, source_text=text)
        _precompute(desc, model, handover, progress)
    except BaseException:
        _shutdown(km)
        raise
    execute(nb, cwd, timeout, progress, km)
    results = results_of(nb)
    # the executed notebook as the engineer will re-run it: no protocol lines
    for c in nb.cells:
        if "injected-parameters" in c.metadata.get("tags", []):
            c.source = parameters_source(desc, src.name, sha, protocol=False, source_text=text)
    import nbformat
    from .html import notebook_to_html
    page = notebook_to_html(nb, title=f"stiffkit report: {desc['name']}")
    nb_path = sibling_notebook(out)
    try:
        write_all([(out, page), (nb_path, nbformat.writes(nb))])
    except OSError as exc:
        raise ReportError(f"writing {out} failed: {exc.strerror or exc}; nothing was written") from None
    return {"html": out, "ipynb": nb_path, "results": results, "description": desc, "warnings": found}


def _precompute(desc: dict, model: Any, path: str, progress: Any = None) -> None:
    """The report's analysis, computed here while the kernel boots, written to ``path`` for it (:mod:`.handover`).

    ``progress``: the terminal bar's factory (:func:`run`), shown over the 3-PUU workspace's slices.  If
    the analysis fails, nothing is written: the notebook's cell computes it and reports the error as it
    would.
    """
    from . import analysis
    from .handover import write
    kind = desc["kind"]
    extra = {}
    if kind == "puu3" and progress is not None:
        def over(iterable, total, desc):
            bar = progress(total=total, desc=desc)
            for x in iterable:
                yield x
                bar.update(1)
            bar.close()
        extra["progress"] = over
    try:
        result = getattr(analysis, kind).__wrapped__(model, desc, **extra)
    except Exception:           # noqa: BLE001 -- the kernel computes it again and says what went wrong
        return
    write(path, kind, json.loads(json.dumps(desc)), result)


def results_of(nb: Any) -> dict:
    """The machine-readable results of an executed report notebook."""
    for c in nb.cells:
        if "report-results" in c.metadata.get("tags", []):
            for o in c.get("outputs", []):
                if "application/json" in o.get("data", {}):
                    return o["data"]["application/json"]
    raise ReportError("the notebook has no results output (was it executed?)")


def read_results(path: str | os.PathLike) -> dict:
    """The results stored in an executed ``REPORT.ipynb``."""
    import nbformat
    return results_of(nbformat.read(str(path), as_version=4))


def show_outputs(path: str | os.PathLike, match: str) -> None:
    """Display again, in the current notebook, the outputs of the report cells whose source contains ``match``.

    For the book page that shows a report's tables and figures inline.

    Raises
    ------
    ReportError
        If no code cell of the executed notebook contains ``match``.
    """
    import nbformat
    from IPython.display import display
    nb = nbformat.read(str(path), as_version=4)
    cells = [c for c in nb.cells if c.cell_type == "code" and match in c.source]
    if not cells:
        raise ReportError(f"no cell of {path} contains {match!r}")
    for c in cells:
        for o in c.get("outputs", []):
            if o.get("output_type") in ("display_data", "execute_result") and "application/json" not in o["data"]:
                display(dict(o["data"]), raw=True, metadata=dict(o.get("metadata", {})))
