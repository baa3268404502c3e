kind: mechanism
nodes:
  g: [-1000, -1000, -1000]
  b: [1000, 1000, 1000]
ground: g
output: b
wrench: [1e9, 1e9, 1e9, 1e9, 1e9, 1e9]
elements:
  - {type: beam, from: g, to: b, section: {shape: circle, diameter: 1 um}, material: {E: 1 Pa, nu: 0.49}}
