kind: mechanism
nodes:
  g: [0, 0, 0]
  b: [2e-6, 0, 0]
ground: g
output: b
wrench: [1e9, 0, 0, 0, 0, 1e9]
elements:
  - {type: arc, from: g, to: b, centre: [1e-6, 0, 0], normal: [0, 0, 1], section: {shape: rectangle, radial: 1 um, normal: 1 um}, material: steel}
