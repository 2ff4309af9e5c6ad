# Example 1 of Tang & Xiao 2008 (Fig. 18): a lens in a dish. Seed of Fig. 18b: the lens tilted in the
# dish, touching it with both caps.
name: Example 1
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA1-P-fB0,1)}"
steps:
  angular: pi/24
  parametric: 1/25
