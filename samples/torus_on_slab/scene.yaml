# Hand-checkable: a torus (tube radius 0.5 round a circle of radius 2) lying flat on the slab of
# cylinder_on_slab/, its centre 0.5 above the slab's top fB0. It touches the slab along the circle of
# radius 2: one connected region of one element pair, so one PC, {(fA0-P-fB0,1)} (Def. 3.1). Sec. 3.1
# allows a plane contact only to planar faces and planar curved edges, so that circle is a point
# contact whose point may be anywhere on it. Tilted, the torus touches the slab at one point.
name: torus on a slab
A: torus.yaml
B: ../cylinder_on_slab/slab.yaml
seeds:
  - cf: "{(fA0-P-fB0,1)}"
    pose: [0, 0, 0.5, 0, 0, 0]
