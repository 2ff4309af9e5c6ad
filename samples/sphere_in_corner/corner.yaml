# A concave corner: the cube [-2,2]^3 with the octant [0,2]^3 cut away. fB0 (x = 0), fB1 (y = 0) and
# fB2 (z = 0) are the corner's three planar faces, meeting at the concave vertex at the origin. The
# outer faces at +2 are L-shaped: one face of three coplanar patches each.
name: corner
faces:
  - name: fB0          # corner face x = 0
    x: 0
    y: u
    z: v
    u: [0, 2]
    v: [0, 2]
  - name: fB1          # corner face y = 0
    x: u
    y: 0
    z: v
    u: [0, 2]
    v: [0, 2]
  - name: fB2          # corner face z = 0
    x: u
    y: v
    z: 0
    u: [0, 2]
    v: [0, 2]
  - name: fB3          # L-shaped face x = 2
    patches:
    - x: 2
      y: u
      z: v
      u: [-2, 0]
      v: [-2, 0]
    - x: 2
      y: u
      z: v
      u: [-2, 0]
      v: [0, 2]
    - x: 2
      y: u
      z: v
      u: [0, 2]
      v: [-2, 0]
  - name: fB4          # L-shaped face y = 2
    patches:
    - x: u
      y: 2
      z: v
      u: [-2, 0]
      v: [-2, 0]
    - x: u
      y: 2
      z: v
      u: [-2, 0]
      v: [0, 2]
    - x: u
      y: 2
      z: v
      u: [0, 2]
      v: [-2, 0]
  - name: fB5          # L-shaped face z = 2
    patches:
    - x: u
      y: v
      z: 2
      u: [-2, 0]
      v: [-2, 0]
    - x: u
      y: v
      z: 2
      u: [-2, 0]
      v: [0, 2]
    - x: u
      y: v
      z: 2
      u: [0, 2]
      v: [-2, 0]
  - name: fB6          # x = -2
    x: -2
    y: u
    z: v
    u: [-2, 2]
    v: [-2, 2]
  - name: fB7          # y = -2
    x: u
    y: -2
    z: v
    u: [-2, 2]
    v: [-2, 2]
  - name: fB8          # z = -2
    x: u
    y: v
    z: -2
    u: [-2, 2]
    v: [-2, 2]
