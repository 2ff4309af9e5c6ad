# Example 1 of Tang & Xiao 2008 (Fig. 18): a lens in a dish. Seed of Fig. 18b: the lens tilted in the
# dish, touching it with both caps.
name: Example 1
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA1-P-fB0,1)}"
    # A start for realise: the lens stood almost on edge in the dish.
    pose: [0, 0, 0.2, 0, 1.5, 0]
steps:
  angular: pi/24
  parametric: 1/25
