# The 3-PUU translational parallel machine of Li & Xu (2008) with the parameters of
# their Tables 1 and 2 (the defaults of stiffkit.puu.PUU3, written out here in full).
#
#   stiffkit report examples/puu3-default.yaml -o puu3.html
stiffkit: 1
kind: puu3
name: "3-PUU of Li & Xu (2008), Tables 1-2"

parameters:
  a: 300 mm          # radius of the circle of the rail points A_i
  b: 100 mm          # radius of the platform circle of B_i
  l: 300 mm          # leg length
  alpha: 45 deg      # rail angle to the base plane
  theta: 0 deg       # twist between OA_i and PB_i
  K_alpha: 1.45e6 N*m/rad   # lead-screw actuator stiffness
  mu_c: 0.25         # lead-screw friction coefficient
  d_s: 20 mm         # pitch diameter of the screw
  lead: 3 mm         # lead of the screw
  E: 203 GPa         # legs
  G: 78.5 GPa
  A: 2.01e-4 m^2
  I_p: 3.22e-9 m^4
  stroke: 100 mm     # |d_i| <= stroke
  cone: 20 deg       # U-joint cone half angle
  ujoint: normal
  leg_diameter: 16 mm  # round legs, for their bending stress (not in the paper: the bar of area A)

poses:
  - home
  - [30 mm, 0 mm, -250 mm]

loads:
  - name: 100 N down
    force: [0 N, 0 N, -100 N]
  - name: 100 N along x
    force: [100 N, 0 N, 0 N]

map:                 # horizontal section through home for the min/max maps (Fig. 7)
  z: home
  half: 150 mm
  n: 61

workspace:           # usable cube centred at home for the global indices (Fig. 8)
  edge: 100 mm
  step: 2 mm
  variant: K
