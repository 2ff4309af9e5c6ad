# Hand-checkable: the dished cone standing on the slab of samples/cylinder_on_slab touches it along
# its whole rim and nowhere else: eA0-PL-fB0 (the rim lies in the slab's plane; the dish rises from
# it). Tipped about y by a and lifted by sin a, one point of the rim touches, eA0-P-fB0.
name: dished cone on a slab
A: dished_cone.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(eA0-PL-fB0,1)}"
    pose: [0, 0, 0, 0, 0, 0]
