# expect: 7 plant.file: <joint name='joint-1'>: a movable joint's name is a coordinate
# A movable joint named like `joint-1` would become a coordinate, a state and part of check ids.
name: urdf-joint-name
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/dash-joint.urdf
