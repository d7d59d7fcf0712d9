# expect: 7 plant.file: far-origin.urdf:3: (MAX_URDF_LENGTH)
# Hostile URDF (issue 29): an inertial origin 10 km away; limit MAX_URDF_LENGTH, checked before Pinocchio sees the file.
name: urdf-far-origin
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/far-origin.urdf
