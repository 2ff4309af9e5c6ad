# Hand-checkable peg in a hole: a peg of radius 1 (peg.yaml) standing on the bottom of a blind hole
# of radius 1.25 (block.yaml), leaning against the hole's wall: its bottom disc on the hole's bottom
# and its lateral face along the wall, {(fA0-L-fB2,1),(fA1-PL-fB3,1)}. The peg's axis is 0.25 from
# the hole's; two DOF: rolling round the wall (about the hole's axis) and turning about its own.
name: peg in a hole
A: peg.yaml
B: block.yaml
seeds:
  - cf: "{(fA0-L-fB2,1),(fA1-PL-fB3,1)}"
    pose: [0.25, 0, 0, 0, 0, 0]
