# A slab 10 x 10 x 1 with its top face fB0 at z = 0: six planar faces.
name: slab
faces:
  - name: fB0          # top (z = 0)
    x: u
    y: v
    z: 0
    u: [-5, 5]
    v: [-5, 5]
  - name: fB1          # bottom (z = -1)
    x: u
    y: v
    z: -1
    u: [-5, 5]
    v: [-5, 5]
  - name: fB2          # x = -5
    x: -5
    y: u
    z: v
    u: [-5, 5]
    v: [-1, 0]
  - name: fB3          # x = 5
    x: 5
    y: u
    z: v
    u: [-5, 5]
    v: [-1, 0]
  - name: fB4          # y = -5
    x: u
    y: -5
    z: v
    u: [-5, 5]
    v: [-1, 0]
  - name: fB5          # y = 5
    x: u
    y: 5
    z: v
    u: [-5, 5]
    v: [-1, 0]
