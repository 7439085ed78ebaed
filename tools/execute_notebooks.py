#!/usr/bin/env python3
"""Execute every notebook page of the book, each in its own process, and stage the book source.

The book is built from executed copies with ``execute_notebooks: off`` (see ``tools/build_book.sh``):

1. ``execute`` (the default): read ``_toc.yml``, find every page that is a notebook (``.ipynb``, or a
   MyST markdown notebook with a ``kernelspec`` in its front matter) and execute each one in a separate
   Python process (nbclient, one kernel per notebook, the kernel's working directory the notebook's own
   folder, as in a normal run). The executed copy goes to ``_build/executed/<same relative path>.ipynb``.
   A stall -- a cell timeout, a dead kernel, a kernel that does not start, or the whole notebook running
   past its time limit -- costs one retry of that notebook only. An error in a cell that is not tagged
   ``raises-exception`` is final: the notebook fails and so does the command (after the other
   notebooks ran, so that one run shows every failure).
2. ``--stage DIR``: lay out a source tree for the build in DIR: ``_config.yml``, ``_toc.yml``, every folder
   that holds a page of the table of contents (copied whole, so figures and includes come along, but no
   ``.ipynb``), the executed notebooks in place of the sources with their portable markup rewritten for
   the book (``tools/lab/portable.py``), and links to ``web-assets`` and ``_build/reports`` (the
   ``html_static_path`` and ``html_extra_path`` of ``_config.yml``) so that relative paths in the
   configuration mean the same thing as in the repository.

Run it under the notebook lock (``flock /tmp/stiffkit-nb.lock``): two kernels starting at once stall
on a 2-core machine. ``tools/build_book.sh`` does that.
"""
from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXIT_OK, EXIT_ERROR, EXIT_STALL = 0, 1, 75


# --------------------------------------------------------------------------- the table of contents
def toc_files(toc_path: Path) -> list[str]:
    """Every ``file:`` entry of a Jupyter Book table of contents, in reading order (no extension)."""
    import yaml

    toc = yaml.safe_load(toc_path.read_text())
    found: list[str] = []

    def walk(node):
        if isinstance(node, dict):
            if isinstance(node.get("file"), str):
                found.append(node["file"])
            if isinstance(node.get("root"), str):
                found.append(node["root"])
            for key in ("parts", "chapters", "sections"):
                for child in node.get(key) or []:
                    walk(child)
        elif isinstance(node, list):
            for child in node:
                walk(child)

    walk(toc)
    return list(dict.fromkeys(found))


def _front_matter(text: str) -> dict:
    import yaml

    if not text.startswith("---"):
        return {}
    end = text.find("\n---", 3)
    if end < 0:
        return {}
    try:
        meta = yaml.safe_load(text[3:end])
    except yaml.YAMLError:
        return {}
    return meta if isinstance(meta, dict) else {}


def resolve_page(root: Path, entry: str) -> Path:
    """The source file of a toc entry (``notebooks/01-x`` -> ``notebooks/01-x.ipynb``)."""
    base = root / entry
    if base.suffix and base.is_file():
        return base
    for ext in (".ipynb", ".md", ".rst", ".myst"):
        candidate = base.with_name(base.name + ext)
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"_toc.yml entry {entry!r}: no file {entry}.ipynb/.md/.rst under {root}")


def is_notebook(path: Path) -> bool:
    """A page that is executed: a ``.ipynb`` file, or a MyST markdown notebook (``kernelspec`` front matter)."""
    if path.suffix == ".ipynb":
        return True
    if path.suffix in (".md", ".myst"):
        return "kernelspec" in _front_matter(path.read_text(encoding="utf-8"))
    return False


def notebook_pages(root: Path, toc: Path) -> list[Path]:
    return [p for p in (resolve_page(root, e) for e in toc_files(toc)) if is_notebook(p)]


# --------------------------------------------------------------------------- one notebook (child process)
POLL_SLICE = 0.5  # seconds


