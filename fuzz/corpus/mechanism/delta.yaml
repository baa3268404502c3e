# A Delta robot (three arms, each driving a parallelogram of two rods) at one pose.
# Base radius 0.2 m, platform radius 0.05 m, arms 0.25 m at 30 deg below the base plane, rods
# 0.5 m, parallelogram width 0.06 m. Each rod has a universal joint at the arm (axes: the
# parallelogram axis and the normal of the rod's plane with it) and a ball at the platform, so it
# cannot spin about itself; the platform is a rigid star from its centre P.
kind: mechanism
name: Delta robot (parallelograms)
beam_theory: timoshenko
materials:
  aluminium: {E: 70 GPa, nu: 0.33, density: 2700}
  carbon: {E: 120 GPa, nu: 0.3, density: 1550}
sections:
  arm: {shape: tube, outer_diameter: 30 mm, wall: 2 mm}
  rod: {shape: tube, outer_diameter: 10 mm, wall: 1 mm}
nodes:
  P: [0.0, 0.0, -0.4651074752429988]
  base 1: [0.0, 0.2, 0.0]
  shoulder 1: [0.0, 0.2, 0.0]
  elbow 1: [0.0, 0.41650635094610966, -0.12499999999999999]
  hand 1a: [-0.029999999999999975, 0.41650635094610966, -0.12499999999999999]
  rod 1a top: [-0.029999999999999975, 0.41650635094610966, -0.12499999999999999]
  rod 1a bottom: [-0.029999999999999995, 0.05, -0.4651074752429988]
  foot 1a: [-0.029999999999999995, 0.05, -0.4651074752429988]
  hand 1b: [0.030000000000000023, 0.41650635094610966, -0.12499999999999999]
  rod 1b top: [0.030000000000000023, 0.41650635094610966, -0.12499999999999999]
  rod 1b bottom: [0.030000000000000002, 0.05, -0.4651074752429988]
  foot 1b: [0.030000000000000002, 0.05, -0.4651074752429988]
  base 2: [-0.17320508075688773, -0.10000000000000003, 0.0]
  shoulder 2: [-0.17320508075688773, -0.10000000000000003, 0.0]
  elbow 2: [-0.36070508075688773, -0.20825317547305489, -0.12499999999999999]
  hand 2a: [-0.3457050807568877, -0.23423393758658803, -0.12499999999999999]
  rod 2a top: [-0.3457050807568877, -0.23423393758658803, -0.12499999999999999]
  rod 2a bottom: [-0.02830127018922193, -0.05098076211353317, -0.4651074752429988]
  foot 2a: [-0.02830127018922193, -0.05098076211353317, -0.4651074752429988]
  hand 2b: [-0.37570508075688774, -0.18227241335952174, -0.12499999999999999]
  rod 2b top: [-0.37570508075688774, -0.18227241335952174, -0.12499999999999999]
  rod 2b bottom: [-0.05830127018922193, 0.0009807621135331478, -0.4651074752429988]
  foot 2b: [-0.05830127018922193, 0.0009807621135331478, -0.4651074752429988]
  base 3: [0.17320508075688767, -0.10000000000000009, 0.0]
  shoulder 3: [0.17320508075688767, -0.10000000000000009, 0.0]
  elbow 3: [0.3607050807568876, -0.20825317547305502, -0.12499999999999999]
  hand 3a: [0.37570508075688763, -0.18227241335952188, -0.12499999999999999]
  rod 3a top: [0.37570508075688763, -0.18227241335952188, -0.12499999999999999]
  rod 3a bottom: [0.05830127018922193, 0.000980762113533127, -0.4651074752429988]
  foot 3a: [0.05830127018922193, 0.000980762113533127, -0.4651074752429988]
  hand 3b: [0.3457050807568876, -0.23423393758658817, -0.12499999999999999]
  rod 3b top: [0.3457050807568876, -0.23423393758658817, -0.12499999999999999]
  rod 3b bottom: [0.028301270189221905, -0.05098076211353317, -0.4651074752429988]
  foot 3b: [0.028301270189221905, -0.05098076211353317, -0.4651074752429988]
