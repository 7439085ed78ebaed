# The two-arm planar mechanism of Fig. 5 of Nagai & Liu (2008), case I of Table I:
# link lengths L11 = L21 = 100 mm, L12 = L22 = 120 mm, E = 200 GPa, rectangular links
# 16 mm (in the plane) x 12 mm (out of the plane), every joint rigid (the setting of
# Table II).  The geometry is stiffkit.papers.nagai_liu.fig5_mechanism(section("I")).
#
#   stiffkit report examples/fig5-nagai-liu.yaml -o fig5.html
stiffkit: 1
kind: planar
name: "Nagai & Liu (2008), Fig. 5, case I"
description: >
  Two serial arms of two links each carry the plate point P = (L11, L12).  Arm 1 runs along +x,
  then along +y to P; arm 2 runs along +y, then along -x to P.  All joints rigid, as in Table II.

sections:
  case_I:                # Table I, case I
    E: 200 GPa
    height: 16 mm        # in the plane of motion
    width: 12 mm         # out of the plane

arms:
  - points: [[0 mm, 0 mm], [100 mm, 0 mm], [100 mm, 120 mm]]
    joints: [rigid, rigid, rigid]
    links: [{section: case_I}, {section: case_I}]
  - points: [[220 mm, 20 mm], [220 mm, 120 mm], [100 mm, 120 mm]]
    joints: [rigid, rigid, rigid]
    links: [{section: case_I}, {section: case_I}]

point: [100 mm, 120 mm]  # P, the origin of the plate frame

loads:
  - name: 100 N along x
    force: [100 N, 0 N]
  - name: 100 N along y
    force: [0 N, 100 N]
  - name: 1 N*m about z
    moment: 1 N*m
