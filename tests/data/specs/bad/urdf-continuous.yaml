# expect: 7 plant.file: <joint name='spin' type='continuous'>
# URDF error: continuous (the message names the URDF file, the element and this spec's line).
name: urdf-continuous
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/continuous.urdf
