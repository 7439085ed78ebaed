# A small spatial example: three steel rods meet at the plate point O_T = (300, 0, 0) mm.
#  arm 1 along x, clamped at both ends (rigid joints);
#  arm 2 along -y, a flat bar (Iy != Iz, so its principal y axis is given) on a torsion spring
#        about z at the base and a passive revolute joint about x at the plate;
#  arm 3 along z, on a prismatic spring along z at the base, rigid at the plate.
#
#   stiffkit report examples/spatial-three-rods.yaml -o three-rods.html
stiffkit: 1
kind: spatial
name: three rods at one plate point
sections:
  rod: {E: 210 GPa, G: 81 GPa, diameter: 12 mm}
  flat: {E: 210 GPa, G: 81 GPa, A: 1.2e-4 m^2, Iy: 1.0e-9 m^4, Iz: 4.0e-9 m^4, J: 2.5e-9 m^4, y_axis: [0, 0, 1]}
arms:
  - points: [[0, 0, 0], [300 mm, 0, 0]]
    joints:
      - {type: R, axis: [0, 0, 1], stiffness: rigid}
      - {type: R, axis: [0, 0, 1], stiffness: rigid}
    links: [{section: rod}]
  - points: [[300 mm, 300 mm, 0], [300 mm, 0, 0]]
    joints:
      - {type: R, axis: [0, 0, 1], stiffness: 2e4 N*m/rad}
      - {type: R, axis: [1, 0, 0], stiffness: passive}
    links: [{section: flat}]
  - points: [[300 mm, 0, -300 mm], [300 mm, 0, 0]]
    joints:
      - {type: P, axis: [0, 0, 1], stiffness: 1e6 N/m}
      - {type: R, axis: [0, 1, 0], stiffness: rigid}
    links: [{section: rod}]
point: [300 mm, 0, 0]
loads:
  - {name: 10 N down, force: [0, 0, -10 N]}
  - {name: torque, moment: [0, 0, 1 N*m]}
