# expect: task.duration: 100000 s is longer than
# Hostile/wrong spec (issue 11): duration: 1e5; limit MAX_DURATION.
name: task-duration-1e5
title: Pendulum (task-duration-1e5)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
controllers:
  pd: {kind: pd, Kp: [9], Kv: [1.5]}
task:
  initial: {th: 0}
  target: {th: 1}
  duration: 1e5
