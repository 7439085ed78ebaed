"""Speed of every chapter's slider panel, and the size of its precomputed player.

Per panel, one slider step is timed the way a live kernel runs it:
compute + redraw on the reused figure's Agg canvas (``Panel.draw``: the
update of the artists for new values, then ``fig.canvas.draw()``), over a
sweep of each slider through its player values with the others at their
defaults.  Printed: median and worst step, and the same for the whole live
update (compute, draw, encode the PNG sent to the front end), and the
median CPU time of a step (all threads of this process; a check on how much
of the wall time is other processes' load).  The 3-PUU map panel is timed with its
per-design cache cleared before every step, i.e. with the global indices
recomputed over the full 51^3 usable cube each time, and the load panel with its caches
cleared (every step solves its equilibrium from zero load, also past a limit load already found).

Then each panel's player is rendered (``Panel.player``) and the frames' bytes
summed per chapter page (budget: 3 MB per page).  Run::

    .venv/bin/python benchmarks/bench_widgets.py [--repeat 1] [--no-player]
"""
from __future__ import annotations

import argparse
import os
import re
import statistics
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from stiffkit.player import LIVE_DPI, encode_figure, frame_grid  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def _front_panel():
    """Chapter 9's panel on the cached Pareto front (as the chapter builds it, without the marked points)."""
    from stiffkit.design.cache import load_chapter9
    from stiffkit.widgets.design import front_panel
    return front_panel(load_chapter9()["front"])


def _clear_loaded():
    """Chapter 10's caches (the unloaded mechanism per case and drive, the limit loads found per ray):
    cleared before each timed step, so every step solves its equilibrium from scratch."""
    from stiffkit.widgets import loaded
    loaded._unloaded.cache_clear()
    loaded._LIMITS.clear()


def panels():
    from stiffkit.widgets import fea, loaded, planar, puu, redundancy, report, screws, spatial, springs
    return [
        ("01", "springs.two_arm_panel", springs.two_arm_panel, None),
        ("02", "planar.fig5_panel", planar.fig5_panel, None),
        ("03", "fea.section_panel", fea.section_panel, None),
        ("04", "redundancy.fig7_panel", redundancy.fig7_panel, None),
        ("05", "puu.map_panel", puu.map_panel, puu._global.cache_clear),
        ("06", "screws.screw_panel", screws.screw_panel, None),
        ("07", "spatial.models_panel", spatial.models_panel, None),
        ("08", "report.section_panel",
         lambda: report.section_panel(str(ROOT / "examples" / "fig5-nagai-liu.yaml")), None),
        ("09", "design.front_panel", _front_panel, None),
        ("10", "loaded.load_panel", loaded.load_panel, _clear_loaded),
    ]


def sweep(panel):
    """Settings of a sweep: each control through its player values, the others at their defaults."""
    defaults = {c.name: c.default for c in panel.controls}
    out = []
    for c in panel.controls:
        for v in c.player_values():
            if v != c.default:
                out.append({**defaults, c.name: v})
        out.append(dict(defaults))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1, help="sweeps per panel")
    ap.add_argument("--no-player", action="store_true", help="skip rendering the players")
    ap.add_argument("--no-latency", action="store_true", help="skip the step timings")
    args = ap.parse_args()
    from stiffkit.puu import HAVE_NUMBA
    print(f"cores: {os.cpu_count()}, load average before: {os.getloadavg()[0]:.2f}, numba: {HAVE_NUMBA}, "
          f"live image {LIVE_DPI} dpi")
    print(f"{'ch':3s} {'panel':24s} {'steps':>5s} {'median ms':>10s} {'worst ms':>9s} {'live ms':>10s} {'worst':>10s} "
          f"{'cpu ms':>8s} {'<=300 ms':>8s}")
    rows = []
    for ch, name, make, clear in panels():
        panel = make()
        rows.append((ch, name, panel))
        if args.no_latency:
            continue
        panel.draw({c.name: c.default for c in panel.controls})      # warm-up (numba, fonts)
        steps, lives, cpus = [], [], []
        for _ in range(args.repeat):
            for values in sweep(panel):
                if clear is not None:
                    clear()
                t0, c0 = time.perf_counter(), time.process_time()
                panel.draw(values)                       # compute + redraw on the Agg canvas
                steps.append(time.perf_counter() - t0)
                cpus.append(time.process_time() - c0)
                if clear is not None:
                    clear()
                t0 = time.perf_counter()
                panel.step(values)                       # what Panel.update does in a kernel:
                encode_figure(panel.fig, "png", dpi=LIVE_DPI)   # compute, draw, encode the PNG
                lives.append(time.perf_counter() - t0)
        med, worst = statistics.median(steps) * 1e3, max(steps) * 1e3
        lmed, lworst = statistics.median(lives) * 1e3, max(lives) * 1e3
        cmed = statistics.median(cpus) * 1e3
        print(f"{ch:3s} {name:24s} {len(steps):5d} {med:10.0f} {worst:9.0f} {lmed:10.0f} {lworst:10.0f} "
              f"{cmed:8.0f} {'yes' if worst <= 300 else 'NO':>8s}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    if args.no_player:
        return
    print()
    print(f"{'ch':3s} {'panel':24s} {'mode':>14s} {'frames':>6s} {'frame kB':>9s} {'html kB':>8s} {'build s':>8s}")
    pages, render = {}, {}
    for ch, name, panel in rows:
        t0 = time.perf_counter()
        html = panel.player()
        dt = time.perf_counter() - t0
        render[ch] = render.get(ch, 0.0) + dt
        grid = frame_grid(panel.controls, panel.grid_limit)
        frames = sum(len(m) for m in re.findall(r'"data:image/[a-z]+;base64,[^"]*"', html))
        pages[ch] = pages.get(ch, 0) + frames
        print(f"{ch:3s} {name:24s} {grid.mode:>14s} {len(grid.frames):6d} {frames / 1e3:9.0f} "
              f"{len(html) / 1e3:8.0f} {dt:8.1f}")
    print()
    print("frames per chapter page (budget 3000 kB): "
          + ", ".join(f"{ch}: {b / 1e3:.0f} kB" for ch, b in sorted(pages.items())))
    print("player render time per chapter (compute + draw + encode every frame): "
          + ", ".join(f"{ch}: {t:.1f} s" for ch, t in sorted(render.items()))
          + f"; total {sum(render.values()):.1f} s")


if __name__ == "__main__":
    main()
