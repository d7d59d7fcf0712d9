# expect: 7 plant.file: deep-nesting.urdf:5: (MAX_URDF_DEPTH)
# Hostile URDF (issue 29): 42 levels of nested elements; limit MAX_URDF_DEPTH, checked before Pinocchio sees the file.
name: urdf-deep-nesting
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/deep-nesting.urdf
