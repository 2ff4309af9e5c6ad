# Hand-checkable: the unit sphere of sphere_on_slab/ in the 90-degree V-groove of
# cylinder_in_vgroove/, touching both walls: {(fA0-P-fB0,1),(fA0-P-fB1,1)}, its centre sqrt(2) above
# the groove's bottom edge eB0, 4 DOF (along the groove, and turning freely). A sphere first touches
# one wall; sampling first contacts almost never sees both at once, so --auto-seeds must settle the
# sphere into the groove to find this seed (tests/core/test_settle.cpp).
name: sphere in a V-groove
A: ../sphere_on_slab/sphere.yaml
B: ../cylinder_in_vgroove/vblock.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA0-P-fB1,1)}"
    pose: [0, 0, 1.4142135623730951, 0, 0, 0]
