# A triangular prism (a wedge): length 3 along x, its cross-section the triangle (y, z) = (-1, 0),
# (1, 0), (0, 1.2): a flat bottom fA0, two sloping sides fA1, fA2 meeting in the ridge at z = 1.2,
# triangular ends fA3 (x = -1.5) and fA4 (x = 1.5).
name: prism
faces:
  - name: fA0
    x: v
    y: u
    z: 0
    u: [-1, 1]
    v: [-1.5, 1.5]
  - name: fA1
    x: v
    y: 1 - u
    z: 1.2*u
    u: [0, 1]
    v: [-1.5, 1.5]
  - name: fA2
    x: v
    y: -u
    z: 1.2*(1 - u)
    u: [0, 1]
    v: [-1.5, 1.5]
  - name: fA3
    x: -1.5
    y: v*(2*u - 1)
    z: 1.2*(1 - v)
    u: [0, 1]
    v: [0, 1]
  - name: fA4
    x: 1.5
    y: v*(1 - 2*u)
    z: 1.2*(1 - v)
    u: [0, 1]
    v: [0, 1]
