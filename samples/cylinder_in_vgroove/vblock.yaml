# A block 8 x 8 x 4 (x in [-4,4], y in [-4,4], z in [-2,2]) with a 90-degree V-groove along x: the
# groove's walls fB0 (y = -z) and fB1 (y = z) meet in the concave edge along the x axis.
name: vblock
faces:
  - name: fB0          # groove wall y = -z, z in [0,2]
    x: u
    y: -v
    z: v
    u: [-4, 4]
    v: [0, 2]
  - name: fB1          # groove wall y = z
    x: u
    y: v
    z: v
    u: [-4, 4]
    v: [0, 2]
  - name: fB2          # top z = 2, y in [2,4]
    x: u
    y: v
    z: 2
    u: [-4, 4]
    v: [2, 4]
  - name: fB3          # top z = 2, y in [-4,-2]
    x: u
    y: v
    z: 2
    u: [-4, 4]
    v: [-4, -2]
  - name: fB4          # y = 4
    x: u
    y: 4
    z: v
    u: [-4, 4]
    v: [-2, 2]
  - name: fB5          # y = -4
    x: u
    y: -4
    z: v
    u: [-4, 4]
    v: [-2, 2]
  - name: fB6          # bottom z = -2
    x: u
    y: v
    z: -2
    u: [-4, 4]
    v: [-4, 4]
  - name: fB7          # end x = -4: the rectangle minus the V, four bilinear quads
    patches:
    - x: -4
      y: -4 + 4*u
      z: -2 + 2*v
      u: [0, 1]
      v: [0, 1]
    - x: -4
      y: 4*u
      z: -2 + 2*v
      u: [0, 1]
      v: [0, 1]
    - x: -4
      y: (1-v)*(-4 + 4*u) + v*(-4 + 2*u)
      z: 2*v
      u: [0, 1]
      v: [0, 1]
    - x: -4
      y: (1-v)*(4*u) + v*(2 + 2*u)
      z: 2*v
      u: [0, 1]
      v: [0, 1]
  - name: fB8          # end x = 4
    patches:
    - x: 4
      y: -4 + 4*u
      z: -2 + 2*v
      u: [0, 1]
      v: [0, 1]
    - x: 4
      y: 4*u
      z: -2 + 2*v
      u: [0, 1]
      v: [0, 1]
    - x: 4
      y: (1-v)*(-4 + 4*u) + v*(-4 + 2*u)
      z: 2*v
      u: [0, 1]
      v: [0, 1]
    - x: 4
      y: (1-v)*(4*u) + v*(2 + 2*u)
      z: 2*v
      u: [0, 1]
      v: [0, 1]
