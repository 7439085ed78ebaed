"""A pytest plugin: nbval's run of every notebook also gives the book its executed copies.

``make test`` used to execute every chapter twice, once under nbval (the test) and once more for the book
(tools/execute_notebooks.py), and the two runs computed the same cells. With this plugin nbval's run is
recorded: the outputs nbval reads from the kernel for each cell (every display, stream and error message,
with its metadata) are written into a copy of the notebook, which the book is then built from
(``tools/execute_notebooks.py --stage``, as with the executor's copies). nbval itself is unchanged -- it
still executes each notebook in its own kernel, in the notebook's folder, and fails on any error outside
the cells tagged ``raises-exception`` -- and a notebook is recorded only when every one of its cells
passed, so a failed or partial run never reaches the book.

usage (tools/test_all.sh)::

    PYTHONPATH=tools python -m pytest -p nbval_record --record-executed _build/executed/notebooks \\
        --nbval-lax --nbval-current-env ... notebooks

The copies are written as ``<dir>/<notebook name>.ipynb`` (the folder layout of tools/execute_notebooks.py:
``_build/executed/notebooks/`` for ``notebooks/``). Panels record what the kernel's ``STIFFKIT_PANELS``
says (the book wants ``player``: stiffkit.player). What nbval does not collect is not in the copy: widget
state (the book shows the players' ``text/html``, never a widget view) and ``update_display_data`` /
``clear_output`` messages (no chapter sends them; a cell that sends one is not recorded, so the
book never shows a stale output (tests/test_nbval_record.py)).
"""
from __future__ import annotations

import copy
from pathlib import Path

import pytest

_RECORDS = pytest.StashKey[dict]()  # per session: {notebook node id: what was recorded}
UNRECORDED = ("update_display_data", "clear_output")


def pytest_addoption(parser):
    parser.addoption("--record-executed", metavar="DIR", default=None,
                     help="write each notebook that nbval ran without a failure, with the outputs of that "
                          "run, to DIR/<name>.ipynb (stiffkit: the book is built from these copies)")


def _is_nbval_cell(item) -> bool:
    return type(item).__name__ == "IPyNbCell" and hasattr(item, "cell") and hasattr(item, "test_outputs")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    if call.when != "call" or not item.config.getoption("--record-executed") or not _is_nbval_cell(item):
        return
    report = outcome.get_result()
    state = item.config.stash.setdefault(_RECORDS, {})
    nbfile = item.parent
    entry = state.setdefault(nbfile.nodeid, {"file": nbfile, "done": {}, "failed": False})
    if report.failed or report.skipped:
        entry["failed"] = True
        return
    outputs = item.test_outputs or []
    unhandled = getattr(item, "_unhandled", None)
    if unhandled:
        entry["failed"] = True
        item.config.pluginmanager.get_plugin("terminalreporter").write_line(
            f"nbval_record: {item.nodeid} sent {unhandled}, which nbval does not collect: not recorded")
        return
    entry["done"][id(item.cell)] = [copy.deepcopy(o) for o in outputs]


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    """Watch the cell's kernel messages for the kinds nbval does not collect (they would be lost)."""
    if not item.config.getoption("--record-executed") or not _is_nbval_cell(item):
        yield
        return
    nbfile = item.parent
    get = nbfile.get_kernel_message

    def watched(*args, **kwargs):
        msg = get(*args, **kwargs)
        if msg.get("msg_type") in UNRECORDED:
            item._unhandled = msg["msg_type"]
        return msg

    nbfile.get_kernel_message = watched
    try:
        yield
    finally:
        nbfile.get_kernel_message = get


def _write(entry: dict, out_dir: Path) -> Path | None:
    import nbformat

    nbfile = entry["file"]
    nb = copy.deepcopy(nbfile.nb)
    code = [c for c in nbfile.nb.cells if c.cell_type == "code"]
    if entry["failed"] or len(entry["done"]) != len(code):
        return None
    count = 0
    for original, cell in zip(nbfile.nb.cells, nb.cells):
        if cell.cell_type != "code":
            continue
        count += 1
        cell.execution_count = count
        cell.outputs = []
        for out in entry["done"][id(original)]:
            out = nbformat.from_dict(out)  # (copied when recorded)
            if out.get("output_type") == "execute_result":
                out["execution_count"] = count
            cell.outputs.append(out)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.validate(nb)
    out_dir.mkdir(parents=True, exist_ok=True)
    dest = out_dir / Path(str(nbfile.fspath)).name
    tmp = dest.with_name(dest.name + ".part")
    nbformat.write(nb, tmp)
    tmp.replace(dest)
    return dest


@pytest.hookimpl(trylast=True)
def pytest_sessionfinish(session, exitstatus):
    out = session.config.getoption("--record-executed")
    if not out:
        return
    out_dir = Path(out)
    written, skipped = [], []
    for entry in session.config.stash.get(_RECORDS, {}).values():
        dest = _write(entry, out_dir)
        (written if dest else skipped).append(Path(str(entry["file"].fspath)).name)
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        reporter.write_line(f"nbval_record: {len(written)} executed notebook(s) written to {out_dir}"
                            + (f"; not recorded (a cell failed or was skipped): {', '.join(skipped)}"
                               if skipped else ""))
