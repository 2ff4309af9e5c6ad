# Hand-checkable: a cone (base radius 1, height 2) standing on its base disc on the slab of
# samples/cylinder_on_slab: a plane contact fA1-PL-fB0. Tipped about y by a, lifted by sin a, it
# touches the slab at one point of its rim, eA0-P-fB0.
name: cone on a slab
A: cone.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA1-PL-fB0,1)}"
    pose: [0, 0, 0, 0, 0, 0]
