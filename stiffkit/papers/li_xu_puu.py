"""Numbers printed in Li & Xu (2008), "Stiffness analysis for a 3-PUU parallel
kinematic machine", Mech. Mach. Theory 43, 186-200 -- the stiffness part
(sections 3-4.1).  Copied once, used only for comparison with what stiffkit
computes (see ``book/errata/li-xu-3puu.md`` for the misprints).

Units: SI.  Matrices are in stiffkit's order, twist (translation, rotation)
and wrench (force, moment) at the platform centre P, base-frame axes.
"""
from __future__ import annotations

import numpy as np

__all__ = ["K0_PRINTED", "K0_SCALE", "EQ30_PRINTED", "EQ32_PRINTED",
           "Z_HOME_PRINTED", "MAX_DX_PRINTED", "EIG29_PRINTED"]

#: Scale factor printed after eq. (22).
K0_SCALE = 1e7

#: Eq. (22) as printed, times ``K0_SCALE``.  Row 1 is printed with five
#: entries ("9.0891 0 0 -1.0162 0"); symmetry with K51 = -1.0162 puts the
#: missing zero at column 4, which is how it is stored here.  K66 is printed
#: as 0.0001 (a value rounded away to one digit, see eq. (30)).
K0_PRINTED = np.array([
    [9.0891, 0, 0, 0, -1.0162, 0],
    [0, 9.0891, 0, 1.0162, 0, 0],
    [0, 0, 22.7228, 0, 0, 0],
    [0, 1.0162, 0, 0.1137, 0, 0],
    [-1.0162, 0, 0, 0, 0.1137, 0],
    [0, 0, 0, 0, 0, 0.0001],
])

#: Eq. (30): K0 Delta [0 0 1 0 0 0]^T = 1e3 [0 0 0 0 0 1.2658]^T, i.e. K66.
EQ30_PRINTED = 1e3 * np.array([0, 0, 0, 0, 0, 1.2658])

#: Eq. (32): Delta (K0)^-1 [0 0 1 0 0 0]^T = 1e-8 [0 0 0 0 0 0.4401]^T
#: (printed with a five-entry load vector "[0 0 1 0 0]").
EQ32_PRINTED = 1e-8 * np.array([0, 0, 0, 0, 0, 0.4401])

#: Eq. (29), the eigenstiffnesses of K0 (N; the eigenscrew chapter uses them).
EIG29_PRINTED = 1e5 * np.array([5.3631, -5.3631, 2.3984, -2.3984, 2.3984, -2.3984])

#: Section 4.1: "in the planes of z = -0.224 m (home position height)".
Z_HOME_PRINTED = -0.224

#: Section 4: "the maximum linear compliant displacement is 1.4 mm" under f_x = 20 N.
MAX_DX_PRINTED = 1.4e-3
