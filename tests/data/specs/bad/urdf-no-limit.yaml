# expect: 7 plant.file: no-limit.urdf:2: <joint name='j1' type='revolute'>: a revolute joint needs <limit
# URDF error: no-limit, found before Pinocchio (urdfdom would refuse it without a line).
name: urdf-no-limit
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: urdf/no-limit.urdf
