"""Speed of the chapter 4 computations (Nagai & Liu §V, Fig. 7): prints seconds per task.

Run: .venv/bin/python benchmarks/bench_redundancy.py
"""
import time

import numpy as np

from stiffkit import jointspace as js
from stiffkit.papers import nagai_liu_redundant as nr


def timed(label, f, repeat=1):
    t0 = time.perf_counter()
    for _ in range(repeat):
        out = f()
    dt = (time.perf_counter() - t0) / repeat
    print(f"{label:<70s} {dt:9.4f} s")
    return out


if __name__ == "__main__":
    s = nr.SYMBOLS
    timed("closed form, paper's pose, flexible links, exact eq. (22) (target < 10 s)",
          lambda: nr.closed_form())
    timed("closed form, paper's pose, flexible links, paper's substitution",
          lambda: nr.closed_form(method="substitution"))
    timed("joint-space K = J^T K_q J, symbolic, paper's pose",
          lambda: js.stiffness(nr.fig7_mechanism(**nr.PAPER_POSE, lengths=(s["L1"], s["L2"], s["L_T"]),
                                                 joints=[s[k] for k in ("K_J11", "K_J12", "K_J21", "K_J22")])))
    m = nr.fig7_mechanism()
    timed("joint-space stiffness, numeric, one pose", lambda: js.stiffness(m), repeat=200)
    mf = nr.fig7_mechanism(links=nr.nominal_beam())
    timed("planar engine stiffness, numeric, flexible links, one pose", lambda: mf.stiffness(), repeat=50)
    timed("fixed-base IK + joint-space stiffness, 49-pose grid",
          lambda: [js.stiffness(nr.fig7_mechanism_at((x, y))) for x in np.linspace(-0.03, 0.03, 7)
                   for y in np.linspace(-0.03, 0.03, 7)])
