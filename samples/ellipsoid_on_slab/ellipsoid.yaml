# An ellipsoid with semi-axes 2 (x), 1 (y) and 0.5 (z): one curved convex face of one patch, whose
# seam (u = 0) and poles (v = 0, pi) are no elements.
name: ellipsoid
faces:
  - name: fA0
    x: 2*cos(u)*sin(v)
    y: sin(u)*sin(v)
    z: 0.5*cos(v)
    u: [0, 2*pi]
    v: [0, pi]
