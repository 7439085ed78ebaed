"""Shared pytest set-up: which test files start Jupyter kernels.

``make test`` runs the kernel-free tests (``-m "not kernel"``) beside the notebook runs and the
kernel tests (``-m kernel``) under the notebook lock, one kernel at a time (two kernels at once stall
this 2-core machine; tools/test_all.sh). A test file that starts a kernel -- a ``stiffkit report`` run,
a notebook execution -- belongs in ``KERNEL_FILES``. As a safety net, a kernel-free run
(``STIFFKIT_NO_KERNELS=1``) makes any in-process kernel start fail with a message naming the test.
"""
from __future__ import annotations

import os

import pytest

# (the report-input tests are here too: `stiffkit report` starts its kernel right after the schema check, so a
# file that fails a later check -- coincident points, an unreachable pose -- has started one; whether it got
# that far before the failure is a race, so these files run under the lock like every report)
KERNEL_FILES = {
    "test_execute_notebooks.py",
    "test_nbval_record.py",
    "test_report.py",
    "test_report_errors.py",
    "test_report_load.py",
    "test_report_targets.py",
    "test_report_warnings.py",
    "test_report_widget.py",
    "test_wheel.py",
}


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.path.name in KERNEL_FILES:
            item.add_marker(pytest.mark.kernel)


@pytest.fixture(autouse=True)
def _no_kernels_in_a_kernel_free_run(request, monkeypatch):
    if os.environ.get("STIFFKIT_NO_KERNELS") != "1" or request.node.get_closest_marker("kernel"):
        yield
        return
    try:
        from jupyter_client import manager
    except ImportError:          # pragma: no cover - jupyter_client is a dependency
        yield
        return

    def refuse(*args, **kwargs):
        raise RuntimeError(f"{request.node.nodeid} starts a Jupyter kernel: add its file to KERNEL_FILES "
                           "in tests/conftest.py (it must run under the notebook lock)")

    monkeypatch.setattr(manager.KernelManager, "start_kernel", refuse)
    monkeypatch.setattr(manager.AsyncKernelManager, "start_kernel", refuse, raising=False)
    monkeypatch.setattr(manager.KernelManager, "_async_start_kernel", refuse, raising=False)
    yield