ground: [base 1, base 2, base 3]
output: P
# A 10 N push sideways and 20 N down at P (deflection's default load).
wrench: [10, 0, -20, 0, 0, 0]
elements:
  - {type: joint, name: motor 1, joint: revolute, from: base 1, to: shoulder 1, axis: [-1.0, 0.0, 0.0], stiffness: 2e4 N m/rad}
  - {type: beam, name: arm 1, from: shoulder 1, to: elbow 1, section: arm, material: aluminium, y: [-1.0, 0.0, 0.0]}
  - {type: rigid, name: elbow bar 1a, from: elbow 1, to: hand 1a}
  - {type: joint, name: upper joint 1a, joint: universal, from: hand 1a, to: rod 1a top, axes: [[-1.0, 0.0, 0.0], [0.0, 0.6802149504859977, -0.7330127018922195]]}
  - {type: beam, name: rod 1a, from: rod 1a top, to: rod 1a bottom, section: rod, material: carbon}
  - {type: joint, name: ball 1a, joint: spherical, from: rod 1a bottom, to: foot 1a}
  - {type: rigid, name: platform 1a, from: P, to: foot 1a}
  - {type: rigid, name: elbow bar 1b, from: elbow 1, to: hand 1b}
  - {type: joint, name: upper joint 1b, joint: universal, from: hand 1b, to: rod 1b top, axes: [[-1.0, 0.0, 0.0], [0.0, 0.6802149504859977, -0.7330127018922195]]}
  - {type: beam, name: rod 1b, from: rod 1b top, to: rod 1b bottom, section: rod, material: carbon}
  - {type: joint, name: ball 1b, joint: spherical, from: rod 1b bottom, to: foot 1b}
  - {type: rigid, name: platform 1b, from: P, to: foot 1b}
  - {type: joint, name: motor 2, joint: revolute, from: base 2, to: shoulder 2, axis: [0.5000000000000001, -0.8660254037844386, 0.0], stiffness: 2e4 N m/rad}
  - {type: beam, name: arm 2, from: shoulder 2, to: elbow 2, section: arm, material: aluminium, y: [0.5000000000000001, -0.8660254037844386, 0.0]}
  - {type: rigid, name: elbow bar 2a, from: elbow 2, to: hand 2a}
  - {type: joint, name: upper joint 2a, joint: universal, from: hand 2a, to: rod 2a top, axes: [[0.5000000000000001, -0.8660254037844386, 0.0], [-0.5890834271548481, -0.3401074752429989, -0.7330127018922195]]}
  - {type: beam, name: rod 2a, from: rod 2a top, to: rod 2a bottom, section: rod, material: carbon}
  - {type: joint, name: ball 2a, joint: spherical, from: rod 2a bottom, to: foot 2a}
  - {type: rigid, name: platform 2a, from: P, to: foot 2a}
  - {type: rigid, name: elbow bar 2b, from: elbow 2, to: hand 2b}
  - {type: joint, name: upper joint 2b, joint: universal, from: hand 2b, to: rod 2b top, axes: [[0.5000000000000001, -0.8660254037844386, 0.0], [-0.5890834271548481, -0.3401074752429989, -0.7330127018922196]]}
  - {type: beam, name: rod 2b, from: rod 2b top, to: rod 2b bottom, section: rod, material: carbon}
  - {type: joint, name: ball 2b, joint: spherical, from: rod 2b bottom, to: foot 2b}
  - {type: rigid, name: platform 2b, from: P, to: foot 2b}
  - {type: joint, name: motor 3, joint: revolute, from: base 3, to: shoulder 3, axis: [0.5000000000000004, 0.8660254037844384, 0.0], stiffness: 2e4 N m/rad}
  - {type: beam, name: arm 3, from: shoulder 3, to: elbow 3, section: arm, material: aluminium, y: [0.5000000000000004, 0.8660254037844384, 0.0]}
  - {type: rigid, name: elbow bar 3a, from: elbow 3, to: hand 3a}
  - {type: joint, name: upper joint 3a, joint: universal, from: hand 3a, to: rod 3a top, axes: [[0.5000000000000004, 0.8660254037844384, 0.0], [0.5890834271548478, -0.3401074752429991, -0.7330127018922195]]}
  - {type: beam, name: rod 3a, from: rod 3a top, to: rod 3a bottom, section: rod, material: carbon}
  - {type: joint, name: ball 3a, joint: spherical, from: rod 3a bottom, to: foot 3a}
  - {type: rigid, name: platform 3a, from: P, to: foot 3a}
  - {type: rigid, name: elbow bar 3b, from: elbow 3, to: hand 3b}
  - {type: joint, name: upper joint 3b, joint: universal, from: hand 3b, to: rod 3b top, axes: [[0.5000000000000004, 0.8660254037844384, 0.0], [0.5890834271548478, -0.3401074752429991, -0.7330127018922195]]}
  - {type: beam, name: rod 3b, from: rod 3b top, to: rod 3b bottom, section: rod, material: carbon}
  - {type: joint, name: ball 3b, joint: spherical, from: rod 3b bottom, to: foot 3b}
  - {type: rigid, name: platform 3b, from: P, to: foot 3b}
