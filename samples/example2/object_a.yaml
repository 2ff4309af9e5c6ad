# Example 2, object A (App. C, Fig. 19): a quarter of a solid ellipsoid (semi-axes 2, 2, 2.5).
# fA0 is the elliptic face, fA1 (y = 0) and fA2 (x = 0) the planar ones. Edges eA0 (fA0/fA1) and eA2
# (fA0/fA2) are curved, eA1 (fA1/fA2, on the z axis) is straight; vA1 and vA2 are the poles.
name: quarter ellipsoid
faces:
  - name: fA0
    x: 2*cos(u)*sin(v)
    y: 2*sin(u)*sin(v)
    z: 2.5*cos(v)
    u: [0, pi/2]
    v: [0, pi]
  - name: fA1
    x: v*sin(u)
    y: 0
    z: 1.25*v*cos(u)
    u: [0, pi]
    v: [0, 2]
  - name: fA2
    x: 0
    y: v*cos(u)
    z: 1.25*v*sin(u)
    u: [-pi/2, pi/2]
    v: [0, 2]
edges:
  - {name: eA0, faces: [fA0, fA1]}
  - {name: eA1, faces: [fA1, fA2]}
  - {name: eA2, faces: [fA0, fA2]}
vertices:
  - {name: vA1, at: [0, 0, 2.5]}
  - {name: vA2, at: [0, 0, -2.5]}
