# A torus: tube radius 0.5 round a circle of radius 2 in the plane z = 0; one closed face fA0 (convex
# outside, saddle-shaped inside) with no edges or vertices.
name: torus
faces:
  - name: fA0
    x: (2+0.5*cos(v))*cos(u)
    y: (2+0.5*cos(v))*sin(u)
    z: 0.5*sin(v)
    u: [0, 2*pi]
    v: [0, 2*pi]
