# expect: controllers.pd.sample_time: the task's 1000 s are
# Hostile/wrong spec (issue 11): 1000 s at 10 us = 1e8 samples; limit MAX_SAMPLES.
name: too-many-samples
title: Pendulum (too-many-samples)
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
  pd: {kind: pd, Kp: [9], Kv: [1.5], sample_time: 1e-5}
task:
  initial: {th: 0}
  target: {th: 1}
  duration: 1000
