# A planar 3-RRR machining robot (docs/planar-3rrr.md). Illustrative numbers of machining size,
# the same as msa::planar::default_design(): base joints A_i on a 0.5 m circle, platform joints
# C_i on a 0.1 m circle, both at 90 + 120 i deg; 0.4 m steel links 40 mm wide (in the plane) and
# 60 mm high (out of the plane, the transverse direction); servo motors with harmonic drives.
robot: planar-3rrr
name: planar-3rrr machining robot
base_radius: 500 mm
platform_radius: 100 mm
base_angles: [90, 210, 330]       # deg
platform_angles: [90, 210, 330]   # deg, in the platform frame
material: steel
proximal:
  length: 400 mm
  section: {shape: rectangle, width: 40 mm, height: 60 mm}
distal:
  length: 400 mm
  section: {shape: rectangle, width: 40 mm, height: 60 mm}
actuator_stiffness: 5e5 N m/rad
actuation: base                   # base | middle, or one per leg: [base, middle, base]
mode: "+++"                       # elbow signs, one per leg
beam_theory: timoshenko
