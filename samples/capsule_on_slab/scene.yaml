# A capsule (capsule.yaml: radius 1, 4 long) lying on the slab of cylinder_on_slab/: the cylinder's
# line contact, {(fA0-L-fB0,1)}, from (-1, 0, 0) to (1, 0, 0) between its two smooth seams. Standing on
# end it touches at the pole of a hemisphere, {(fA2-P-fB0,1)}; a contact exactly on a seam, e.g.
# {(eA0-P-fB0,1)}, is a CF of its own (Def. 2.1 makes the seam an edge).
name: capsule on a slab
A: capsule.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-L-fB0,1)}"
    pose: [0, 0, 1, 0, 1.5707963267948966, 0]
