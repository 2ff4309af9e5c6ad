# Hand-checkable: the unit cube of cube_on_slab/ in the concave corner of sphere_in_corner/, seated
# with three faces flush against the corner's three faces (0 DOF). Unlike the sphere, the cube has
# faces and edges parallel to B's, so a pose found by turning it a quarter at a time lays extra faces
# flush: realise without a start has to turn it in between (Realise.* tests).
name: cube in a corner
A: ../cube_on_slab/cube.yaml
B: ../sphere_in_corner/corner.yaml
seeds:
  - cf: "{(fA1-PL-fB2,1),(fA2-PL-fB0,1),(fA4-PL-fB1,1)}"
    pose: [0.5, 0.5, 0.5, 0, 0, 0]
