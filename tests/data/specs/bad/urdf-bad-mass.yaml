# expect: 7 plant.file: the URDF parser (urdfdom, in Pinocchio) reports
# URDF error: bad-mass, found by urdfdom inside Pinocchio (its stderr is captured into the message).
name: urdf-bad-mass
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/bad-mass.urdf
