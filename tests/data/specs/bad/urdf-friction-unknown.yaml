# expect: 9 plant.friction.elbow: 'elbow' is not a coordinate
# URDF plant with a friction override on a joint that is not a coordinate.
name: urdf-friction-unknown
source: "ctrlcheck test data"
plant:
  kind: urdf
  file: ../../../../specs/robots/urdf/ur5_robot.urdf
  friction:
    elbow: {viscous: 0.1}
