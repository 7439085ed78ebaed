"""Output targets of ``stiffkit report`` (issue 14 item 3): checked before any work, one line, status 2,
nothing written; a failure after the check (a full disk) leaves no file behind.

No kernel is started here: the target is refused before the description is analysed, and the write
failures are provoked with the notebook execution replaced by a stand-in.
"""
from __future__ import annotations

import errno
import os
import shutil
import stat
import subprocess
from pathlib import Path

import pytest

from stiffkit.cli import main
from stiffkit.report import execute, output

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FIG5 = (EXAMPLES / "fig5-nagai-liu.yaml").read_text()


@pytest.fixture
def src(tmp_path):
    p = tmp_path / "m.yaml"
    p.write_text(FIG5)
    return p


def listing(d: Path) -> list[str]:
    return sorted(str(p.relative_to(d)) for p in d.rglob("*"))


def one_line(capsys) -> str:
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


def test_directory_as_output(src, tmp_path, capsys):
    (tmp_path / "out").mkdir()
    before = listing(tmp_path)
    assert main(["report", str(src), "-o", str(tmp_path / "out")]) == 2
    assert one_line(capsys) == (f"stiffkit report: error: {tmp_path / 'out'} is a directory, not a file "
                                "(give a file name ending in .html)")
    assert listing(tmp_path) == before


def test_directory_named_like_a_page(src, tmp_path, capsys):
    (tmp_path / "r.html").mkdir()
    before = listing(tmp_path)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 2
    assert one_line(capsys) == (f"stiffkit report: error: {tmp_path / 'r.html'} is a directory, not a file "
                                "(give a file name ending in .html)")
    assert listing(tmp_path) == before


def test_missing_directory(src, tmp_path, capsys):
    before = listing(tmp_path)
    assert main(["report", str(src), "-o", str(tmp_path / "nope" / "r.html")]) == 2
    assert one_line(capsys) == f"stiffkit report: error: the output directory does not exist: {tmp_path / 'nope'}"
    assert listing(tmp_path) == before


def test_check_with_missing_directory_is_not_ok(src, tmp_path, capsys):
    assert main(["report", str(src), "--check", "-o", str(tmp_path / "nope" / "r.html")]) == 2
    assert one_line(capsys) == f"stiffkit report: error: the output directory does not exist: {tmp_path / 'nope'}"


def test_notebook_sibling_is_a_directory(src, tmp_path, capsys):
    (tmp_path / "r.ipynb").mkdir()
    before = listing(tmp_path)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 2
    assert one_line(capsys) == f"stiffkit report: error: {tmp_path / 'r.ipynb'} is a directory, not a file"
    assert listing(tmp_path) == before


@pytest.mark.parametrize("which", ["r.html", "r.ipynb"])
def test_read_only_existing_file_is_refused(src, tmp_path, capsys, which):
    f = tmp_path / which
    f.write_text("old")
    f.chmod(0o444)
    before = listing(tmp_path)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 2
    assert one_line(capsys) == (f"stiffkit report: error: {f} exists and is read-only "
                                "(use --force to replace it)")
    assert listing(tmp_path) == before and f.read_text() == "old"
    assert main(["report", str(src), "--check", "--force", "-o", str(tmp_path / "r.html")]) == 0


def test_unwritable_directory_when_creating_a_file_fails(src, tmp_path, capsys, monkeypatch):
    """What a user without write permission sees (root ignores permissions: the creation is made to fail)."""
    import tempfile

    def denied(*args, **kwargs):
        raise PermissionError(errno.EACCES, "Permission denied")
    monkeypatch.setattr(tempfile, "mkstemp", denied)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 2
    assert one_line(capsys) == f"stiffkit report: error: cannot write in the output directory {tmp_path}: Permission denied"
    assert listing(tmp_path) == ["m.yaml"]


