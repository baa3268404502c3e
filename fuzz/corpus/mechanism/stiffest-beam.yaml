kind: mechanism
nodes:
  g: [0, 0, 0]
  b: [1e-6, 0, 0]
  c: [1000, 0, 0]
ground: g
output: c
wrench: [1e9, 1e9, 1e9, 1e9, 1e9, 1e9]
elements:
  - {type: beam, from: g, to: b, section: {shape: custom, A: 100, I_radial: 1e4, I_normal: 1e4, J: 1e4, shear_factor: 1}, material: {E: 1e13, nu: -0.99}}
  - {type: beam, from: b, to: c, section: {shape: circle, diameter: 1 um}, material: {E: 1 Pa, nu: 0.49}}
