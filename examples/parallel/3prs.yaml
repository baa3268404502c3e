# A 3-PRS spindle head (the kinematics of DS Technologie's Sprint Z3 and of many tilting heads):
# three vertical actuated slides on a 0.28 m circle at 90, 210 and 330 deg, each carriage holding
# a revolute joint 30 mm inward (on the 0.25 m circle) about the circle's tangent, a 0.25 m steel
# rod down to a spherical joint on the platform's 0.1 m circle. The platform (the spindle's nose P) hangs 0.2 m below the sliders in
# the reference assembly. The user commands the spindle's height and its two tilts; the legs
# fix the platform's small sideways drift and spin (the free coordinates, found by the inverse
# kinematics). Ball-screw slides of 1e8 N/m (100 N/um); dimensions plausible for a machining
# head, not a particular product. Every key is explained in docs/parallel-robot.md.
robot: parallel
name: 3-PRS spindle head
beam_theory: timoshenko
materials:
  steel: {E: 210 GPa, nu: 0.3, density: 7850}
sections:
  rod: {shape: tube, outer_diameter: 30 mm, wall: 3 mm}
pose:
  coordinates: [z, roll, pitch]   # --pose z,roll,pitch (m, deg); x, y and yaw are free
platform:
  point: [0, 0, -0.2]
legs:
  - name: leg
    from: [0, 0.28, 0]            # slide 1 in the reference assembly; 2 and 3 at 120, 240 deg
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      - {joint: prismatic, name: slider, axis: [0, 0, 1], actuated: true, stiffness: 1e8,
         reference: 0 m, range: [-0.1 m, 0.1 m]}   # N/m; the slider's height from its
                                  # reference position, within a 200 mm stroke
      - {link: rigid, name: carriage, to: [0, 0.25, 0]}
      - {joint: revolute, name: hinge, axis: [1, 0, 0]}   # the circle's tangent
      - {link: beam, name: rod, to: [0, 0.1, -0.2], section: rod, material: steel}
      - {joint: spherical, name: ball}
# 200 N of cutting force sideways and 500 N up at the spindle's nose.
wrench: [200, 0, 500, 0, 0, 0]
