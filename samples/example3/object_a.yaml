# Example 3, object A (App. C, Fig. 20): the first octant of a solid sphere of radius 2.
# fA0 is the spherical face; fA1 (y = 0), fA2 (x = 0) and fA3 (z = 0) are quarter discs.
# Element names (the paper lists them without saying which is which): straight edges eA0 (x axis),
# eA1 (y axis), eA2 (z axis); curved edges eA3 (fA0/fA1), eA4 (fA0/fA2), eA5 (fA0/fA3); vertices vA0
# at the centre, vA1, vA2, vA3 on the x, y, z axes.
name: sphere octant
faces:
  - name: fA0
    x: 2*cos(u)*sin(v)
    y: 2*sin(u)*sin(v)
    z: 2*cos(v)
    u: [0, pi/2]
    v: [0, pi/2]
  - name: fA1
    x: v*cos(u)
    y: 0
    z: v*sin(u)
    u: [0, pi/2]
    v: [0, 2]
  - name: fA2
    x: 0
    y: v*cos(u)
    z: v*sin(u)
    u: [0, pi/2]
    v: [0, 2]
  - name: fA3
    x: v*cos(u)
    y: v*sin(u)
    z: 0
    u: [0, pi/2]
    v: [0, 2]
edges:
  - {name: eA0, faces: [fA1, fA3]}
  - {name: eA1, faces: [fA2, fA3]}
  - {name: eA2, faces: [fA1, fA2]}
  - {name: eA3, faces: [fA0, fA1]}
  - {name: eA4, faces: [fA0, fA2]}
  - {name: eA5, faces: [fA0, fA3]}
vertices:
  - {name: vA0, at: [0, 0, 0]}
  - {name: vA1, at: [2, 0, 0]}
  - {name: vA2, at: [0, 2, 0]}
  - {name: vA3, at: [0, 0, 2]}
