# A peg: a cylinder of radius 1 and length 4 along z (z from -2 to 2), the ruled lateral face fA0,
# the bottom disc fA1 (z = -2) and the top disc fA2 (z = 2), the circular rims eA0 (bottom), eA1 (top).
name: peg
faces:
  - name: fA0          # lateral face
    x: cos(u)
    y: sin(u)
    z: v
    u: [0, 2*pi]
    v: [-2, 2]
  - name: fA1          # bottom disc, z = -2
    x: v*cos(u)
    y: v*sin(u)
    z: -2
    u: [0, 2*pi]
    v: [0, 1]
  - name: fA2          # top disc, z = 2
    x: v*cos(u)
    y: v*sin(u)
    z: 2
    u: [0, 2*pi]
    v: [0, 1]
