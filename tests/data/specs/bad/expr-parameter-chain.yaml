# expect: parameters.p10: would expand to more than
# Hostile spec (issue 11): each derived parameter uses the previous one three times, so p39
# is a tree of 3^39 nodes (a small DAG); limit MAX_EXPANDED_TERMS stops it at p10.
name: expr-parameter-chain
parameters:
  m: 1.0
  l: 0.5
  p0: m
  p1: p0 + p0*l*sin(p0)
  p2: p1 + p1*l*sin(p1)
  p3: p2 + p2*l*sin(p2)
  p4: p3 + p3*l*sin(p3)
  p5: p4 + p4*l*sin(p4)
  p6: p5 + p5*l*sin(p5)
  p7: p6 + p6*l*sin(p6)
  p8: p7 + p7*l*sin(p7)
  p9: p8 + p8*l*sin(p8)
  p10: p9 + p9*l*sin(p9)
  p11: p10 + p10*l*sin(p10)
  p12: p11 + p11*l*sin(p11)
  p13: p12 + p12*l*sin(p12)
  p14: p13 + p13*l*sin(p13)
  p15: p14 + p14*l*sin(p14)
  p16: p15 + p15*l*sin(p15)
  p17: p16 + p16*l*sin(p16)
  p18: p17 + p17*l*sin(p17)
  p19: p18 + p18*l*sin(p18)
  p20: p19 + p19*l*sin(p19)
  p21: p20 + p20*l*sin(p20)
  p22: p21 + p21*l*sin(p21)
  p23: p22 + p22*l*sin(p22)
  p24: p23 + p23*l*sin(p23)
  p25: p24 + p24*l*sin(p24)
  p26: p25 + p25*l*sin(p25)
  p27: p26 + p26*l*sin(p26)
  p28: p27 + p27*l*sin(p27)
  p29: p28 + p28*l*sin(p28)
  p30: p29 + p29*l*sin(p29)
  p31: p30 + p30*l*sin(p30)
  p32: p31 + p31*l*sin(p31)
  p33: p32 + p32*l*sin(p32)
  p34: p33 + p33*l*sin(p33)
  p35: p34 + p34*l*sin(p34)
  p36: p35 + p35*l*sin(p35)
  p37: p36 + p36*l*sin(p36)
  p38: p37 + p37*l*sin(p37)
  p39: p38 + p38*l*sin(p38)
plant: {kind: linear, states: [x], inputs: [u], A: [[0]], B: [[p39]]}
