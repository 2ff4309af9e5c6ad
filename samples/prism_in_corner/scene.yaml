# A triangular prism (a wedge: length 3 along x, its cross-section the triangle (y, z) = (-1, 0),
# (1, 0), (0, 1.2); planar faces and straight edges only) standing on its flat bottom fA0 on the
# floor fB2 of the corner of sphere_in_corner/ (the scene file names the corner's file there),
# clear of the walls: {(fA0-PL-fB2,1)}. Made for the twenty-ninth session's probes of unseen
# geometry: lying across the corner's top, its bottom edge eA1 from the block's corner vB11 over the
# notch's mouth read as four points where it lies on the top in two stretches, {(eA1-L-fB5,2)}
# (Analyse.AnEdgeLyingAcrossAHoleInAFaceTouchesItOnEachSide).
name: prism in a corner
A: prism.yaml
B: ../sphere_in_corner/corner.yaml
seeds:
  - cf: "{(fA0-PL-fB2,1)}"
    pose: [1.6, 1.2, 0, 0, 0, 0]