def _sliced(get_msg, step: float = POLL_SLICE):
    """Wrap a kernel channel's ``get_msg`` so that it polls in slices of ``step`` seconds.

    The stall seen on these machines: the kernel has replied and gone idle, but the client's asyncio
    wait on the zmq socket is never woken (zmq signals readiness on an edge-triggered descriptor, and
    the edge was missed). pyzmq re-polls the socket when a poll times out, so the message is found at
    the next timeout -- which, unsliced, is the whole cell timeout (one chapter 4 cell "took" exactly
    the 120 s timeout and then succeeded) or never (nbclient reads IOPub without a timeout). Polling in
    short slices turns such a miss into a delay of at most ``step``.
    """
    from queue import Empty

    async def get(timeout=None):
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = step if deadline is None else min(step, max(0.0, deadline - time.monotonic()))
            try:
                return await get_msg(timeout=left)
            except Empty:
                if deadline is not None and time.monotonic() >= deadline:
                    raise

    return get


def _read(src: Path):
    import nbformat

    if src.suffix == ".ipynb":
        return nbformat.read(src, as_version=4)
    from myst_nb.core.read import read_myst_markdown_notebook

    return read_myst_markdown_notebook(src.read_text(encoding="utf-8"), path=str(src))


def run_one(src: Path, dest: Path, kernel: str, cell_timeout: float, pidfile: Path | None) -> int:
    """Execute ``src`` with the kernel's cwd at its folder, write the executed copy to ``dest``."""
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError

    nb = _read(src)
    nb.metadata["kernelspec"] = {"name": kernel, "display_name": "Python 3", "language": "python"}
    times: dict[int, float] = {}
    started: dict[int, float] = {}

    client = NotebookClient(
        nb, kernel_name=kernel, timeout=cell_timeout, startup_timeout=60, allow_errors=False,
        store_widget_state=True, resources={"metadata": {"path": str(src.parent)}},
    )

    def on_start(notebook):
        for channel in (client.kc.shell_channel, client.kc.iopub_channel):
            channel.get_msg = _sliced(channel.get_msg)
        pid = getattr(getattr(client.km, "provisioner", None), "pid", None)
        if pidfile is not None and pid:
            pidfile.write_text(str(pid))

    def on_cell_start(cell, cell_index):
        started[cell_index] = time.perf_counter()

    def on_cell_executed(cell, cell_index, execute_reply):
        times[cell_index] = time.perf_counter() - started.get(cell_index, time.perf_counter())

    client.on_notebook_start = on_start
    client.on_cell_start = on_cell_start
    client.on_cell_executed = on_cell_executed
    try:
        client.execute()
    except CellTimeoutError as err:
        print(f"  stall: a cell ran past {cell_timeout:g} s ({str(err).splitlines()[0][:200]})", file=sys.stderr)
        return EXIT_STALL
    except DeadKernelError as err:
        print(f"  stall: the kernel died ({err})", file=sys.stderr)
        return EXIT_STALL
    except CellExecutionError as err:
        print(f"  error in {src.name}:\n{err}", file=sys.stderr)
        return EXIT_ERROR
    except Exception as err:  # kernel start-up failures, zmq errors: a stall, not a fault of the notebook
        text = f"{type(err).__name__}: {err}"
        if any(s in text for s in ("Kernel didn't respond", "ZMQ", "zmq", "TimeoutError", "Kernel died")):
            print(f"  stall: {text[:300]}", file=sys.stderr)
            return EXIT_STALL
        raise
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = dest.with_name(dest.name + ".part")
    nbformat.write(nb, tmp)
    tmp.replace(dest)
    if times:
        slow = max(times, key=times.get)
        print(f"  slowest cell: index {slow}, {times[slow]:.1f} s ({len(times)} code cells)")
    return EXIT_OK


# --------------------------------------------------------------------------- the driver
def _is_kernel(pid: int) -> bool:
    try:
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
    except OSError:
        return False
    return b"ipykernel" in cmd


def _kill_kernel(pidfile: Path) -> None:
    """Stop the kernel the child started (by its recorded pid), if it is still alive."""
    try:
        pid = int(pidfile.read_text())
    except (OSError, ValueError):
        return
    if not _is_kernel(pid):
        return
    try:
        os.killpg(pid, signal.SIGKILL)  # the kernel leads its own session (jupyter_client)
    except ProcessLookupError:
        pass
    except PermissionError:
        os.kill(pid, signal.SIGKILL)


