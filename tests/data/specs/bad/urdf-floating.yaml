# expect: 7 plant.file: <joint name='free' type='floating'>
# URDF error: floating (the message names the URDF file, the element and this spec's line).
name: urdf-floating
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/floating.urdf
