# The cube of cube_on_slab read from a mesh: cube.stl (ASCII STL, 12 triangles) becomes six planar faces
# (fA0 top, fA1 bottom, fA2 y = -0.5, fA3 y = 0.5, fA4 x = -0.5, fA5 x = 0.5: the order of the first
# triangle of each in the file), twelve straight convex edges and eight convex vertices. Face down it is
# the plane contact fA1-PL-fB0, as for the YAML cube.
name: mesh cube on a slab
A: cube.stl                 # or {mesh: cube.stl, scale: 1}
B:                          # the slab 10 x 10 x 1 of cube_on_slab, inline; its top face fB0 is z = 0
  name: slab
  faces:
    - {name: fB0, x: u, y: v, z: 0, u: [-5, 5], v: [-5, 5]}
    - {name: fB1, x: u, y: v, z: -1, u: [-5, 5], v: [-5, 5]}
    - {name: fB2, x: -5, y: u, z: v, u: [-5, 5], v: [-1, 0]}
    - {name: fB3, x: 5, y: u, z: v, u: [-5, 5], v: [-1, 0]}
    - {name: fB4, x: u, y: -5, z: v, u: [-5, 5], v: [-1, 0]}
    - {name: fB5, x: u, y: 5, z: v, u: [-5, 5], v: [-1, 0]}
seeds:
  - cf: "{(fA1-PL-fB0,1)}"
    pose: [0, 0, 0.5, 0, 0, 0]
