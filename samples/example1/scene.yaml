# Example 1 of Tang & Xiao 2008 (Fig. 18): a lens in a dish. Seed of Fig. 18b: the lens tilted in the
# dish, touching it with both caps.
name: Example 1
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA0-P-fB0,1),(fA1-P-fB0,1)}"
    # The lens stood almost on edge in the dish, its two caps touching opposite sides (found by
    # `catlas realise`; realise starts from here and lands on the exact pose).
    pose: [-0.0104768, 0.0755857, 0.20952, 0.0808505, 1.58555, -0.010154]
steps:
  angular: pi/24
  parametric: 1/25
