# expect: controllers.pd.sample_time: 1e-12 s is shorter than
# Hostile/wrong spec (issue 11): sample_time: 1e-12; limit MIN_SAMPLE_TIME.
name: sample-time-1e-12
title: Pendulum (sample-time-1e-12)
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
  pd: {kind: pd, Kp: [9], Kv: [1.5], sample_time: 1e-12}
task:
  initial: {th: 0}
  target: {th: 1}
  duration: 10
