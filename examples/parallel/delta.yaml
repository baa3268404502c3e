# A Delta robot (three RUS legs with parallelograms), the robot of examples/mechanisms/delta.yaml
# written as a parallel robot: base radius 0.2 m, platform radius 0.05 m, arms 0.25 m at 30 deg
# below the base plane, rods 0.5 m, parallelogram width 0.06 m; motors of 2e4 N m/rad (a
# servomotor with a harmonic drive under position control), aluminium tube arms, carbon tube rods.
# Sizes of a mid-size pick-and-place Delta (the class of ABB's IRB 360 or Codian's D2, whose arms
# and rods are of this order); the reference assembly is that file's pose. The geometry is given
# by `parameters` (a study varies them: examples/parallel/delta-study.yaml). Every key is
# explained in docs/parallel-robot.md.
robot: parallel
name: Delta robot (parallelograms)
parameters:
  base_radius: 0.2 m              # the motors' axes' distance from the centre
  platform_radius: 0.05 m         # the rods' bottom ends' distance from P
  arm: 0.25 m                     # motor axis to elbow
  tilt: 30 deg                    # the arms' angle below the base plane in the reference assembly
  rod: 0.5 m                      # the parallelogram's rods
  width: 0.06 m                   # the rods' distance apart
  # The elbow of leg 1 (in the plane x = 0) and P's height, from the others: the rod's bottom
  # is `rod` away from the elbow, at the platform's radius.
  elbow_y: base_radius + arm * cos(tilt)
  elbow_z: -arm * sin(tilt)
  height: elbow_z - sqrt(rod^2 - (elbow_y - platform_radius)^2)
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
  point: [0, 0, height]           # P, the platform's centre, 0.465 m below the base plane
legs:
  - from: [0, base_radius, 0]     # leg 1's motor on the base circle; legs 2 and 3 at 120, 240 deg
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      # The motor: its arm turns down about -x (its angle below the base plane, `tilt` here).
      - {joint: revolute, name: motor, axis: [-1, 0, 0], actuated: true, stiffness: 2e4 N m/rad,
         reference: tilt}
      - {link: beam, name: arm, to: [0, elbow_y, elbow_z], section: arm, material: aluminium,
         y: [-1, 0, 0]}
      # Two carbon rods, `width` apart along the motor axis, from the elbow to the platform.
      - {link: parallelogram, name: rods, to: [0, platform_radius, height], width: width,
         axis: [-1, 0, 0], section: rod, material: carbon}
# A 10 N push sideways and 20 N down at P (deflection's default load).
wrench: [10, 0, -20, 0, 0, 0]
