# Example 2 of Tang & Xiao 2008 (Fig. 19): a quarter ellipsoid in a dish on a cylinder. Seed of
# Fig. 19b: the elliptic face touching the dish at two separate points.
name: Example 2
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA0-P-fB0,2)}"
    # A start for realise: the quarter ellipsoid lying in the dish, its long axis along -x and its
    # curved face down; realise lowers it onto two points of the dish.
    pose: [0, 0, 4.5, -1.759988404, -0.729011066, 1.759988404]
steps:
  angular: pi/24
  parametric: 1/25
