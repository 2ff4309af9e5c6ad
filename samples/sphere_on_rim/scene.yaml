# Hand-checkable: the unit sphere of sphere_on_slab/ seated on the mouth of a round hole of radius 0.6
# (block.yaml), its centre 0.8 above the block's top on the hole's axis. It touches the rim eB0 all
# round: one connected region of one element pair, so one PC, {(fA0-P-eB0,1)} (Def. 3.1), though no
# single point of the circle is where the gap is least. Moved off the axis it touches the rim at one
# point; it is too big to reach the hole's wall.
name: sphere on a hole's rim
A: ../sphere_on_slab/sphere.yaml
B: block.yaml
seeds:
  - cf: "{(fA0-P-eB0,1)}"
    pose: [0, 0, 0.8, 0, 0, 0]
