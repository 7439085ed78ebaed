"""Mesh-refinement study of the plane-stress continuum model on the five cases of Nagai & Liu Table I.

Prints, for every case and mesh, the unknowns, the wall time and the compliance entries; then the
converged matrices next to the procedure and the paper's printed FEA.  With ``--write-cache`` it
stores the study in ``stiffkit/fea/data/nagai_liu_refinement.json`` (read by the chapter
``notebooks/03-finite-elements.ipynb``; checked by ``tests/test_fea_refinement_cache.py``).

    .venv/bin/python benchmarks/bench_fea_refinement.py               # print only
    .venv/bin/python benchmarks/bench_fea_refinement.py --write-cache # and store the cache
    .venv/bin/python benchmarks/bench_fea_refinement.py --levels 2 4 8  # quicker

The full study (levels 2 4 8 16 32) takes about 3 minutes on one core and peaks at about 3 GB
(Cases II and III at 32 elements across a 4 mm link: ~480 000 unknowns).
"""
from __future__ import annotations

import argparse
import time

import numpy as np
from tqdm import tqdm

from stiffkit.fea.refinement import CACHE_PATH, refinement_study, save_refinement
from stiffkit.papers import nagai_liu as nl

PARAMS = dict(aspect=2.0, nu=0.3, rigid_halfsize=None)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[2, 4, 8, 16, 32])
    ap.add_argument("--cases", nargs="+", default=list(nl.CASES))
    ap.add_argument("--write-cache", action="store_true")
    args = ap.parse_args()

    np.set_printoptions(precision=5, suppress=False, linewidth=120)
    studies = {}
    t0 = time.perf_counter()
    with tqdm(total=len(args.levels) * len(args.cases), desc="meshes", unit="mesh") as bar:
        for case in args.cases:
            bar.set_postfix(case=case)
            studies[case] = refinement_study(nl.case_mechanism(case), args.levels, progress=bar,
                                             **PARAMS)
    total = time.perf_counter() - t0

    idx = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
    for case, s in studies.items():
        table = nl.TABLE_OF_CASE[case]
        print(f"\nCase {case} (Table {table}), section {nl.TABLE_I[case]} m")
        print(f"{'n':>4} {'dofs':>8} {'time s':>7}  " + "  ".join(f"C{i}{j}".rjust(12) for i, j in idx))
        for n, d, t, C in zip(s["n_thick"], s["ndofs"], s["seconds"], s["compliance"]):
            C = np.asarray(C)
            print(f"{n:>4} {d:>8} {t:7.2f}  " + "  ".join(f"{C[i, j]:12.5e}" for i, j in idx))
        print(f"max relative change between the two finest meshes: {100 * s['relative_change']:.3f} %")
        Cc = np.asarray(s["compliance"][-1])
        Cp = nl.case_mechanism(case).compliance()
        F = nl.PRINTED[table]["fea"]
        print("converged continuum:\n", Cc)
        print("boundary-point rotation row:", np.asarray(s["compliance_boundary"][-1])[2])
        print("procedure:\n", Cp)
        print("printed FEA:\n", F)
        with np.errstate(divide="ignore", invalid="ignore"):
            print("continuum / procedure - 1 (%):\n", np.round(100 * (Cc / Cp - 1), 2))
    print(f"\ntotal wall time {total:.1f} s")
    if args.write_cache:
        path = save_refinement(studies, dict(PARAMS, levels=args.levels))
        print("wrote", path)
    else:
        print("(not written; pass --write-cache to update", CACHE_PATH, ")")


if __name__ == "__main__":
    main()
