name: "éééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééé"
kind: mechanism
materials:
  steel: {E: 200 GPa, nu: 0.3}
sections:
  bar: {shape: circle, diameter: 10 mm}
nodes:
  g: [0, 0, 0]
  a: [0, 0, 0]
  b: [0.3, 0, 0]
ground: g
output: b
elements:
  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], stiffness: 100}
  - {type: beam, from: a, to: b, section: bar, material: steel}
