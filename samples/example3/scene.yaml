# Example 3 of Tang & Xiao 2008 (Fig. 20): a sphere octant in the notch of a notched sphere.
# Fig. 20b labels the seed {(fA1-PL-fB1,1),(fA2-PL-fB2,1),(fA3-PL-fB3,1)}. With App. C's
# parametrisations A's octant is x,y,z >= 0 and B's notch is x >= 0, y <= 0, z >= 0; mapping fA1 (y = 0)
# onto fB1 (y = 0) and fA2 (x = 0) onto fB2 (x = 0) at once needs the reflection y -> -y, which no
# rigid motion is. The proper rotation by -90 degrees about z maps A's octant onto the notch with
# fA1 on fB2, fA2 on fB1 and fA3 on fB3: that is the seed recorded here (samples/README.md).
name: Example 3
A: object_a.yaml
B: object_b.yaml
seeds:
  - cf: "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}"
    pose: [0, 0, 0, 0, 0, -pi/2]
steps:
  angular: pi/24
  parametric: 1/25
