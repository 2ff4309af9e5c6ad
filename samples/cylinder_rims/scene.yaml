# Hand-checkable: the cylinder of cylinder_on_slab/ (radius 1, axis x) beside a drum of radius 2 on the
# same axis direction, end to end: A's rim eA1 (x = 2 in A's frame) meets B's rim eB0 (x = -2) at the one
# point (-2, 2, 0), where the two circles are tangent. By Def. 3.1 that contact is the rims' own,
# {(eA1-P-eB0,1)}, also when A is turned slightly about an axis through that point.
name: cylinder rims
A: ../cylinder_on_slab/cylinder.yaml
B: drum.yaml
seeds:
  - cf: "{(eA1-P-eB0,1)}"
    pose: [-4, 3, 0, 0, 0, 0]
