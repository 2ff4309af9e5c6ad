# Hand-checkable: a unit cube on a slab. Face down it is a plane contact fA1-PL-fB0 (fA1 is the
# cube's bottom face); the complete graph on the slab's top face has 26 states (8 vertex, 12 edge and
# 6 face contacts).
name: cube on a slab
A: cube.yaml
B: slab.yaml
seeds:
  - cf: "{(fA1-PL-fB0,1)}"
    pose: [0, 0, 0.5, 0, 0, 0]
