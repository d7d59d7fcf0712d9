# expect: plant.coordinates: 13 coordinates
# Hostile spec (issue 11): limit MAX_COORDINATES.
name: too-many-coordinates
plant:
  kind: lagrangian
  coordinates: [x0, x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11, x12]
  kinetic: "x0_dot**2/2 + x1_dot**2/2 + x2_dot**2/2 + x3_dot**2/2 + x4_dot**2/2 + x5_dot**2/2 + x6_dot**2/2 + x7_dot**2/2 + x8_dot**2/2 + x9_dot**2/2 + x10_dot**2/2 + x11_dot**2/2 + x12_dot**2/2"
