# The cylinder of samples/cylinder_on_slab (radius 1, length 4 along x) with its lateral face made of
# two half-cylinder patches (u in [0, pi] and [pi, 2 pi]): each rim is then a closed edge of two
# pieces, and a contact point rolling round a rim passes from one piece to the other.
name: two-patch cylinder
faces:
  - name: fA0          # lateral face, two patches joined smoothly along y = -1 and y = 1
    patches:
      - name: upper half
        x: v
        y: cos(u)
        z: sin(u)
        u: [0, pi]
        v: [-2, 2]
      - name: lower half
        x: v
        y: cos(u)
        z: sin(u)
        u: [pi, 2*pi]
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
