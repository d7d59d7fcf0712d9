# expect: 7 plant.file: the URDF parser (urdfdom, in Pinocchio) reports
# URDF error: no-limit, found by urdfdom inside Pinocchio (its stderr is captured into the message).
name: urdf-no-limit
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/no-limit.urdf
