# The 3-PUU of Li & Xu (2008) with the parameters of their Tables 1 and 2 (the defaults of
# stiffkit.puu.PUU3), under the load of their Fig. 6: f_x = 20 N at the platform centre, at home.
# The report adds the section "Under load": the deformed equilibrium of Li & Xu's joint-space
# springs with exact kinematics (stiffkit.puu.loaded) next to the linear twist C w, the tangent
# stiffness K_T (Chen & Kao) next to K, and the load factor of the first limit point.
# At 20 N the deflection hardly changes (under 1 %), but the force tilts the platform and the
# tangent stiffness differs from K by about 30 % in the soft directions: the report warns that the
# linear stiffness does not hold at this load (a plausibility warning, by design of this example).
# No map and no workspace grid, so that the report stays fast.
#
#   stiffkit report examples/puu3-loaded.yaml -o puu3-loaded.html
stiffkit: 1
kind: puu3
name: "3-PUU of Li & Xu (2008) under 20 N along x"
description: >
  Li & Xu's machine (Tables 1-2) at home, loaded at the platform centre P by 20 N along x (Fig. 6).
  The linear stiffness is that of eq. (21); the loaded case shows how far it holds at this load.

poses: [home]

loads:                     # the linear deflection under the same load, for the leg-load tables
  - name: 20 N along x
    force: [20 N, 0 N, 0 N]

load:                      # the loaded case (planar and puu3)
  wrench: [20 N, 0 N, 0 N, 0 N*m, 0 N*m, 0 N*m]   # f_x, f_y, f_z at P, m_x, m_y, m_z
  pose: home                                       # or [x, y, z] of P

map: false
workspace: false
