"""The wheel, installed as an engineer would (issue 14 item 1): plain ``pip install`` into a fresh venv.

Builds the wheel of this checkout, installs it into a new virtual environment with ``pip install
WHEEL`` (no requirements file: every runtime dependency must come from the wheel's metadata), and runs
``stiffkit --version`` and ``stiffkit report`` on every file in ``examples/`` there.

It downloads packages and starts kernels, so it runs only from ``make wheel-check`` (part of
``make test``), which sets ``STIFFKIT_WHEEL_CHECK=1``; elsewhere it is skipped.  By hand, with other
notebook runs about: ``STIFFKIT_NB_LOCK=/tmp/stiffkit-nb.lock`` takes the lock around each report only.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.yaml"))
#: examples that show plausibility warnings on purpose -> how many (as tests/test_report_warnings.py)
EXPECTED_WARNINGS = {"puu3-loaded.yaml": 1}

pytestmark = pytest.mark.skipif(os.environ.get("STIFFKIT_WHEEL_CHECK") != "1",
                                reason="builds and installs the wheel: run by `make wheel-check`")


def _run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def _kernel(cmd):
    """A command that starts a kernel, under the notebook lock when STIFFKIT_NB_LOCK names one (runs by hand)."""
    lock = os.environ.get("STIFFKIT_NB_LOCK", "none")
    return cmd if lock == "none" else ["flock", lock, *cmd]


def _ready(base: Path) -> dict | None:
    """The venv of an earlier run in ``base`` (``STIFFKIT_WHEEL_VENV_DIR``), or None."""
    if not (base / "installed").is_file():
        return None
    venv = base / "venv"
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV", "JUPYTER"))}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    return {"wheel": next((base / "dist").glob("stiffkit-*.whl")), "venv": venv, "env": env, "base": base}


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    # make test installs the wheel in one step (kernel-free, beside the notebook runs) and runs the
    # reports in a later one (under the notebook lock): both name the same STIFFKIT_WHEEL_VENV_DIR
    shared = os.environ.get("STIFFKIT_WHEEL_VENV_DIR")
    if shared:
        base = Path(shared).resolve()
        found = _ready(base)
        if found:
            return found
        import shutil
        shutil.rmtree(base, ignore_errors=True)
        base.mkdir(parents=True)
    else:
        base = tmp_path_factory.mktemp("wheel")
    dist = base / "dist"
    t0 = time.perf_counter()
    r = _run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "--quiet", "--disable-pip-version-check",
              "-w", str(dist)], timeout=600)
    assert r.returncode == 0, r.stderr
    wheel = next(dist.glob("stiffkit-*.whl"))
    venv = base / "venv"
    r = _run([sys.executable, "-m", "venv", str(venv)], timeout=300)
    assert r.returncode == 0, r.stderr
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV", "JUPYTER"))}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    r = _run([str(venv / "bin" / "pip"), "install", "--quiet", "--disable-pip-version-check", str(wheel)],
             timeout=1200, env=env)
    assert r.returncode == 0, r.stderr
    print(f"\nwheel built and installed in {time.perf_counter() - t0:.1f} s")
    (base / "installed").write_text(str(wheel))
    return {"wheel": wheel, "venv": venv, "env": env, "base": base}


def test_wheel_carries_license_and_data(installed):
    names = zipfile.ZipFile(installed["wheel"]).namelist()
    assert any(n.endswith(".dist-info/licenses/LICENSE") or n.endswith(".dist-info/LICENSE") for n in names), names
    assert "stiffkit/fea/data/nagai_liu_refinement.json" in names
    assert not any(n.startswith(("tests/", "notebooks/", "examples/")) for n in names)


def test_version(installed):
    from stiffkit import __version__
    r = _run([str(installed["venv"] / "bin" / "stiffkit"), "--version"], env=installed["env"], timeout=60)
    assert (r.returncode, r.stdout) == (0, f"stiffkit {__version__}\n"), r.stderr


def test_check_and_help_import_no_jupyter(installed):
    code = ("import sys\nfrom stiffkit.cli import main\n"
            f"status = main(['report', {str(EXAMPLES[0])!r}, '--check'])\n"
            "heavy = sorted(m for m in ('nbformat', 'nbclient', 'jupyter_client', 'ipykernel', 'markdown_it') "
            "if m in sys.modules)\nprint(status, heavy)")
    r = _run([str(installed["venv"] / "bin" / "python"), "-c", code], env=installed["env"], timeout=120)
    assert r.stdout.strip() == "0 []", r.stdout + r.stderr
    r = _run([str(installed["venv"] / "bin" / "stiffkit"), "report", "--help"], env=installed["env"], timeout=60)
    assert r.returncode == 0 and "--force" in r.stdout


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_report_of_every_example(installed, example, tmp_path):
    out = tmp_path / (example.stem + ".html")
    t0 = time.perf_counter()
    r = _run(_kernel([str(installed["venv"] / "bin" / "stiffkit"), "report", str(example), "-o", str(out),
                      "--no-progress"]), env=installed["env"], timeout=1800, cwd=tmp_path)
    elapsed = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    n = EXPECTED_WARNINGS.get(example.name, 0)
    assert re.fullmatch(rf"(stiffkit report: warning: .*\n){{{n}}}wrote {re.escape(str(out))}: K_\w+ .*, "
                        rf"{n} warnings? \(.*\)\n", r.stderr), r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([out.name, example.stem + ".ipynb"])
    page = out.read_text()
    assert "stiffkit report" in page and "Traceback" not in page
    # the report ran in the fresh environment's interpreter and its stiffkit, whatever kernelspecs exist
    import json
    nb = json.loads((tmp_path / (example.stem + ".ipynb")).read_text())
    res = next(o["data"]["application/json"] for c in nb["cells"] if "report-results" in c["metadata"].get("tags", [])
               for o in c["outputs"] if "application/json" in o.get("data", {}))
    assert Path(res["environment"]["python"]).parent == installed["venv"] / "bin"
    assert Path(res["environment"]["stiffkit"]).is_relative_to(installed["venv"])
    own = re.search(r"\((\d+\.\d) s;", r.stderr)
    print(f"\n{example.name}: first report after installation {own.group(1) if own else '?'} s as the command "
          f"reports it ({elapsed:.1f} s with any wait for the notebook lock)")
