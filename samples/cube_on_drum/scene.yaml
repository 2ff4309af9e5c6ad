# The unit cube of cube_on_slab/ lying on the drum of cylinder_rims/ (radius 2, axis x): its bottom
# face fA1 tangent to the drum's lateral face fB0 along the ruling on top, {(fA1-L-fB0,1)}, 4 DOF (the
# ruling's angle, two slides and a turn in the tangent plane). An edge along that ruling,
# {(eA4-L-fB0,1)}, has 3: a line of a cylinder is one of its rulings (1 parameter), not any line of
# a plane (2), so the edge can only slide along it, turn about it and go round the drum.
name: cube on a drum
A: ../cube_on_slab/cube.yaml
B: ../cylinder_rims/drum.yaml
seeds:
  - cf: "{(fA1-L-fB0,1)}"
    pose: [0, 0, 2.5, 0, 0, 0]
