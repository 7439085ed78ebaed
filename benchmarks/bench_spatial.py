"""Speed of the spatial engine: the 3-PUU per pose (engine, closed form, Li & Xu) and the PyNite check.

    .venv/bin/python benchmarks/bench_spatial.py

Prints wall times per pose (best of a few repeats); nothing is asserted.
"""
from __future__ import annotations

import time

import numpy as np

from stiffkit.fea.frame3d import frame_stiffness
from stiffkit.papers.li_xu_spatial import closed_form_stiffness, spatial_stiffness
from stiffkit.puu import PUU3


def best(f, repeat=5, number=1):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            f()
        times.append((time.perf_counter() - t) / number)
    return min(times)


def main() -> None:
    m = PUU3()
    home = m.home()
    grid = m.usable_cube(step=0.01).reshape(-1, 3)
    t_engine = best(lambda: spatial_stiffness(m, home), number=20)
    t_closed = best(lambda: closed_form_stiffness(m, grid)) / len(grid)
    t_lixu = best(lambda: m.stiffness(grid)) / len(grid)
    print(f"3-PUU, spatial engine (Arm/Mechanism objects): {t_engine * 1e3:8.3f} ms per pose")
    print(f"3-PUU, closed form, vectorised over {len(grid)} poses: {t_closed * 1e6:8.3f} us per pose")
    print(f"3-PUU, Li & Xu J^T chi J, vectorised:          {t_lixu * 1e6:8.3f} us per pose")

    import sys
    sys.path.insert(0, "tests")
    from test_spatial_fea import random_mechanism
    mech = random_mechanism(11)
    t_proc = best(lambda: mech.stiffness(), number=10)
    t_fe = best(lambda: frame_stiffness(mech), repeat=3)
    print(f"random 3-arm mechanism: procedure {t_proc * 1e3:.2f} ms, PyNite frame model {t_fe * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