def execute_all(pages: list[Path], root: Path, out: Path, kernel: str, cell_timeout: float,
                notebook_timeout: float, retries: int) -> int:
    failed, stalls, total = [], 0, time.perf_counter()
    print(f"executing {len(pages)} notebooks, one process and one kernel each "
          f"(cell timeout {cell_timeout:g} s, notebook timeout {notebook_timeout:g} s, {retries} retry)")
    for src in pages:
        rel = src.relative_to(root)
        dest = (out / rel).with_suffix(".ipynb")
        dest.unlink(missing_ok=True)
        for attempt in range(retries + 1):
            t0 = time.perf_counter()
            with tempfile.TemporaryDirectory() as tmp:
                pidfile = Path(tmp) / "kernel.pid"
                cmd = [sys.executable, str(Path(__file__).resolve()), "--one", str(src), str(dest),
                       "--kernel", kernel, "--cell-timeout", str(cell_timeout), "--pidfile", str(pidfile)]
                # the book shows each slider panel's precomputed player (stiffkit.player), whatever started us
                env = dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1", STIFFKIT_PANELS="player")
                child = subprocess.Popen(cmd, start_new_session=True, env=env)
                try:
                    code = child.wait(timeout=notebook_timeout)
                except subprocess.TimeoutExpired:
                    os.killpg(child.pid, signal.SIGKILL)
                    child.wait()
                    print(f"  stall: the notebook ran past {notebook_timeout:g} s", file=sys.stderr)
                    code = EXIT_STALL
                finally:
                    _kill_kernel(pidfile)
            dt = time.perf_counter() - t0
            if code == EXIT_OK:
                print(f"ok     {rel}  {dt:6.1f} s" + (f"  (attempt {attempt + 1})" if attempt else ""), flush=True)
                break
            if code == EXIT_STALL:
                stalls += 1
                if attempt < retries:
                    print(f"stall  {rel}  after {dt:.1f} s; retrying this notebook", flush=True)
                    continue
            print(f"FAILED {rel}  {dt:6.1f} s  ({'stalled' if code == EXIT_STALL else 'error'}, exit {code})",
                  flush=True)
            failed.append(str(rel))
            break
    print(f"executed {len(pages) - len(failed)} of {len(pages)} notebooks in {time.perf_counter() - total:.1f} s, "
          f"{stalls} stall(s)")
    if failed:
        print("failed: " + ", ".join(failed), file=sys.stderr)
        return 1
    return 0


def _portable_to_book(path: Path, root: Path) -> None:
    """Rewrite a staged chapter's portable markup (what JupyterLab shows) into the book's markup.

    tools/lab/portable.py (see its docstring): ``{eval}`name``` -> ``{glue:text}``/``{glue:math}``, the
    ``{abbr}`` citations -> ``{footcite}``, cross-chapter links -> ``{ref}``, the ``references`` cell ->
    ``{footbibliography}``. It needs the executed outputs (the glued values), so it runs on the staged
    executed copy, never on the source. A PortableMarkupError names the cell and stops the build.
    """
    import importlib.util

    import nbformat

    module = root / "tools" / "lab" / "portable.py"
    if not module.is_file():
        return
    spec = importlib.util.spec_from_file_location("portable", module)
    portable = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(portable)
    nb = nbformat.read(path, as_version=4)
    portable.to_book(nb, root / "book" / "references.bib", path=str(path.relative_to(path.parents[1])))
    nbformat.write(nb, path)


