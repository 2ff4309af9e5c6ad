# A half cylinder (D-profile bar): radius 1, length 3 along x, the curved half z >= 0 (fA0, ruled),
# the flat side z = 0 (fA1), half-disc ends fA2 (x = -1.5) and fA3 (x = 1.5).
name: half cylinder
faces:
  - name: fA0
    x: v
    y: sin(u)
    z: cos(u)
    u: [-pi/2, pi/2]
    v: [-1.5, 1.5]
  - name: fA1
    x: v
    y: u
    z: 0
    u: [-1, 1]
    v: [-1.5, 1.5]
  - name: fA2
    x: -1.5
    y: v*sin(u)
    z: v*cos(u)
    u: [-pi/2, pi/2]
    v: [0, 1]
  - name: fA3
    x: 1.5
    y: -v*sin(u)
    z: v*cos(u)
    u: [-pi/2, pi/2]
    v: [0, 1]
