# Hand-checkable: the ellipsoid of ellipsoid_on_slab/ (semi-axes 2, 1, 0.5 along x, y, z) lying in
# the 90-degree V-groove of cylinder_in_vgroove/, touching both walls: {(fA0-P-fB0,1),(fA0-P-fB1,1)}
# at (0, -+0.894427, 0.894427). A wall's normal n = (0, -+1, 1)/sqrt(2) meets the ellipsoid's
# support |diag(2, 1, 0.5) n| = sqrt(1.25/2) from its centre, which is therefore sqrt(1.25) above the
# groove's bottom edge eB0. Four DOF: along the groove, and turning with both contacts kept. A flat
# convex solid on a non-convex block: resting on the block's top near an edge, it passes within eps
# of the edge as well (Analyse.APointContactNearItsFacesEdgeIsOneRegion).
name: ellipsoid in a V-groove
A: ../ellipsoid_on_slab/ellipsoid.yaml
B: ../cylinder_in_vgroove/vblock.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA0-P-fB1,1)}"
    pose: [0, 0, 1.118033988749895, 0, 0, 0]