def stage(pages: list[Path], all_pages: list[Path], root: Path, executed: Path, dest: Path) -> None:
    """A source tree for ``jupyter-book build``: config, toc, page folders, executed notebooks."""
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    for name in ("_config.yml", "_toc.yml"):
        shutil.copy2(root / name, dest / name)
    folders = sorted({p.relative_to(root).parts[0] for p in all_pages if len(p.relative_to(root).parts) > 1})
    # notebooks come from the executed copies only (one outside the toc is not built: only_build_toc_files)
    ignore = shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__", "_build", "*.ipynb")
    for folder in folders:
        shutil.copytree(root / folder, dest / folder, ignore=ignore)
    for p in all_pages:  # pages at the top level (e.g. a root intro.md)
        if len(p.relative_to(root).parts) == 1:
            shutil.copy2(p, dest / p.name)
    for src in pages:
        rel = src.relative_to(root)
        done = (executed / rel).with_suffix(".ipynb")
        if not done.is_file():
            raise FileNotFoundError(f"no executed copy of {rel} at {done}: run the executor first")
        (dest / rel).unlink(missing_ok=True)  # a MyST notebook source is replaced by its .ipynb
        staged = (dest / rel).with_suffix(".ipynb")
        shutil.copy2(done, staged)
        _portable_to_book(staged, root)
    # the paths in _config.yml are relative to the source folder: make them resolve as in the repository
    for link in ("web-assets", "_build/reports"):
        target = root / link
        target.mkdir(parents=True, exist_ok=True)
        (dest / link).parent.mkdir(parents=True, exist_ok=True)
        (dest / link).symlink_to(target, target_is_directory=True)
    print(f"staged {len(all_pages)} pages ({len(pages)} executed) in {dest}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--toc", default=str(ROOT / "_toc.yml"))
    ap.add_argument("--out", default=str(ROOT / "_build" / "executed"), help="folder for the executed copies")
    ap.add_argument("--kernel", default="python3")
    ap.add_argument("--cell-timeout", type=float, default=120.0, help="seconds per cell")
    ap.add_argument("--notebook-timeout", type=float, default=600.0, help="seconds per notebook")
    ap.add_argument("--retries", type=int, default=1, help="retries of a notebook that stalled")
    ap.add_argument("--stage", metavar="DIR", help="lay out the book source in DIR (after execution)")
    ap.add_argument("--no-execute", action="store_true", help="only stage (needs earlier executed copies)")
    ap.add_argument("--recorded", metavar="FOLDER", action="append", default=[],
                    help="the notebooks under this source folder (e.g. notebooks) were executed by nbval with "
                         "tools/nbval_record.py: take their copies from --out (each must exist and be newer "
                         "than its source) and execute only the other pages (make test)")
    ap.add_argument("--one", nargs=2, metavar=("SRC", "DEST"), help=argparse.SUPPRESS)
    ap.add_argument("--pidfile", help=argparse.SUPPRESS)
    ap.add_argument("pages", nargs="*", help="execute only these notebooks (paths); default: every one in the toc")
    args = ap.parse_args(argv)

    if args.one:
        return run_one(Path(args.one[0]).resolve(), Path(args.one[1]), args.kernel, args.cell_timeout,
                       Path(args.pidfile) if args.pidfile else None)

    toc = Path(args.toc).resolve()
    root = toc.parent
    all_pages = [resolve_page(root, e) for e in toc_files(toc)]
    pages = [p for p in all_pages if is_notebook(p)]
    if args.pages:
        wanted = {Path(p).resolve() for p in args.pages}
        unknown = wanted - set(pages)
        if unknown:
            ap.error("not a notebook of the table of contents: " + ", ".join(map(str, sorted(unknown))))
        pages = [p for p in pages if p in wanted]
    if args.recorded:
        recorded = [p for p in pages if p.relative_to(root).parts[0] in args.recorded]
        out = Path(args.out).resolve()
        for src in recorded:
            copy = (out / src.relative_to(root)).with_suffix(".ipynb")
            if not copy.is_file() or copy.stat().st_mtime < src.stat().st_mtime:
                print(f"no nbval record of {src.relative_to(root)} at {copy} (or older than its source): run "
                      "nbval with -p nbval_record --record-executed first (tools/test_all.sh)", file=sys.stderr)
                return 1
        print(f"{len(recorded)} notebooks executed by nbval (recorded copies in {out})")
        pages = [p for p in pages if p not in recorded]
    status = 0
    if not args.no_execute:
        status = execute_all(pages, root, Path(args.out).resolve(), args.kernel, args.cell_timeout,
                             args.notebook_timeout, args.retries)
    if status == 0 and args.stage:
        all_pages = [resolve_page(root, e) for e in toc_files(toc)]  # again: the toc may have changed meanwhile
        stage([p for p in all_pages if is_notebook(p)], all_pages, root, Path(args.out).resolve(),
              Path(args.stage).resolve())
    return status


if __name__ == "__main__":
    sys.exit(main())
