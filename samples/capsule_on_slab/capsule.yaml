# A capsule: a cylinder of radius 1 from z = -1 to 1 (fA0, ruled) between two hemispheres (fA1 on
# top, fA2 below). The faces meet tangentially along the two circles eA0 (fA0/fA2) and eA1 (fA0/fA1):
# smooth edges. They cannot be one face of three patches: a face of ruled and non-ruled patches is
# not ruled, and App. A would rule out the capsule's line contact lying down.
name: capsule
faces:
  - name: fA0
    x: cos(u)
    y: sin(u)
    z: v
    u: [0, 2*pi]
    v: [-1, 1]
  - name: fA1
    x: cos(u)*sin(v)
    y: sin(u)*sin(v)
    z: 1 + cos(v)
    u: [0, 2*pi]
    v: [0, pi/2]
  - name: fA2
    x: cos(u)*sin(v)
    y: -sin(u)*sin(v)
    z: -1 - cos(v)
    u: [0, 2*pi]
    v: [0, pi/2]
