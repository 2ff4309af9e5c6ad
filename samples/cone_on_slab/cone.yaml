# A cone of base radius 1 and height 2 (apex at z = 2): lateral face fA0 (ruled), base disc fA1 at
# z = 0 (its normal down), the rim eA0 between them and the apex vA0, a singular vertex.
name: cone
faces:
  - name: fA0
    x: (1-v)*cos(u)
    y: (1-v)*sin(u)
    z: 2*v
    u: [0, 2*pi]
    v: [0, 1]
  - name: fA1
    x: v*cos(u)
    y: -v*sin(u)
    z: 0
    u: [0, 2*pi]
    v: [0, 1]
