# A unit cube centred at the origin: six planar faces, twelve straight convex edges, eight convex vertices.
name: cube
faces:
  - name: fA0          # top (z = 0.5)
    x: u
    y: v
    z: 0.5
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
  - name: fA1          # bottom (z = -0.5)
    x: u
    y: v
    z: -0.5
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
  - name: fA2          # x = -0.5
    x: -0.5
    y: u
    z: v
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
  - name: fA3          # x = 0.5
    x: 0.5
    y: u
    z: v
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
  - name: fA4          # y = -0.5
    x: u
    y: -0.5
    z: v
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
  - name: fA5          # y = 0.5
    x: u
    y: 0.5
    z: v
    u: [-0.5, 0.5]
    v: [-0.5, 0.5]
