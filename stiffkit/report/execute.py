"""Running a report: validate, inject the parameters, execute (nbclient), write atomically.

:func:`run` is the whole of ``stiffkit report``: it reads and validates the
description (:mod:`.schema`), builds and evaluates the model once
(:func:`.build.check_model`) so that bad input fails before anything is
executed, fills the template (:mod:`.template`), executes it in a fresh
kernel, and writes ``REPORT.html`` and ``REPORT.ipynb`` -- each to a
temporary file in the target directory that is renamed (``os.replace``) only
once everything succeeded, so no partial output is ever left behind.
"""
from __future__ import annotations

import copy
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import nbformat

from .build import check_model
from .display import PROTOCOL_PREFIX
from .html import notebook_to_html
from .schema import DescriptionError, loads
from .template import parameters_source, template

__all__ = ["ReportError", "inject", "execute", "run", "read_results", "results_of", "sha256_of", "show_outputs"]


class ReportError(RuntimeError):
    """The report notebook failed to execute (a bug or an environment problem, not bad input)."""


def sha256_of(path: str | os.PathLike) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def inject(nb: Any, desc: dict, source: str, sha256: str, protocol: bool = False) -> Any:
    """A copy of ``nb`` with an ``injected-parameters`` cell after the ``parameters`` cell."""
    nb = copy.deepcopy(nb)
    idx = next(i for i, c in enumerate(nb.cells) if "parameters" in c.metadata.get("tags", []))
    cell = nbformat.v4.new_code_cell(parameters_source(desc, source, sha256, protocol),
                                     metadata={"tags": ["injected-parameters"]})
    nb.cells.insert(idx + 1, cell)
    return nb


def _client(nb: Any, cwd: str, timeout: int, bar_factory: Any):
    from nbclient import NotebookClient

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

    return _Client(nb, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": cwd}})


def execute(nb: Any, cwd: str, timeout: int = 900, progress: Any = None) -> Any:
    """Execute ``nb`` in a fresh python3 kernel with working directory ``cwd``.

    ``progress`` is a tqdm-like factory ``(total=, desc=) -> bar`` for the
    template's long loops, or None.

    Raises
    ------
    ReportError
        When a cell raises; the message carries the cell's error.
    """
    from nbclient.exceptions import CellExecutionError
    client = _client(nb, cwd, timeout, progress)
    try:
        # the kernel's own stderr (its start-up warnings) is not the user's business
        client.execute(stderr=subprocess.DEVNULL)
    except CellExecutionError as exc:
        raise ReportError(f"the report notebook failed: {exc.ename}: {exc.evalue}") from None
    except Exception as exc:        # a dead kernel, no python3 kernel, ...: not the user's input
        raise ReportError(f"the report notebook could not be run: {type(exc).__name__}: {exc}") from None
    return nb


def _atomic_write(path: Path, text: str) -> Path:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)      # mkstemp makes 0600; a report is an ordinary file
        return Path(tmp)
    except BaseException:
        os.unlink(tmp)
        raise


def default_output(description: str | os.PathLike) -> Path:
    """``NAME.yaml`` -> ``NAME.html`` in the current directory."""
    return Path.cwd() / (Path(description).stem + ".html")


def run(description: str | os.PathLike, output: str | os.PathLike | None = None, *,
        progress: Any = None, timeout: int = 900) -> dict:
    """Produce the report of one description file.

    Parameters
    ----------
    description : path
        The YAML description file.
    output : path, optional
        The HTML page to write; the executed notebook goes beside it with the
        suffix ``.ipynb``.  Default: ``NAME.html`` in the current directory.
    progress : callable, optional
        tqdm-like factory ``(total=, desc=)`` for the terminal progress bar.
    timeout : int
        Seconds per cell.

    Returns
    -------
    dict
        ``html`` and ``ipynb`` (the paths written), ``results`` (the numbers
        of the report, see :func:`read_results`), ``description`` (normalised).

    Raises
    ------
    DescriptionError
        Bad input (nothing is written).
    ReportError
        The notebook failed (nothing is written).
    """
    src = Path(description)
    try:
        data = src.read_bytes()
        text = data.decode("utf-8")
    except FileNotFoundError:
        raise DescriptionError("", f"file not found: {src}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DescriptionError("", f"cannot read {src}: {exc}") from None
    desc = loads(text)
    check_model(desc)
    out = Path(output) if output is not None else default_output(src)
    if out.suffix.lower() not in (".html", ".htm"):
        raise DescriptionError("", f"the output must be an .html file, not {out}")
    if not out.parent.is_dir():
        raise DescriptionError("", f"the output directory does not exist: {out.parent}")
    nb_path = out.with_suffix(".ipynb")
    sha = hashlib.sha256(data).hexdigest()
    nb = inject(template(desc["kind"]), desc, src.name, sha, protocol=True)
    execute(nb, str(out.parent.resolve()), timeout, progress)
    results = results_of(nb)
    # the executed notebook as the engineer will re-run it: no protocol lines
    for c in nb.cells:
        if "injected-parameters" in c.metadata.get("tags", []):
            c.source = parameters_source(desc, src.name, sha, protocol=False)
    page = notebook_to_html(nb, title=f"stiffkit report: {desc['name']}")
    tmp_html = _atomic_write(out, page)
    try:
        tmp_nb = _atomic_write(nb_path, nbformat.writes(nb))
    except BaseException:
        os.unlink(tmp_html)
        raise
    os.replace(tmp_nb, nb_path)
    os.replace(tmp_html, out)
    return {"html": out, "ipynb": nb_path, "results": results, "description": desc}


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
    return results_of(nbformat.read(str(path), as_version=4))


def show_outputs(path: str | os.PathLike, match: str) -> None:
    """Display again, in the current notebook, the outputs of the report cells whose source contains ``match``.

    For the book page that shows a report's tables and figures inline.

    Raises
    ------
    ReportError
        If no code cell of the executed notebook contains ``match``.
    """
    from IPython.display import display
    nb = nbformat.read(str(path), as_version=4)
    cells = [c for c in nb.cells if c.cell_type == "code" and match in c.source]
    if not cells:
        raise ReportError(f"no cell of {path} contains {match!r}")
    for c in cells:
        for o in c.get("outputs", []):
            if o.get("output_type") in ("display_data", "execute_result") and "application/json" not in o["data"]:
                display(dict(o["data"]), raw=True, metadata=dict(o.get("metadata", {})))
