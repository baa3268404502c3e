kind: mechanism
name: every kind of element
beam_theory: euler-bernoulli
materials:
  alu: aluminium-6061
  soft: {E: 2 GPa, nu: 0.37, density: 1200}
sections:
  rod: {shape: tube, outer_diameter: 20 mm, wall: 2 mm, shear_factor: 2}
  plate: {shape: rectangle, radial: 10 mm, normal: 4 mm}
  odd: {shape: custom, A: 1e-4, I_radial: 1e-9, I_normal: 2e-9, J: 3e-9, shear_factor: 1.2}
nodes:
  g: [0, 0, 0]
  g2: [0, 0, 0]
  a: [0, 0, 0]
  b: [0.2, 0, 0]
  b2: [0.2, 0, 0]
  c: [0.2, 0.2, 0]
  c2: [0.2, 0.2, 0]
  d: [0, 0.2, 0]
  d2: [0, 0.2, 0]
  e: [0, 0.2, 100 mm]
  out: [0.1, 0.1, 0.1]
ground: [g]
output: out
wrench: [1, -2, 3, 0.1, 0, -0.2]
elements:
  - {type: joint, joint: weld, from: g, to: g2}
  - {type: joint, joint: revolute, from: g2, to: a, axis: [0, 0, 2], stiffness: 3 N m/deg}
  - {type: beam, name: first, from: a, to: b, section: rod, material: alu, y: [0, 0, 1], beam_theory: timoshenko}
  - {type: joint, joint: universal, from: b, to: b2, axes: [[1, 0, 0], [0, 1, 0]]}
  - {type: arc, from: b2, to: c, centre: [0.2, 0.1, 0], normal: [0, 0, 1], section: plate, material: soft}
  - {type: joint, joint: prismatic, from: c, to: c2, axis: [1, 1, 0], stiffness: 1e5}
  - {type: beam, from: c2, to: d, section: odd, material: {E: 70 GPa, nu: 0.33}}
  - {type: joint, joint: spherical, from: d, to: d2}
  - {type: arc, from: d2, to: e, centre: [0, 0.2, 50 mm], normal: [1, 0, 0], section: {shape: circle, diameter: 8 mm}, material: steel}
  - {type: rigid, from: e, to: out}
  - {type: beam, from: g, to: d, section: rod, material: alu}
