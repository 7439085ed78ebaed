"""Time to derive the closed forms of Nagai & Liu eqs. (31)-(35) with stiffkit.planar.

Run:  .venv/bin/python benchmarks/bench_planar_closed_forms.py

Each closed form is derived from scratch (new Mechanism, symbolic lengths,
joint stiffnesses and sections) by the engine's exact passive limit
(projection), and, for comparison, by the paper's way (K*_r with the passive
stiffnesses as symbols, cancel entry by entry, substitute 0).  Target: < 10 s
each.  No simplify() of whole matrices anywhere.
"""
from __future__ import annotations

import time

import sympy as sp

from stiffkit.papers import nagai_liu as nl
from stiffkit.planar import Beam

S = nl.SYMBOLS
L = [S[k] for k in ("L11", "L12", "L21", "L22")]
K = [S[f"K_J{a}"] for a in ("11", "12", "13", "21", "22", "23")]
BEAMS = [Beam(*sp.symbols(f"E{n} A{n} I{n}", positive=True)) for n in ("11", "12", "21", "22")]
ACTIVE = [K[0], 0, 0, K[3], 0, 0]

CASES = {
    "(31) arm 1, rigid links": lambda: nl.fig5_mechanism(None, K, L).arm_stiffness(0),
    "(32) arm 2, rigid links": lambda: nl.fig5_mechanism(None, K, L).arm_stiffness(1),
    "(33) rigid links, passive": lambda: nl.fig5_mechanism(None, ACTIVE, L).stiffness(),
    "(34) all joints passive": lambda: nl.fig5_mechanism(BEAMS, [0] * 6, L).stiffness(),
    "(35) link 11 flexible": lambda: nl.fig5_mechanism([BEAMS[0], None, None, None], ACTIVE, L).stiffness(),
    "(35) by substitution (paper)": lambda: nl.fig5_mechanism(
        [BEAMS[0], None, None, None], ACTIVE, L).stiffness_by_substitution(),
    "K_r all links flexible": lambda: nl.fig5_mechanism(BEAMS, ACTIVE, L).stiffness(),
}


def main() -> None:
    print(f"{'closed form':32s} {'time (s)':>9s}  entries")
    for name, derive in CASES.items():
        t0 = time.perf_counter()
        M = derive()
        dt = time.perf_counter() - t0
        ops = sum(sp.count_ops(e) for e in M)
        flag = "" if dt < 10 else "  (over the 10 s target)"
        print(f"{name:32s} {dt:9.3f}  {ops:6d} ops{flag}")
    # numeric use of a closed form: lambdify with common subexpressions
    M = nl.fig5_mechanism(BEAMS, ACTIVE, L).stiffness()
    args = L + [K[0], K[3]] + [s for b in BEAMS for s in (b.E, b.A, b.I)]
    t0 = time.perf_counter()
    f = sp.lambdify(args, M, "numpy", cse=True)
    dt = time.perf_counter() - t0
    vals = [0.1, 0.12, 0.1, 0.12, 2e4, 3e4] + [2e11, 1.92e-4, 4.096e-9] * 4
    t1 = time.perf_counter()
    for _ in range(1000):
        f(*vals)
    dt1 = (time.perf_counter() - t1) / 1000
    print(f"{'lambdify(cse=True) of K_r':32s} {dt:9.3f}  one call {dt1 * 1e6:.1f} us")


if __name__ == "__main__":
    main()
