# Hand-checkable: the cylinder of cylinder_on_slab/ (radius 1, axis x) lying in a 90-degree V-groove,
# touching both walls along a line: {(fA0-L-fB0,1),(fA0-L-fB1,1)}. Its axis is sqrt(2) above the
# groove's bottom edge eB0, the lines at y = -+sqrt(2)/2, z = sqrt(2)/2. Two DOF: sliding along the
# groove and turning about its own axis.
name: cylinder in a V-groove
A: ../cylinder_on_slab/cylinder.yaml
B: vblock.yaml
seeds:
  - cf: "{(fA0-L-fB0,1),(fA0-L-fB1,1)}"
    pose: [0, 0, 1.4142135623730951, 0, 0, 0]
