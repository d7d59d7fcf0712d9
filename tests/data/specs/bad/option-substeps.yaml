# expect: verify.simulate.options.substeps: 
# Hostile/wrong spec (issue 11): options: {substeps: 1e6}; limit MAX_SUBSTEPS.
name: option-substeps
title: Pendulum (option-substeps)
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
  duration: 10
verify:
  simulate:
    options: {substeps: 1000000}
