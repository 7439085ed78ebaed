"""Numbers printed in Li & Xu (2008), sections 4.2-4.3 (eigenscrews of K0).

Copied once from the paper, used only for comparison with what
:mod:`stiffkit.screws` computes from :class:`stiffkit.puu.PUU3` (chapter 6;
misprints in ``book/errata/li-xu-eigenscrews.md``).  Eqs. (22), (29)
eigenstiffnesses, (30) and (32) are in :mod:`stiffkit.papers.li_xu_puu`.

Units: SI; screws in ray coordinates (force, moment) about the platform
centre P, base-frame axes.
"""
from __future__ import annotations

import numpy as np

__all__ = ["PITCH29_PRINTED", "SCREWS29_PRINTED", "TABLE3_K_PRINTED", "TABLE3_N_PRINTED",
           "TABLE3_R_PRINTED", "TABLE3_P_PRINTED", "CENTRE_PRINTED"]

#: Eq. (29), [h] = diag(...), m.
PITCH29_PRINTED = np.array([0.0024, -0.0024, 0.0026, -0.0026, 0.0026, -0.0026])

#: Eq. (29), [w]: column i is the unit eigenscrew w_i.  Rows 3 and 6 are
#: printed with five entries ("1 1 0 0 0", "0.0024 -0.0024 0 0 0"); the
#: missing sixth entry is 0 in both (``|n_6| = 1`` needs ``n_6z = 0``, and eq. (28)
#: with ``r_6 = (0, 0, -0.1118)`` and ``n_6z = 0`` gives ``m_6z = 0``).
SCREWS29_PRINTED = np.array([
    [0, 0, 0.8801, -0.8262, -0.0236, -0.0247],
    [0, 0, 0.4749, -0.5634, -0.9997, -0.9997],
    [1, 1, 0, 0, 0, 0],
    [0, 0, 0.0554, -0.0608, -0.1118, -0.1117],
    [0, 0, -0.0971, 0.0939, 0, 0.0054],
    [0.0024, -0.0024, 0, 0, 0, 0],
])

#: Table 3, spring constants k (N/m); the column is headed "k x 10^-8".
TABLE3_K_PRINTED = 1e8 * np.array([1.1361, 1.1361, 0.4545, 0.4545, 0.4545, 0.4545])

#: Table 3, spring directions n^T (rows).
TABLE3_N_PRINTED = np.array([
    [0, 0, 1],
    [0, 0, 1],
    [0.8801, 0.4749, 0],
    [-0.8262, -0.5634, 0],
    [-0.0236, -0.9997, 0],
    [-0.0247, -0.9997, 0],
])

#: Table 3, points r^T (rows), m, relative to P.
TABLE3_R_PRINTED = np.array([
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, -0.1118],
    [0, 0, -0.1118],
    [0, 0, -0.1118],
    [0, 0, -0.1118],
])

#: Table 3, helical-joint pitch p = -2 pi h (m per revolution).
TABLE3_P_PRINTED = np.array([-0.0148, 0.0148, -0.0166, 0.0166, -0.0166, 0.0166])

#: Section 4.2: the centre of stiffness P_K (0, 0, -0.1118), m, relative to P.
CENTRE_PRINTED = np.array([0.0, 0.0, -0.1118])
