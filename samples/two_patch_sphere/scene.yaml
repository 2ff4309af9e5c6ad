# Hand-checkable: the two-patch unit sphere on the slab of samples/cylinder_on_slab; resting on the
# top face it is one point contact fA0-P-fB0, whichever patch touches.
name: two-patch sphere on a slab
A: sphere.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-P-fB0,1)}"
    pose: [0, 0, 1, 0, 0, 0]
