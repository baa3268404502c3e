# A Delta robot (three RUS legs with parallelograms), the robot of examples/mechanisms/delta.yaml
# written as a parallel robot: base radius 0.2 m, platform radius 0.05 m, arms 0.25 m at 30 deg
# below the base plane, rods 0.5 m, parallelogram width 0.06 m; motors of 2e4 N m/rad (a
# servomotor with a harmonic drive under position control), aluminium tube arms, carbon tube rods.
# Sizes of a mid-size pick-and-place Delta (the class of ABB's IRB 360 or Codian's D2, whose arms
# and rods are of this order); the reference assembly is that file's pose. Every key is explained
# in docs/parallel-robot.md.
robot: parallel
name: Delta robot (parallelograms)
beam_theory: timoshenko
materials:
  aluminium: {E: 70 GPa, nu: 0.33, density: 2700}
  carbon: {E: 120 GPa, nu: 0.3, density: 1550}
sections:
  arm: {shape: tube, outer_diameter: 30 mm, wall: 2 mm}
  rod: {shape: tube, outer_diameter: 10 mm, wall: 1 mm}
pose:
  coordinates: [x, y, z]          # --pose x,y,z (m)
  kept: [roll, pitch, yaw]        # the parallelograms keep the platform's orientation
platform:
  point: [0, 0, -0.4651074752429988]   # P, the platform's centre, 0.465 m below the base plane
legs:
  - from: [0, 0.2, 0]             # leg 1's motor on the base circle; legs 2 and 3 at 120, 240 deg
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      # The motor: its arm turns down about -x (its angle below the base plane, 30 deg here).
      - {joint: revolute, name: motor, axis: [-1, 0, 0], actuated: true, stiffness: 2e4 N m/rad,
         reference: 30 deg}
      - {link: beam, name: arm, to: [0, 0.41650635094610966, -0.125], section: arm,
         material: aluminium, y: [-1, 0, 0]}
      # Two carbon rods, 0.06 m apart along the motor axis, from the elbow to the platform.
      - {link: parallelogram, name: rods, to: [0, 0.05, -0.4651074752429988], width: 0.06 m,
         axis: [-1, 0, 0], section: rod, material: carbon}
# A 10 N push sideways and 20 N down at P (deflection's default load).
wrench: [10, 0, -20, 0, 0, 0]
