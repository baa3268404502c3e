design: wrist-rehab.yaml
workspace: {grid: "y:-30:30:5,x:-20:20:3"}
mode: any
variables:
  angles.alpha1: [40, 80]
  proximal.section.radial: [6 mm, 20 mm]
choices:
  actuation: [base, middle]
objectives:
  - {maximize: effective-rot-stiffness, over: q10}
  - {minimize: mass}
constraints:
  - {index: clearance, over: min, min: 1 mm}
  - {index: deflection, over: max, max: 5 mm}
wrench: [0, 0, -20, 0, 0, 0]
point: tool
sweep: {method: lhs, samples: 5, seed: 3}
