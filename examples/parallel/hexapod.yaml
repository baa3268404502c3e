# A Gough-Stewart hexapod (6-UPS): six legs, each a universal joint on the base, a prismatic
# actuator (an electric ball-screw cylinder, elastic: 5e7 N/m, i.e. 50 N/um, the order of a
# precision ball-screw actuator's axial stiffness) and a spherical joint under the platform.
# Plausible dimensions of a mid-size positioning hexapod (not a particular product): base
# joints on a 0.3 m circle in pairs at +-15 deg about 0, 120 and 240 deg, platform joints on a
# 0.15 m circle at +-15 deg about 60, 180 and 300 deg, the platform 0.5 m above the base in the
# reference assembly (legs 0.533 m). Each leg's piston is a steel tube (40 x 4 mm, stiffer than
# its actuator: the legs are nearly rigid); its cylinder is rigid. Every key is explained in
# docs/parallel-robot.md.
robot: parallel
name: Gough-Stewart hexapod (6-UPS)
beam_theory: timoshenko
materials:
  steel: {E: 210 GPa, nu: 0.3, density: 7850}
sections:
  piston: {shape: tube, outer_diameter: 40 mm, wall: 4 mm}
pose:
  coordinates: [x, y, z, roll, pitch, yaw]   # --pose x,y,z,roll,pitch,yaw (m, deg)
  reference: {roll: 0 deg, pitch: 0 deg, yaw: 0 deg}
platform:
  point: [0, 0, 0.5]              # P, the platform's centre
legs:
  # Legs a: from the base joint at 15 deg to the platform joint at 45 deg (and copies at 120,
  # 240 deg); legs b: their mirror images about the x axis.
  - name: leg a
    from: [0.289778, 0.077646, 0]
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      - {joint: universal, name: base joint a, axes: [[-0.258819, 0.965926, 0], [-0.914458, -0.245028, -0.322067]]}
      - {link: rigid, name: cylinder a, to: [0.197922, 0.091856, 0.25]}     # half-way up the leg
      - {joint: prismatic, name: actuator a, axis: [-0.183712, 0.02842, 0.5], actuated: true,
         stiffness: 5e7, reference: 0.5334395892169984 m,                # N/m; the leg's length
         range: [0.45 m, 0.65 m]}                                        # a 200 mm stroke
      - {link: beam, name: piston a, to: [0.106066, 0.106066, 0.5], section: piston, material: steel}
      - {joint: spherical, name: platform joint a}
  - name: leg b
    from: [0.289778, -0.077646, 0]
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      - {joint: universal, name: base joint b, axes: [[0.258819, 0.965926, 0], [-0.914458, 0.245028, -0.322067]]}
      - {link: rigid, name: cylinder b, to: [0.197922, -0.091856, 0.25]}
      - {joint: prismatic, name: actuator b, axis: [-0.183712, -0.02842, 0.5], actuated: true,
         stiffness: 5e7, reference: 0.5334395892169984 m, range: [0.45 m, 0.65 m]}
      - {link: beam, name: piston b, to: [0.106066, -0.106066, 0.5], section: piston, material: steel}
      - {joint: spherical, name: platform joint b}
# 100 N down and a 10 N m twist at P (deflection's default load).
wrench: [0, 0, -100, 0, 0, 10]
