# The non-symmetric design of the validation (issue 3): unequal link angles and axis tilts,
# unequal radii, one middle-actuated leg, aluminium rectangular links (CalculiX-compatible).
name: non-symmetric
legs: 3
angles:
  alpha1: 50                  # deg
  alpha2: 75
  beta1: 40
  beta2: 30
proximal:
  radius: 0.12                # m
  section: {shape: rectangle, radial: 0.008, normal: 0.020}
  material: {E: 70.0e9, nu: 0.33}
distal:
  radius: 0.10                # m (R1 != R2: a rigid segment along w_i joins the links)
  section: {shape: rectangle, radial: 0.010, normal: 0.016}
  material: {E: 70.0e9, nu: 0.33}
actuator:
  stiffness: 1.0e4            # N m/rad
actuation: [base, middle, base]
beam_theory: timoshenko
