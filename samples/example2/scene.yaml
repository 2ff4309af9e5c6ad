# Example 2 of Tang & Xiao 2008 (Fig. 19): a quarter ellipsoid in a dish on a cylinder. Seed of
# Fig. 19b: the elliptic face touching the dish at two separate points.
name: Example 2
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA0-P-fB0,2)}"
steps:
  angular: pi/24
  parametric: 1/25
