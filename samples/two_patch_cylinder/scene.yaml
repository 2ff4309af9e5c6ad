# Hand-checkable: the two-patch cylinder lying on the slab of samples/cylinder_on_slab: a line
# contact fA0-L-fB0, as for the one-patch cylinder.
name: two-patch cylinder on a slab
A: cylinder.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-L-fB0,1)}"
    pose: [0, 0, 1, 0, 0, 0]
