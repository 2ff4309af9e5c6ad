# The dome (dome.yaml) upside down on the slab of cylinder_on_slab/, resting on its curved face's
# pole: {(fA0-P-fB0,1)}. Rocked over, it rests on its rim (eA0-P-fB0), and turned over, on its disc
# (fA1-PL-fB0). Two convex objects touch in one region, so every CF has one PC.
name: dome on a slab
A: dome.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-P-fB0,1)}"
    pose: [0, 0, 1, 3.141592653589793, 0, 0]
