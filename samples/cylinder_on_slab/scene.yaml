# Hand-checkable: a cylinder (radius 1, length 4) lying on a slab: a line contact fA0-L-fB0.
name: cylinder on a slab
A: cylinder.yaml
B: slab.yaml
seeds:
  - cf: "{(fA0-L-fB0,1)}"
    pose: [0, 0, 1, 0, 0, 0]
