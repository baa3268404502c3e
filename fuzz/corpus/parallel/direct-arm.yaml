robot: parallel
name: arm
sections: {bar: {shape: circle, diameter: 10 mm}}
materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850}}
pose:
  coordinates: [yaw]
  reference: {yaw: 10 deg}
platform: {point: [1, 0, 0]}
legs:
  - from: [0, 0, 0]
    copies: {count: 64, axis: [0, 0, 1]}
    chain:
      - {joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10, reference: 5 deg}
      - {link: beam, to: [1, 0, 0], section: bar, material: steel, beam_theory: euler-bernoulli}
wrench: [0, 1, 0, 0, 0, 0]