def test_unwritable_directory_for_real(src, tmp_path, capsys):
    """An immutable directory (chattr +i) refuses new files even to root."""
    d = tmp_path / "locked"
    d.mkdir()
    if shutil.which("chattr") is None or subprocess.run(["chattr", "+i", str(d)], capture_output=True).returncode:
        pytest.skip("chattr +i is not available on this file system")
    try:
        assert main(["report", str(src), "-o", str(d / "r.html")]) == 2
        assert one_line(capsys) == (f"stiffkit report: error: cannot write in the output directory {d}: "
                                    "Operation not permitted")
        assert list(d.iterdir()) == []
    finally:
        subprocess.run(["chattr", "-i", str(d)], check=True)


# ----------------------------------------------------------------------------- failures after the check
def _fake_execution(monkeypatch):
    """Replace the kernel by a stand-in that 'executes' the notebook: a results output, no kernel."""
    def start_kernel(cwd, kind="", load=False, handover=None):
        return None

    def fake_execute(nb, cwd, timeout=900, progress=None, km=None):
        import nbformat
        for c in nb.cells:
            if "report-results" in c.metadata.get("tags", []):
                c.outputs = [nbformat.v4.new_output("display_data", data={
                    "application/json": {"kind": "planar", "conditioning": {"k_min": 1.0, "k_min_direction": [1.0, 0.0]}},
                    "text/plain": "results"})]
        return nb
    monkeypatch.setattr(execute, "start_kernel", start_kernel)
    monkeypatch.setattr(execute, "execute", fake_execute)


def test_full_disk_leaves_nothing(src, tmp_path, capsys, monkeypatch):
    _fake_execution(monkeypatch)
    real = output._temporary
    calls = []

    def second_write_fails(final, text):
        calls.append(final)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(final, text)
    monkeypatch.setattr(output, "_temporary", second_write_fails)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 1
    assert one_line(capsys) == (f"stiffkit report: error: {src}: writing {tmp_path / 'r.html'} failed: "
                                "No space left on device; nothing was written")
    assert listing(tmp_path) == ["m.yaml"]


def test_failed_rename_restores_the_previous_report(src, tmp_path, capsys, monkeypatch):
    _fake_execution(monkeypatch)
    (tmp_path / "r.html").write_text("old page")
    (tmp_path / "r.ipynb").write_text("old notebook")
    real = os.replace
    calls = []

    def replace(a, b):
        calls.append((a, b))
        if Path(b).name == "r.ipynb" and str(a).endswith(".tmp"):
            raise OSError(errno.EIO, "Input/output error")
        return real(a, b)
    monkeypatch.setattr(output.os, "replace", replace)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 1
    assert one_line(capsys).endswith("failed: Input/output error; nothing was written")
    assert listing(tmp_path) == ["m.yaml", "r.html", "r.ipynb"]
    assert (tmp_path / "r.html").read_text() == "old page"
    assert (tmp_path / "r.ipynb").read_text() == "old notebook"


def test_write_all_replaces_a_read_only_file_when_forced(tmp_path):
    f = tmp_path / "r.html"
    f.write_text("old")
    f.chmod(0o444)
    output.write_all([(f, "new"), (tmp_path / "r.ipynb", "{}")])
    assert f.read_text() == "new" and listing(tmp_path) == ["r.html", "r.ipynb"]
    assert stat.S_IMODE(f.stat().st_mode) & 0o200          # an ordinary (writable) file again


def test_dead_kernel_leaves_nothing(src, tmp_path, capsys, monkeypatch):
    def start_kernel(cwd, kind="", load=False, handover=None):
        return None

    def dead(nb, cwd, timeout=900, progress=None, km=None):
        raise execute.ReportError("the report notebook could not be run: DeadKernelError: Kernel died")
    monkeypatch.setattr(execute, "start_kernel", start_kernel)
    monkeypatch.setattr(execute, "execute", dead)
    assert main(["report", str(src), "-o", str(tmp_path / "r.html")]) == 1
    assert one_line(capsys) == (f"stiffkit report: error: {src}: the report notebook could not be run: "
                                "DeadKernelError: Kernel died")
    assert listing(tmp_path) == ["m.yaml"]
