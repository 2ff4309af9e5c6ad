# The ellipsoid (ellipsoid.yaml) lying flat on the slab of cylinder_on_slab/, on its lower pole:
# {(fA0-P-fB0,1)}. Two convex solids touch in one region, so every CF has one PC: one for each of the
# slab's 6 faces, 12 edges and 8 corners.
name: ellipsoid on a slab
A: ellipsoid.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-P-fB0,1)}"
    pose: [0, 0, 0.5, 0, 0, 0]
