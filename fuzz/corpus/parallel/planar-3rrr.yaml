# The planar 3-RRR machining robot (examples/planar-3rrr.yaml) written as a parallel robot, at
# its home pose (x = y = 0, phi = 0, elbows +++): base joints A_i on a 0.5 m circle and platform
# joints C_i on a 0.1 m circle at 90, 210 and 330 deg, 0.4 m steel links 40 mm wide in the plane
# and 60 mm high, base motors of 5e5 N m/rad about z. The actuated angles' reference values are
# the planar family's theta at home (the proximal links' absolute angles, `msa-stiffness ik
# examples/planar-3rrr.yaml --pose 0,0,0`: -150, -30 and 90 deg), so that both report the same
# angles; hence three legs written out (copies would repeat leg 1's reference angle). Every key
# is explained in docs/parallel-robot.md.
robot: parallel
name: planar-3rrr machining robot (parallel)
beam_theory: timoshenko
materials:
  steel: {E: 210 GPa, nu: 0.3, density: 7850}
sections:
  # The section's radial side lies along y: [0, 0, 1], out of the plane (60 mm); its normal
  # side in the plane (40 mm).
  link: {shape: rectangle, radial: 60 mm, normal: 40 mm}
pose:
  coordinates: [x, y, yaw]          # --pose x,y,phi (m, m, deg): the planar family's pose
  kept: [z, roll, pitch]            # the revolute joints about z keep the platform in its plane
platform:
  point: [0, 0, 0]                  # P
legs:
  - name: leg 1
    from: [0, 0.5, 0]               # A_1
    chain:
      - {joint: revolute, name: joint A 1, axis: [0, 0, 1], actuated: true, stiffness: 5e5 N m/rad,
         reference: -150 deg}
      - {link: beam, name: proximal link 1, to: [-0.34641016151377546, 0.3, 0], section: link,
         material: steel, y: [0, 0, 1]}                                   # B_1
      - {joint: revolute, name: joint B 1, axis: [0, 0, 1]}
      - {link: beam, name: distal link 1, to: [0, 0.1, 0], section: link, material: steel,
         y: [0, 0, 1]}                                                    # C_1
      - {joint: revolute, name: joint C 1, axis: [0, 0, 1]}
  - name: leg 2
    from: [-0.4330127018922193, -0.25, 0]
    chain:
      - {joint: revolute, name: joint A 2, axis: [0, 0, 1], actuated: true, stiffness: 5e5 N m/rad,
         reference: -30 deg}
      - {link: beam, name: proximal link 2, to: [-0.08660254037844384, -0.45, 0], section: link,
         material: steel, y: [0, 0, 1]}
      - {joint: revolute, name: joint B 2, axis: [0, 0, 1]}
      - {link: beam, name: distal link 2, to: [-0.08660254037844387, -0.05, 0], section: link,
         material: steel, y: [0, 0, 1]}
      - {joint: revolute, name: joint C 2, axis: [0, 0, 1]}
  - name: leg 3
    from: [0.4330127018922193, -0.25, 0]
    chain:
      - {joint: revolute, name: joint A 3, axis: [0, 0, 1], actuated: true, stiffness: 5e5 N m/rad,
         reference: 90 deg}
      - {link: beam, name: proximal link 3, to: [0.4330127018922193, 0.15, 0], section: link,
         material: steel, y: [0, 0, 1]}
      - {joint: revolute, name: joint B 3, axis: [0, 0, 1]}
      - {link: beam, name: distal link 3, to: [0.08660254037844387, -0.05, 0], section: link,
         material: steel, y: [0, 0, 1]}
      - {joint: revolute, name: joint C 3, axis: [0, 0, 1]}
