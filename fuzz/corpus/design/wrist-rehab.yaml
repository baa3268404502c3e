# The default design: a wrist-rehabilitation 3-RRR spherical manipulator in the spirit of the
# authors' prototype (Skvortsova and Popov, DCNAIR 2019; values of their public code, see
# ../shared/docs/paper-notes.md section 3), with coaxial motors.
name: wrist-rehab
legs: 3
angles:                       # degrees, see ../shared/docs/spm-convention.md
  alpha1: 50                  # proximal arc. 90/90/90 is parallel-singular at home in this
                              # convention; 50/90/90 is well conditioned there (issue 3).
  alpha2: 90                  # distal arc, as in the prototype
  beta1: 0                    # coaxial motors below O: u_i = -z for every leg
  beta2: 90                   # platform axes in the platform's plane, 120 deg apart
proximal:
  radius: 0.150               # m, the prototype's 150 mm
  section: {shape: rectangle, radial: 0.010, normal: 0.010}   # m, 10 mm square links
  material: {E: 2.0e9, nu: 0.37}    # Pa, -: the prototype's polymer (printed PLA/ABS class)
distal:
  radius: 0.150
  section: {shape: rectangle, radial: 0.010, normal: 0.010}
  material: {E: 2.0e9, nu: 0.37}
actuator:
  # N m/rad. Assumption: neither the paper nor the code gives one. 50 N m/rad is the order of a
  # small geared servo under position control (a few N m of stall torque over a few degrees of
  # following error). Measure your actuator (torque against deflection at the output) and set it.
  stiffness: 50.0
actuation: base               # joint 1-2 about u_i is the motor, as in the paper
beam_theory: timoshenko       # shear included, form factor 6/5 for the rectangle
