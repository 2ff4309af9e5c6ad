# Example 1, object A (Tang & Xiao 2008, App. C, Fig. 18): a lens of two elliptic paraboloid caps
# meeting at the circular edge eA0 (radius 1.5, z = 0).
name: lens
faces:
  - name: fA0          # upper cap
    x: 1.5*v*cos(u)
    y: 1.5*v*sin(u)
    z: 2 - 2*v^2
    u: [0, 2*pi]
    v: [0, 1]
  - name: fA1          # lower cap
    x: 1.5*v*cos(u)
    y: 1.5*v*sin(u)
    z: 2*v^2 - 2
    u: [0, 2*pi]
    v: [0, 1]
edges:
  - {name: eA0, faces: [fA0, fA1]}
