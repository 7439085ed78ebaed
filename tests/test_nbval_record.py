"""tools/nbval_record.py: nbval's run of a notebook is recorded as the executed copy the book is built from.

One pytest run (nbval, in a subprocess, as make test runs it) over three small notebooks: one that passes
(its copy must hold every output of that run: streams, results with execution counts, rich displays, the
error of a ``raises-exception`` cell, and the markdown untouched), one with an untagged error (nbval fails,
no copy), and one that sends ``clear_output`` (nbval does not collect it: no copy, so the book never shows
an output the kernel took back).
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _nb(*cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = list(cells)
    return nb


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    d = tmp_path_factory.mktemp("nbval-record")
    code, md = nbformat.v4.new_code_cell, nbformat.v4.new_markdown_cell
    nbformat.write(_nb(md("# A chapter\nSome prose."),
                       code("import os\nprint('cwd', os.path.basename(os.getcwd()))\n6 * 7"),
                       code("from IPython.display import HTML, display\ndisplay(HTML('<b>bold</b>'))"),
                       code("raise ValueError('k must be positive (got -1)')", metadata={"tags": ["raises-exception"]}),
                       code("print('after the error')")), d / "good.ipynb")
    nbformat.write(_nb(code("1 / 0"), code("print('never')")), d / "broken.ipynb")
    nbformat.write(_nb(code("from IPython.display import clear_output\nprint('first')\nclear_output()\nprint('second')")),
                   d / "cleared.ipynb")
    out = d / "executed"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tools"))
    run = subprocess.run([sys.executable, "-m", "pytest", "-p", "nbval_record", "--record-executed", str(out),
                          "--nbval-lax", "--nbval-current-env", "-q", "-p", "no:cacheprovider",
                          "good.ipynb", "broken.ipynb", "cleared.ipynb"],
                         cwd=d, env=env, capture_output=True, text=True, timeout=240)
    return d, out, run


def test_nbval_still_fails_the_broken_notebook(recorded):
    _, _, run = recorded
    assert run.returncode == 1, run.stdout[-2000:]
    assert "ZeroDivisionError" in run.stdout


def test_a_passing_notebook_is_recorded_with_every_output(recorded):
    d, out, run = recorded
    nb = nbformat.read(out / "good.ipynb", as_version=4)
    nbformat.validate(nb)
    src = nbformat.read(d / "good.ipynb", as_version=4)
    assert [c.source for c in nb.cells] == [c.source for c in src.cells]
    assert nb.cells[0].cell_type == "markdown"
    first, html, error, after = nb.cells[1:]
    assert [c.execution_count for c in (first, html, error, after)] == [1, 2, 3, 4]
    assert first.outputs[0].output_type == "stream" and first.outputs[0].text == f"cwd {d.name}\n"
    assert first.outputs[1].output_type == "execute_result"
    assert first.outputs[1].data["text/plain"] == "42" and first.outputs[1].execution_count == 1
    assert html.outputs[0].output_type == "display_data" and html.outputs[0].data["text/html"] == "<b>bold</b>"
    assert error.outputs[0].output_type == "error" and error.outputs[0].ename == "ValueError"
    assert error.outputs[0].evalue == "k must be positive (got -1)"
    assert after.outputs[0].text == "after the error\n"


def test_failed_and_unrecordable_notebooks_have_no_copy(recorded):
    _, out, run = recorded
    assert sorted(p.name for p in out.iterdir()) == ["good.ipynb"]
    assert "cleared.ipynb::Cell 0 sent clear_output" in run.stdout
    assert "not recorded (a cell failed or was skipped): broken.ipynb, cleared.ipynb" in run.stdout
