# Example 1, object B (App. C, Fig. 18): a dish. fB0 is the concave elliptic paraboloid on top, fB1 a
# spherical band (radius 4, polar angle 7pi/24..pi/2), fB2 the convex paraboloid underneath.
# The paper's constants 3.1734 and 1.56495 are 4 sin(7pi/24) and 4 - 4 cos(7pi/24) to 5 digits; the rim
# of fB0 meets fB1 to within 1.3e-5, inside the join tolerance (1e-5 of the object's size).
name: dish
faces:
  - name: fB0
    x: 3.1734*v*cos(u)
    y: 3.1734*v*sin(u)
    z: 4*v^2 - 1.56495
    u: [0, 2*pi]
    v: [0, 1]
  - name: fB1
    x: 4*cos(u)*sin(v)
    y: 4*sin(u)*sin(v)
    z: 4*cos(v)
    u: [0, 2*pi]
    v: [7/24*pi, 1/2*pi]
  - name: fB2
    x: 4*v*cos(u)
    y: 4*v*sin(u)
    z: 4*v^2 - 4
    u: [0, 2*pi]
    v: [0, 1]
edges:
  - {name: eB0, faces: [fB0, fB1]}
  - {name: eB1, faces: [fB1, fB2]}
