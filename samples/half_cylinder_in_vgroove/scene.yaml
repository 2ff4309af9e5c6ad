# A half cylinder (a D-profile bar: radius 1, length 3 along x; ruled curved half fA0, flat side fA1,
# half-disc ends fA2, fA3; straight edges eA1, eA3 along the bar, eA4, eA5 across its ends) lying on
# its curved side in the 90-degree V-groove of cylinder_in_vgroove/, touching both walls along a
# ruling each: {(fA0-L-fB0,1),(fA0-L-fB1,1)}, its axis sqrt(2) above the groove's bottom edge.
# Found by generate --auto-seeds on this scene (twenty-ninth session): the flat side lying on the
# block's top past its corner, tilted a hair about the top's edge eB10, read three lines,
# {(eA3-L-fB3,1),(eA5-L-fB3,1),(fA1-L-eB10,1)}; tilted past a line, a planar face touches along it
# alone (Analyse.APlanarFaceTiltedPastALineOfContactTouchesAlongThatLineAlone).
name: half cylinder in a V-groove
A: half_cylinder.yaml
B: ../cylinder_in_vgroove/vblock.yaml
seeds:
  - cf: "{(fA0-L-fB0,1),(fA0-L-fB1,1)}"
    pose: [0, 0, 1.4142135623730951, 3.141592653589793, 0, 0]
