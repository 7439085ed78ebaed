"""Time of ``stiffkit report`` (issue 14 items 6 and 8): --check, warm reports, the first run after installation.

Prints, for every file in examples/:

* ``--check`` of the file, and of the largest accepted description (100 load cases, about 1 MB):
  target < 1 s, the command as a user runs it (a new interpreter: imports included);
* a report: the first run, then the warm ones (the same command again: the OS file cache and numba's
  cache are warm), median and worst: target <= 2.5 s warm;
* with ``--fresh``: the first report after installing the wheel into a new venv (numba compiles, no
  byte-code yet): target <= 5 s.  Builds the wheel and downloads the dependencies (a few minutes).

Every report starts a kernel: run it under the notebook lock,
``flock /tmp/stiffkit-nb.lock .venv/bin/python benchmarks/bench_report.py [--fresh] [--runs N]``, or
with ``--lock /tmp/stiffkit-nb.lock`` (the lock around each report only, its wait not timed);
``--source DIR`` times the package of another checkout (``git archive COMMIT | tar -x -C DIR``) in this
venv, to compare before and after a change.
The figures depend on the load of the machine: the load average is printed with them.

Measured (2-core machine, fresh venv from the wheel, warm median of the runs after the first; s):

=====================  ==========  =====================  ======================================
example                before (a)  after (b): run 1, 2    interleaved, before -> after (c)
=====================  ==========  =====================  ======================================
fig5-nagai-liu         2.39        2.07, 2.43             2.74 -> 2.00,  2.61 -> 1.96
spatial-three-rods     2.47        2.28, 2.18             2.67 -> 2.15,  3.27 -> 2.85
fig5-loaded            2.62        2.27, 2.57             2.89 -> 2.50,  2.87 -> 2.44
puu3-loaded            3.17        2.96, 2.95             3.45 -> 2.70,  3.88 -> 3.13
puu3-default           4.04        3.19, 4.01             4.08 -> 3.38,  4.68 -> 3.42
first after install    2.3-3.9     2.3-3.6, 2.0-4.1
``--check``            0.15-0.36   0.17-0.54              (unlocked, beside the other lanes)
=====================  ==========  =====================  ======================================

(a) session 4, ``--fresh``, a quiet machine.  (b) 2026-12-23, ``--fresh --lock /tmp/stiffkit-nb.lock
--runs 4``, load average 1.0-1.6 (other lanes busy between the locked reports: the spread of two runs
of the same code is 0.1-0.8 s); run 1 before, run 2 after the two-thread workspace of the 3-PUU (its
cells alone: 0.47 -> 0.27 s).  (c) the same day, one fresh venv, the package of the session's first
commit and of its last in turn (5, then 4 pairs per example; two windows of different load): the
change shows in the ratio, 0.73-0.87.
Where the time went (the cells' execution times are in every REPORT.ipynb): the kernel's first reply
(0.2 s of jupyter_client's IOPub flush), the teardown of the command's interpreter (0.05-0.2 s),
constrained layout (0.05-0.25 s per figure), scipy in a report without a load block (0.25 s), numba in a
3-PUU kernel with an empty cache (0.2 s), the kill wait (0.1 s poll) -- all gone; left: ipykernel's
start (0.5 s), matplotlib and the engines (0.3-0.6 s), the figures (0.3-0.6 s each, drawn twice by the
inline backend to crop them), the 3-PUU workspace (0.3 s) and scipy.linalg for the eigenscrews (0.25 s).

Then (the same day, later; ``--fresh --lock /tmp/stiffkit-nb.lock --runs 5``, load average 1.1-1.5):
mathtext labels replaced by plain text (its parser, 0.2 s), the analysis computed by the command while the
kernel boots and handed over (``stiffkit.report.handover``: the 3-PUU kernel then needs neither numba nor
the workspace), the eigenscrews by numpy (no scipy in any report kernel), every figure drawn once
(``report.figures.png_once``).  Warm medians (worst): fig5 1.88 s, fig5-loaded 1.99 (2.03), puu3-loaded
2.09 (2.12), spatial 2.20 (2.36), puu3-default 2.43 (2.47): all five within 2.5 s; first after
installation 1.67-2.88 s; ``--check`` 0.16-0.45 s.  Left in puu3-default: the kernel's start to its
first reply, 1.1-1.3 s (the critical path: the command has validated and computed by 0.8-1.0 s), and the
cells, 1.05-1.1 s (three figures, 0.25-0.4 s each, mostly text layout).
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.yaml"))


def command(source: Path | None) -> tuple[list[str], dict | None]:
    """The ``stiffkit`` command of this venv: its console script, or ``python -m stiffkit`` on ``source``.

    A venv made from requirements.txt (``make venv``) has no console script: the package is then run from
    the checkout (``source``, default this one) with PYTHONPATH, which the report's kernel inherits.
    """
    script = Path(sys.executable).with_name("stiffkit")
    if source is None and script.exists():
        return [str(script)], None
    env = dict(os.environ, PYTHONPATH=str(source or ROOT))
    return [sys.executable, "-m", "stiffkit"], env


#: with --lock: the command runs under ``flock LOCK`` and is timed inside it (the wait is not counted)
LOCK: str | None = None
_TIMER = ("import subprocess, sys, time; t = time.perf_counter(); r = subprocess.run(sys.argv[1:]); "
          "sys.stdout.write(f'\\n{time.perf_counter() - t}\\n'); sys.exit(r.returncode)")


def timed(cmd: list[str], env: dict | None = None, **kw) -> float:
    kernel = "--check" not in cmd
    if LOCK and kernel:
        cmd = ["flock", LOCK, sys.executable, "-c", _TIMER, *cmd]
    t0 = time.perf_counter()
    # in a scratch directory: `python -m` puts the working directory first on sys.path
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=tempfile.gettempdir(), **kw)
    dt = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    return float(r.stdout.strip().splitlines()[-1]) if LOCK and kernel else dt


def largest_accepted(tmp: Path) -> Path:
    text = (ROOT / "examples" / "fig5-nagai-liu.yaml").read_text()
    text += "".join(f"  - {{name: case {i}, force: [{i} N, 0 N]}}\n" for i in range(97))
    text += "#" * (999_000 - len(text.encode())) + "\n"
    p = tmp / "largest.yaml"
    p.write_text(text)
    return p


def bench(stiffkit: list[str], tmp: Path, label: str, runs: int, env: dict | None = None,
          check: bool = True) -> None:
    print(f"\n{label} ({' '.join(stiffkit)})   load average {os.getloadavg()[0]:.1f}")
    reports(stiffkit, tmp, runs, env)        # first: in a fresh venv the first report is the first run at all
    for f in (EXAMPLES + [largest_accepted(tmp)]) if check else []:
        t = min(timed(stiffkit + ["report", str(f), "--check"], env) for _ in range(3))
        print(f"  --check {f.name:28s} {t:6.2f} s   (target < 1 s)")


def reports(stiffkit: list[str], tmp: Path, runs: int, env: dict | None) -> None:
    print("  report (first run, then the warm runs: median and worst; targets: first <= 5 s after installation, "
          "warm <= 2.5 s)")
    for f in EXAMPLES:
        out = tmp / (f.stem + ".html")
        times = [timed(stiffkit + ["report", str(f), "-o", str(out), "--no-progress"], env) for _ in range(runs)]
        warm = sorted(times[1:])
        med = statistics.median(warm) if warm else float("nan")
        worst = warm[-1] if warm else float("nan")
        print(f"  report  {f.name:28s} first {times[0]:6.2f} s   warm median {med:6.2f} s   worst {worst:6.2f} s"
              f"   (load average {os.getloadavg()[0]:.1f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fresh", action="store_true", help="also time the first run after installing the wheel")
    ap.add_argument("--runs", type=int, default=3, help="reports per example (the first, then warm ones)")
    ap.add_argument("--source", type=Path, default=None,
                    help="run `python -m stiffkit` from this checkout (e.g. an older commit, to compare)")
    ap.add_argument("--no-check", action="store_true", help="skip the --check timings")
    ap.add_argument("--lock", metavar="FILE", help="take this flock around each report only (not around the "
                    "wheel build and install of --fresh), e.g. /tmp/stiffkit-nb.lock; the wait is not timed")
    args = ap.parse_args()
    global LOCK
    LOCK = args.lock
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        cmd, env = command(args.source)
        bench(cmd, tmp, f"this venv, package from {args.source or ROOT}" if env else "this venv", args.runs, env,
              check=not args.no_check)
        if args.fresh:
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "-q", "-w", str(tmp / "dist")],
                           check=True)
            subprocess.run([sys.executable, "-m", "venv", str(tmp / "venv")], check=True)
            wheel = next((tmp / "dist").glob("stiffkit-*.whl"))
            subprocess.run([str(tmp / "venv" / "bin" / "pip"), "install", "-q", "--disable-pip-version-check",
                            str(wheel)], check=True)
            print(f"\nwheel built and installed into a fresh venv in {time.perf_counter() - t0:.1f} s")
            bench([str(tmp / "venv" / "bin" / "stiffkit")], tmp, "fresh venv from the wheel (first = after install)",
                  args.runs, check=not args.no_check)


if __name__ == "__main__":
    main()
