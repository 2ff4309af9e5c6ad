# Hand-checkable: a unit sphere on a slab. Resting on the top face it is one point contact fA0-P-fB0.
name: sphere on a slab
A: sphere.yaml
B: slab.yaml
seeds:
  - cf: "{(fA0-P-fB0,1)}"
    pose: [0, 0, 1, 0, 0, 0]
