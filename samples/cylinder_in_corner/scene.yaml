# Hand-checkable: the cylinder of cylinder_on_slab/ (radius 1, length 4, axis x in its own frame) in
# the concave corner of sphere_in_corner/ (faces x = 0, y = 0, z = 0; the free octant [0, 2]^3),
# standing on its end disc fA1 on the floor fB2 with its side against both walls:
# {(fA0-L-fB0,1),(fA0-L-fB1,1),(fA1-PL-fB2,1)} (1 DOF: spinning about its own axis).
# Kept for the tests of a line that goes on past its face's end along the face's own rim: lying on
# the corner's top z = 2 along y, its lowest ruling just past the notch's rim eB2 (x = 0, z = 2).
name: cylinder in a corner
A: ../cylinder_on_slab/cylinder.yaml
B: ../sphere_in_corner/corner.yaml
seeds:
  - cf: "{(fA0-L-fB0,1),(fA0-L-fB1,1),(fA1-PL-fB2,1)}"
    pose: [1, 1, 2, 0, -1.5707963267948966, 0]
