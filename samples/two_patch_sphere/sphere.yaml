# A unit sphere made of two patches, the upper and the lower hemisphere, joined smoothly along the
# equator (as Example 3's f_B0 is): one face fA0, no edge. A contact point rolling across the equator
# passes from one patch to the other.
name: two-patch sphere
faces:
  - name: fA0
    patches:
      - name: upper
        x: cos(u)*sin(v)
        y: sin(u)*sin(v)
        z: cos(v)
        u: [0, 2*pi]
        v: [0, pi/2]
      - name: lower
        x: cos(u)*sin(v)
        y: sin(u)*sin(v)
        z: -cos(v)
        u: [0, 2*pi]
        v: [0, pi/2]
