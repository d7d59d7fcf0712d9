# expect: 7 plant.file: bad-mass.urdf:1: <link name='l1'> <mass>: value='abc': 'abc' is not a number
# URDF error: bad-mass, found by the validation before Pinocchio (the URDF line and link).
name: urdf-bad-mass
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/bad-mass.urdf
