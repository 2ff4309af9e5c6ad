# Hand-checkable: the unit sphere of sphere_on_slab/ in the blind hole of peg_in_hole/ (radius 1.25,
# depth 2), resting on the hole's bottom against its wall: {(fA0-P-fB2,1),(fA0-P-fB3,1)}, 4 DOF.
# A sphere touches every face and edge of the block in one point, except the hole's bottom rim eB3
# (convex in its valley: App. A allows it no PC with a face), and never two of them at once outside
# the hole: the complete graph is the seed and the 8 single contacts.
name: sphere in a hole
A: ../sphere_on_slab/sphere.yaml
B: ../peg_in_hole/block.yaml
seeds:
  - cf: "{(fA0-P-fB2,1),(fA0-P-fB3,1)}"
    pose: [0.25, 0, -1, 0, 0, 0]
