# The default spherical 3-RRR wrist-rehabilitation robot (examples/wrist-rehab.yaml) written as a
# parallel robot: its reference assembly is home (the platform's Z, Y, X Euler angles 0), the
# links the circular arcs that `msa-stiffness mechanism` writes (examples/mechanisms/
# wrist-rehab-home.yaml: the same node positions and element names). Base motors about -z under
# the centre O (50 N m/rad), 50 deg proximal and 90 deg distal arcs of 150 mm radius, 10 mm
# square polymer links. The actuated angles' reference values are the spherical family's theta
# at home (-90 deg, `msa-stiffness ik examples/wrist-rehab.yaml --orientation 0,0,0`), so that
# both report the same angles. Every key is explained in docs/parallel-robot.md.
robot: parallel
name: wrist-rehab (parallel)
beam_theory: timoshenko
materials:
  polymer: {E: 2 GPa, nu: 0.37, density: 1240 kg/m^3}
sections:
  link: {shape: rectangle, radial: 10 mm, normal: 10 mm}
pose:
  coordinates: [yaw, pitch, roll]   # --pose Z,Y,X (deg): the spherical family's orientation
  kept: [x, y, z]                   # the centre O does not move
platform:
  point: [0, 0, 0]                  # O
legs:
  - name: leg
    from: [0, 0, -0.15]
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      - {joint: revolute, name: joint 1-2 leg, axis: [0, 0, -1], actuated: true,
         stiffness: 50 N m/rad, reference: -90 deg}
      - {link: arc, name: proximal link, to: [7.036004064527048e-18, 0.1149066664678467, -0.0964181414529809],
         centre: [0, 0, 0], section: link, material: polymer}
      - {joint: revolute, name: joint 3-4 leg, axis: [4.6906693763513654e-17, 0.766044443118978, -0.6427876096865394]}
      - {link: arc, name: distal link, to: [0.15, 0, 9.184850993605149e-18], centre: [0, 0, 0],
         section: link, material: polymer}
      - {joint: revolute, name: joint 5-6 leg, axis: [1, 0, 6.123233995736766e-17]}
