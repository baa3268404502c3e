# Parameters and expressions (docs/parallel-robot.md, "Parameters and expressions"): every
# operator, function and unit kind once, and a parameter of an earlier one.
robot: parallel
name: expressions
parameters:
  L: 0.5 m
  half: L / 2
  tilt: 30 deg
  k: 2 * 5e3 N m/rad
  d: (12 mm + 8 mm) / 2
  n: 2^3^0 + -1
sections: {bar: {shape: tube, outer_diameter: 2 * d, wall: d / 5}}
materials: {steel: {E: 200 GPa + 10 GPa, nu: 0.3, density: 7850 kg/m^3}}
pose:
  coordinates: [yaw]
  reference: {yaw: "atan2(1 m, 1 m) - 45 deg"}   # quoted: a comma in a flow mapping
platform: {point: [L * cos(tilt), L * sin(tilt), 0]}
legs:
  - name: arm
    from: [0, 0, 0]
    copies: {count: n, axis: [0, 0, 1]}
    chain:
      - {joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: k, reference: asin(0.5)}
      - {link: beam, to: [sqrt(3) * half / 2 * 2, half, 0], section: bar, material: steel}
