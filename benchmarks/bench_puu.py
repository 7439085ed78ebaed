"""Speed of the 3-PUU stiffness maps (Li & Xu 2008, section 4.1).

Times, in one run, IK + K + minimum and maximum eigenvalue over the 51^3 usable
cube (edge 0.1 m centred at home, step 0.002 m):

1. vectorised: ``PUU3.eigen_extremes`` on the whole cube (numba kernel when
   numba is installed, else batched numpy);
2. the same with the numpy backend (batched ``stiffness`` + ``eigvalsh``);
3. the same model pose by pose in a Python loop (``ik``, ``stiffness``,
   ``numpy.linalg.eigvalsh`` per pose), on a random subset of the cube,

and prints poses per second and the ratios.  Run::

    .venv/bin/python benchmarks/bench_puu.py [--loop 3000] [--repeat 7]
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from stiffkit.puu import HAVE_NUMBA, PUU3


def best_of(f, repeat, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        t0 = clock()
        f()
        times.append(clock() - t0)
    return min(times), float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--loop", type=int, default=3000, help="poses in the Python loop")
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()

    m = PUU3()
    cube = m.usable_cube(0.1, 0.002)
    P = cube.reshape(-1, 3)
    n = P.shape[0]
    print(f"3-PUU, usable cube 51^3 = {n} poses; numba: {HAVE_NUMBA}; "
          f"cores: {os.cpu_count()}; load average: {os.getloadavg()[0]:.2f}")

    t0 = time.perf_counter()
    E = m.eigen_extremes(P)                      # compiles (or loads the cache)
    print(f"first call (compile or cache load): {time.perf_counter() - t0:.3f} s")

    best, med = best_of(lambda: m.eigen_extremes(P), args.repeat)
    rate = n / best
    print(f"vectorised ({'numba' if HAVE_NUMBA else 'numpy'}): best {best * 1e3:.1f} ms, "
          f"median {med * 1e3:.1f} ms -> {rate / 1e6:.2f} M poses/s (best), {n / med / 1e6:.2f} M (median)")

    bn, mn = best_of(lambda: m.eigen_extremes(P, backend="numpy"), max(2, args.repeat // 3))
    print(f"vectorised numpy backend: best {bn * 1e3:.0f} ms -> {n / bn / 1e6:.2f} M poses/s")

    rng = np.random.default_rng(0)
    sub = P[rng.choice(n, size=min(args.loop, n), replace=False)]
    out = np.empty((sub.shape[0], 2))

    def loop():
        for j, p in enumerate(sub):
            m.ik(p)
            K = m.stiffness(p)
            w = np.linalg.eigvalsh(K)
            out[j] = w[0], w[-1]

    tl, _ = best_of(loop, 2)
    loop_rate = sub.shape[0] / tl
    print(f"Python loop (ik + stiffness + eigvalsh per pose, {sub.shape[0]} poses): "
          f"{loop_rate:.0f} poses/s")
    print(f"ratio vectorised / loop: {rate / loop_rate:.0f}x")

    # CPU time (all threads of this process): what the work costs when other
    # processes share the cores; 2 / cost is the rate on two dedicated cores
    cv, _ = best_of(lambda: m.eigen_extremes(P), args.repeat, time.process_time)
    cl, _ = best_of(loop, 1, time.process_time)
    per_pose = cv / n
    print(f"CPU cost: vectorised {per_pose * 1e9:.0f} ns/pose (all threads) -> "
          f"{2 / per_pose / 1e6:.2f} M poses/s on 2 dedicated cores; loop {cl / sub.shape[0] * 1e6:.0f} us/pose; "
          f"CPU-time ratio {cl / sub.shape[0] / per_pose:.0f}x")
    idx = [int(np.flatnonzero((P == p).all(1))[0]) for p in sub[:50]]
    err = np.abs(E[idx] - out[:50]) / np.abs(out[:50])
    print(f"check: max relative difference to eigvalsh on 50 poses: {err.max():.1e}")
    print(f"targets: >= 2 M poses/s: {'met' if rate >= 2e6 else 'NOT met'}; "
          f">= 200x the loop: {'met' if rate / loop_rate >= 200 else 'NOT met'}")


if __name__ == "__main__":
    main()
