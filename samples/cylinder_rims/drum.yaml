# A drum: a cylinder of radius 2 and length 4 along x (B's faces fB*).
name: drum
faces:
  - name: fB0          # lateral face
    x: v
    y: 2*cos(u)
    z: 2*sin(u)
    u: [0, 2*pi]
    v: [-2, 2]
  - name: fB1          # disc at x = -2
    x: -2
    y: v*cos(u)
    z: v*sin(u)
    u: [0, 2*pi]
    v: [0, 2]
  - name: fB2          # disc at x = 2
    x: 2
    y: v*cos(u)
    z: v*sin(u)
    u: [0, 2*pi]
    v: [0, 2]
