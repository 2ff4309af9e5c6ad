# Hand-checkable: a unit sphere in a concave corner of three planar faces, touching all three.
name: sphere in a corner
A: sphere.yaml
B: corner.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA0-P-fB1,1),(fA0-P-fB2,1)}"
    pose: [1, 1, 1, 0, 0, 0]
