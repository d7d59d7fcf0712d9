# expect: 12 plant.locked.elbow_joint: 'elbow_joint' is kept in `joints:`
# URDF plant locking a joint it also keeps.
name: urdf-locked-kept
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: ../../../../specs/robots/urdf/ur5_robot.urdf
  joints:
    - shoulder_pan_joint
    - elbow_joint
  locked:
    elbow_joint: 0.3
