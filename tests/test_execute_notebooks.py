"""tools/execute_notebooks.py: one process per notebook, a stall costs one retry, an error fails the run.

Starts real kernels (one at a time, six in two runs of the executor): helpers run it under ``flock /tmp/stiffkit-nb.lock``.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
EXECUTOR = ROOT / "tools" / "execute_notebooks.py"


def _notebook(path: Path, cells) -> None:
    nb = nbformat.v4.new_notebook()
    for source, tags in cells:
        cell = nbformat.v4.new_code_cell(source)
        if tags:
            cell.metadata["tags"] = tags
        nb.cells.append(cell)
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)


def _run(book: Path, *args):
    return subprocess.run([sys.executable, str(EXECUTOR), "--toc", str(book / "_toc.yml"),
                           "--out", str(book / "_build" / "executed"), *args],
                          capture_output=True, text=True, timeout=240)


def _book(root: Path, notebooks: dict) -> Path:
    (root / "pages").mkdir(parents=True)
    (root / "_config.yml").write_text("title: t\n")
    (root / "pages" / "intro.md").write_text("# Intro\n")
    for name, cells in notebooks.items():
        _notebook(root / "pages" / f"{name}.ipynb", cells)
    (root / "_toc.yml").write_text("format: jb-book\nroot: pages/intro\nchapters:\n"
                                   + "".join(f"- file: pages/{name}\n" for name in notebooks))
    return root


@pytest.fixture(scope="module")
def passing(tmp_path_factory):
    """One run over a good notebook and one that stalls the first time (a cell past the timeout)."""
    root = tmp_path_factory.mktemp("passing")
    marker = root / "stalled-once"
    book = _book(root / "book", {
        "good": [("import os; print(os.getcwd())", None),
                 ("raise ValueError('a lesson')", ["raises-exception"])],
        "stall": [(f"import pathlib, time\np = pathlib.Path({str(marker)!r})\nif not p.exists():\n"
                   "    p.write_text('x')\n    time.sleep(60)\nprint('second attempt')", None)],
    })
    return book, _run(book, "--cell-timeout", "3", "--stage", str(book / "_build" / "src"))


@pytest.fixture(scope="module")
def failing(tmp_path_factory):
    """One run over a notebook with an error in an untagged cell and one whose kernel dies (both fail)."""
    book = _book(tmp_path_factory.mktemp("failing") / "book", {
        "error": [("1 / 0", None)],
        "dead": [("import os; os._exit(1)", None)],
    })
    return book, _run(book)


def test_every_notebook_of_the_toc_runs_once_in_its_folder_and_a_stall_costs_one_retry(passing):
    book, proc = passing
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "ok     pages/good.ipynb" in proc.stdout
    assert "stall  pages/stall.ipynb" in proc.stdout and "(attempt 2)" in proc.stdout
    assert "executed 2 of 2 notebooks" in proc.stdout and "1 stall(s)" in proc.stdout
    good = nbformat.read(book / "_build" / "executed" / "pages" / "good.ipynb", as_version=4)
    assert good.cells[0].outputs[0]["text"].strip() == str(book / "pages")  # the kernel's cwd: the notebook's folder
    assert good.cells[1].outputs[0]["ename"] == "ValueError"  # tagged raises-exception: kept, not a failure
    src = book / "_build" / "src"
    assert (src / "_toc.yml").is_file() and (src / "pages" / "intro.md").is_file()
    staged = nbformat.read(src / "pages" / "stall.ipynb", as_version=4)
    assert staged.cells[0].outputs[0]["text"].strip() == "second attempt"


def test_an_error_in_an_untagged_cell_fails_the_run(failing):
    book, proc = failing
    assert proc.returncode == 1
    assert "FAILED pages/error.ipynb" in proc.stdout and "ZeroDivisionError" in proc.stderr
    assert "stall  pages/error.ipynb" not in proc.stdout                 # an error is final: no retry
    assert not (book / "_build" / "executed" / "pages" / "error.ipynb").exists()
    assert "executed 0 of 2 notebooks" in proc.stdout                    # the other notebook ran as well


def test_a_dead_kernel_is_retried_once_then_fails(failing):
    _, proc = failing
    assert proc.returncode == 1
    assert proc.stdout.count("stall  pages/dead.ipynb") == 1 and "FAILED pages/dead.ipynb" in proc.stdout
    assert "failed: pages/error.ipynb, pages/dead.ipynb" in proc.stderr
