# A design whose file names its working mode (design key mode: the default of --mode).
name: wrist-rehab
legs: 3
angles:                       # degrees (docs/conventions.md)
  alpha1: 50                  # proximal arc. 90/90/90 is parallel-singular at home in this
                              # convention; 50/90/90 is well conditioned there.
  alpha2: 90                  # distal arc, as in the prototype
  beta1: 0                    # coaxial motors below O: u_i = -z for every leg
  beta2: 90                   # platform axes in the platform's plane, 120 deg apart
proximal:
  radius: 150 mm              # the prototype's
  section: {shape: rectangle, radial: 10 mm, normal: 10 mm}   # 10 mm square links
  material: {E: 2 GPa, nu: 0.37, density: 1240 kg/m^3}   # the prototype's polymer (printed PLA/ABS class)
distal:
  radius: 150 mm
  section: {shape: rectangle, radial: 10 mm, normal: 10 mm}
  material: {E: 2 GPa, nu: 0.37, density: 1240 kg/m^3}
actuator:
  # Assumption: neither the paper nor the code gives one. 50 N m/rad is the order of a small
  # geared servo under position control (a few N m of stall torque over a few degrees of
  # following error). Measure your actuator (torque against deflection at the output) and set it.
  stiffness: 50 N m/rad
actuation: base               # joint 1-2 about u_i is the motor, as in the paper
beam_theory: timoshenko       # shear included, form factor 6/5 for the rectangle
tool:
  # Where the patient's hand holds the handle: 80 mm from the wrist's centre O along the
  # forearm (the platform's z axis). An assumption: set it to your handle.
  point: [0, 0, 80 mm]
mode: "--+"
