# expect: 7 plant.file: bad-xml.urdf:6
# URDF error: bad-xml (the message names the URDF file, the element and this spec's line).
name: urdf-bad-xml
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/bad-xml.urdf
