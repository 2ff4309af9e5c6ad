# A round block (radius 3, from z = -3 to z = 0) with a blind hole of radius 0.6 and depth 2 along its
# axis: the peg_in_hole/ block with a narrower hole. The top annulus fB0 (z = 0, a face with a hole),
# the outer wall fB1, the hole's wall fB2 (concave), the hole's bottom fB3 (z = -2) and the block's
# bottom fB4 (z = -3); eB0 is the hole's mouth, the circle of radius 0.6 between fB0 and fB2.
name: block with a narrow hole
constants:
  R: 3       # the block's radius
  r: 0.6     # the hole's radius
  d: 2       # the hole's depth
faces:
  - name: fB0          # top annulus, z = 0
    x: v*cos(u)
    y: v*sin(u)
    z: 0
    u: [0, 2*pi]
    v: [r, R]
  - name: fB1          # outer wall
    x: R*cos(u)
    y: R*sin(u)
    z: v
    u: [0, 2*pi]
    v: [-3, 0]
  - name: fB2          # the hole's wall
    x: r*cos(u)
    y: r*sin(u)
    z: v
    u: [0, 2*pi]
    v: [-d, 0]
  - name: fB3          # the hole's bottom, z = -d
    x: v*cos(u)
    y: v*sin(u)
    z: -d
    u: [0, 2*pi]
    v: [0, r]
  - name: fB4          # the block's bottom, z = -3
    x: v*cos(u)
    y: v*sin(u)
    z: -3
    u: [0, 2*pi]
    v: [0, R]
