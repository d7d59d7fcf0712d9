# expect: 7 plant.file: URDF file not found
# URDF error: missing (the message names the URDF file, the element and this spec's line).
name: urdf-missing
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/no-such-robot.urdf
