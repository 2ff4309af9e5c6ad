# Hand-checkable: the cone of cone_on_slab/ (base radius 1, height 2, apex vA0) in the concave corner of
# sphere_in_corner/ (faces x = 0, y = 0, z = 0; the free octant [0, 2]^3), standing on its base on the
# floor fB2, clear of the walls (its base overhangs the floor's outer edges at x = 2 and y = 2).
# Kept for the tests that a vertex touches once: the apex pressed into a crease (eB0, between the
# wall x = 0 and the floor) reads the crease's PC, never one PC per face.
name: cone in a corner
A: ../cone_on_slab/cone.yaml
B: ../sphere_in_corner/corner.yaml
seeds:
  - cf: "{(fA1-PL-fB2,1)}"
    pose: [1.2, 1.2, 0, 0, 0, 0]
