# The cone of samples/cone_on_slab (base radius 1, height 2, apex at z = 2) with its base hollowed
# into a conical dish 0.5 deep: lateral face fA0 (ruled), the dish fA1 (ruled, concave, from the rim
# at z = 0 up to its bottom at z = 0.5), the rim eA0 between them. Both faces rise from the rim, so
# standing upright the rim alone lies in the slab's plane: the plane contact of a planar curved edge,
# the paper's Fig. 7b.
name: dished cone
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
    z: 0.5*(1-v)
    u: [0, 2*pi]
    v: [0, 1]
