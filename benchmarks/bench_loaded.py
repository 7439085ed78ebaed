"""Speed of the stiffness under load (stiffkit.loaded) and of the VJM (stiffkit.vjm).

Times, for the Fig. 5 mechanism of Nagai & Liu (case I, 16 x 12 mm links) and the redundant Fig. 7
mechanism with flexible links:

1. ``loaded.tangent_stiffness`` under a load (equilibrium by Newton's method + the condensed tangent
   stiffness), for the loads a load slider steps through (20 N ... 2 kN; target: under 50 ms per pose);
2. the same at zero load (no Newton iteration);
3. ``vjm.stiffness`` next to ``Mechanism.stiffness`` (MSA) on the same mechanism;
4. the load slider of chapter 10: Fig. 5 as drawn (driven joints 11, 21) and one panel state;
5. the 3-PUU of Li & Xu (``stiffkit.puu.loaded``): the loaded tangent stiffness at the home pose under
   20 N, 200 N (f_x, Li & Xu's Fig. 6 load) and 2 kN (f_z), and per pose over a 3 x 3 x 3 grid of the
   usable cube (f_x = 20 N); target: under 50 ms per pose.

Run::

    .venv/bin/python benchmarks/bench_loaded.py [--repeat 7]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from stiffkit import loaded, vjm
from stiffkit.papers import nagai_liu as nl
from stiffkit.papers import nagai_liu_redundant as nr


def timed(f, repeat):
    f()                                            # warm (imports, caches)
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return 1e3 * min(ts), 1e3 * float(np.median(ts))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    cases = {"Fig. 5, case I": nl.case_mechanism("I"),
             "Fig. 7, flexible links": nr.fig7_mechanism(links=nr.nominal_beam())}
    print(f"{'mechanism':26s} {'what':34s} {'best ms':>9s} {'median ms':>10s}")
    for name, mech in cases.items():
        for F in (20.0, 200.0, 2000.0):
            b, m = timed(lambda: loaded.tangent_stiffness(mech, [0.0, -F, 0.0]), args.repeat)
            print(f"{name:26s} {'tangent stiffness, f_y = -%g N' % F:34s} {b:9.2f} {m:10.2f}")
        b, m = timed(lambda: loaded.tangent_stiffness(mech), args.repeat)
        print(f"{name:26s} {'tangent stiffness, no load':34s} {b:9.2f} {m:10.2f}")
        b, m = timed(lambda: vjm.stiffness(mech), args.repeat)
        print(f"{name:26s} {'VJM stiffness':34s} {b:9.2f} {m:10.2f}")
        b, m = timed(lambda: mech.stiffness(), args.repeat)
        print(f"{name:26s} {'MSA stiffness':34s} {b:9.2f} {m:10.2f}")
    # the load slider of chapter 10 (Fig. 5 as drawn: drives 2e4 N m/rad, the other joints passive)
    import matplotlib
    matplotlib.use("Agg")
    from stiffkit.widgets import loaded as wl
    drawn = wl.load_model()
    for F in (20.0, 2000.0, 20000.0):
        b, m = timed(lambda: loaded.tangent_stiffness(drawn, [0.0, -F, 0.0]), args.repeat)
        print(f"{'Fig. 5 as drawn':26s} {'tangent stiffness, f_y = -%g N' % F:34s} {b:9.2f} {m:10.2f}")
    b, m = timed(lambda: wl.load_state(2.0, -90.0), args.repeat)
    print(f"{'Fig. 5 as drawn':26s} {'load panel state (2 kN)':34s} {b:9.2f} {m:10.2f}")
    eq = loaded.equilibrium(cases["Fig. 5, case I"], [0.0, -2000.0, 0.0])
    print(f"\nNewton iterations at f_y = -2 kN (Fig. 5, case I): {eq.iterations}; "
          f"{eq.model.ndof} dofs, {len(eq.model.elements)} beam elements\n")
    # the 3-PUU (Li & Xu's Jacobian model under load)
    from stiffkit.puu import PUU3
    from stiffkit.puu import loaded as puu_loaded
    m = PUU3()
    home = m.home()
    for label, w in (("f_x = 20 N", [20.0, 0, 0, 0, 0, 0]), ("f_x = 200 N", [200.0, 0, 0, 0, 0, 0]),
                     ("f_z = -2 kN", [0, 0, -2000.0, 0, 0, 0])):
        b, md = timed(lambda: puu_loaded.tangent_stiffness(m, home, w), args.repeat)
        its = puu_loaded.equilibrium(m, home, w).iterations
        print(f"{'3-PUU, home':26s} {f'tangent, {label} ({its} Newton it.)':34s} {b:9.2f} {md:10.2f}")
    b, md = timed(lambda: puu_loaded.tangent_stiffness(m, home), args.repeat)
    print(f"{'3-PUU, home':26s} {'tangent stiffness, no load':34s} {b:9.2f} {md:10.2f}")
    b, md = timed(lambda: m.stiffness(home), args.repeat)
    print(f"{'3-PUU, home':26s} {'linear K = J^T chi J':34s} {b:9.2f} {md:10.2f}")
    grid = m.usable_cube(0.1, 0.05).reshape(-1, 3)
    b, md = timed(lambda: [puu_loaded.tangent_stiffness(m, p, [20.0, 0, 0, 0, 0, 0]) for p in grid],
                  max(1, args.repeat // 3))
    print(f"{'3-PUU, 27-pose grid':26s} {'per pose, f_x = 20 N':34s} {b / len(grid):9.2f} {md / len(grid):10.2f}")


if __name__ == "__main__":
    main()
