# expect: 10 plant.joints.1: 'elbow' is not a movable joint
# URDF plant keeping a joint the URDF does not have.
name: urdf-unknown-joint
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: ../../../../specs/robots/urdf/ur5_robot.urdf
  joints:
    - shoulder_pan_joint
    - elbow
