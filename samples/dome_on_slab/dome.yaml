# A dome: the upper half of a unit sphere (fA0, curved, z >= 0) on a disc of radius 1 at z = 0 (fA1,
# its normal down); the circle eA0 between them is a crease of 90 degrees.
name: dome
faces:
  - name: fA0
    x: cos(u)*sin(v)
    y: sin(u)*sin(v)
    z: cos(v)
    u: [0, 2*pi]
    v: [0, pi/2]
  - name: fA1
    x: v*cos(u)
    y: -v*sin(u)
    z: 0
    u: [0, 2*pi]
    v: [0, 1]
