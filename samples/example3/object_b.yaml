# Example 3, object B (App. C, Fig. 20): a solid sphere of radius 3 with the octant x >= 0, y <= 0,
# z >= 0 cut away. f_B0 is one face of two patches (App. C's "upper" and "lower" f_B0) that join
# smoothly along the equator; fB1 (y = 0), fB2 (x = 0) and fB3 (z = 0) are the notch's quarter discs.
# Names as in Fig. 25(c): vB0 the concave vertex at the centre; vB1, vB2, vB3 the convex-concave ones on
# the x, -y and z axes; eB0 (x axis), eB1 (-y axis), eB2 (z axis) the concave straight edges; eB3
# (f_B0/fB1), eB4 (f_B0/fB2), eB5 (f_B0/fB3) the convex curved edges.
name: notched sphere
faces:
  - name: fB0
    patches:
      - name: upper
        x: 3*cos(u)*sin(v)
        y: 3*sin(u)*sin(v)
        z: 3*cos(v)
        u: [0, 3*pi/2]
        v: [0, pi/2]
      - name: lower
        x: 3*cos(u)*sin(v)
        y: 3*sin(u)*sin(v)
        z: -3*cos(v)
        u: [0, 2*pi]
        v: [0, pi/2]
  - name: fB1
    x: v*cos(u)
    y: 0
    z: v*sin(u)
    u: [0, pi/2]
    v: [0, 3]
  - name: fB2
    x: 0
    y: -v*cos(u)
    z: v*sin(u)
    u: [0, pi/2]
    v: [0, 3]
  - name: fB3
    x: v*cos(u)
    y: -v*sin(u)
    z: 0
    u: [0, pi/2]
    v: [0, 3]
edges:
  - {name: eB0, faces: [fB1, fB3]}
  - {name: eB1, faces: [fB2, fB3]}
  - {name: eB2, faces: [fB1, fB2]}
  - {name: eB3, faces: [fB0, fB1]}
  - {name: eB4, faces: [fB0, fB2]}
  - {name: eB5, faces: [fB0, fB3]}
vertices:
  - {name: vB0, at: [0, 0, 0]}
  - {name: vB1, at: [3, 0, 0]}
  - {name: vB2, at: [0, -3, 0]}
  - {name: vB3, at: [0, 0, 3]}
