# expect: 7 plant.file: huge-link-mass.urdf:3: (MAX_LINK_MASS)
# Hostile URDF (issue 29): a link mass of 2e6 kg; limit MAX_LINK_MASS, checked before Pinocchio sees the file.
name: urdf-huge-link-mass
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/huge-link-mass.urdf
