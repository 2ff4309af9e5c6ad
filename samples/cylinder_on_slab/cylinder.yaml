# A cylinder of radius 1 and length 4 along x: the ruled lateral face fA0 and two discs, two circular edges.
name: cylinder
faces:
  - name: fA0          # lateral face
    x: v
    y: cos(u)
    z: sin(u)
    u: [0, 2*pi]
    v: [-2, 2]
  - name: fA1          # disc at x = -2
    x: -2
    y: v*cos(u)
    z: v*sin(u)
    u: [0, 2*pi]
    v: [0, 1]
  - name: fA2          # disc at x = 2
    x: 2
    y: v*cos(u)
    z: v*sin(u)
    u: [0, 2*pi]
    v: [0, 1]
