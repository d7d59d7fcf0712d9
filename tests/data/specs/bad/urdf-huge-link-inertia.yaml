# expect: 7 plant.file: huge-link-inertia.urdf:3: (MAX_LINK_INERTIA)
# Hostile URDF (issue 29): principal moments of 1e9 kg m²; limit MAX_LINK_INERTIA, checked before Pinocchio sees the file.
name: urdf-huge-link-inertia
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/huge-link-inertia.urdf
