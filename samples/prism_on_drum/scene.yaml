# The triangular prism of prism_in_corner/ (planar faces, straight edges) on the drum of
# cylinder_rims/ (a cylinder of radius 2 along x with two flat discs), lying along the drum's top
# ruling on its side face fA1: {(fA1-L-fB0,1)}. Made for the thirtieth session's probes of unseen
# scenes: the prism's edges in a disc's plane over its rim by less than 1e-3 L read as two PCs of
# one region (Analyse.APrismsEdgeOverTheDrumsRimByAHairIsOneLine).
name: prism on a drum
A: ../prism_in_corner/prism.yaml
B: ../cylinder_rims/drum.yaml
seeds:
  - cf: "{(fA1-L-fB0,1)}"
