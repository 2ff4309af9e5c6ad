# A sphere of radius 1: one face, one patch; its seam (u = 0 = 2pi) and poles are no elements.
name: sphere
faces:
  - name: fA0
    x: cos(u)*sin(v)
    y: sin(u)*sin(v)
    z: cos(v)
    u: [0, 2*pi]
    v: [0, pi]
