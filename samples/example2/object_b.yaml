# Example 2, object B (App. C, Fig. 19): a cylinder (radius 3) with a concave paraboloid dish on top
# (fB0) and a convex paraboloid bottom (fB2).
# FIXED: App. C gives the cylinder fB1 as z = v, v in [0, 5], but fB2's rim lies at z = -3, so the
# solid would not close (fixtures/example2_object_b_as_printed.yaml keeps the printed version, and
# `catlas inspect` rejects it). The minimal fix extends the cylinder down to the rim: v in [-3, 5].
name: dish on a cylinder
faces:
  - name: fB0
    x: 3*v*cos(u)
    y: 3*v*sin(u)
    z: 3*v^2 + 2
    u: [0, 2*pi]
    v: [0, 1]
  - name: fB1
    x: 3*cos(u)
    y: 3*sin(u)
    z: v
    u: [0, 2*pi]
    v: [-3, 5]
  - name: fB2
    x: 3*v*cos(u)
    y: 3*v*sin(u)
    z: -3*v^2
    u: [0, 2*pi]
    v: [0, 1]
edges:
  - {name: eB0, faces: [fB0, fB1]}
  - {name: eB1, faces: [fB1, fB2]}
