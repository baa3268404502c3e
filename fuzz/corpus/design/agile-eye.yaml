# Agile-Eye-like design: orthogonal link angles and the "isotropic" axis tilt
# beta = acos(1/sqrt(3)) = 54.7356103 deg (Gosselin, St-Pierre and Gagne, IEEE RA Mag. 1996),
# aluminium links of 20 x 8 mm (the example of ../shared/docs/interface.md).
name: agile-eye-like
legs: 3
angles:                       # degrees, see spm-convention.md
  alpha1: 90                  # proximal link arc angle (u_i to w_i)
  alpha2: 90                  # distal link arc angle (w_i to v_i)
  beta1: 54.7356103           # base axis u_i from -z
  beta2: 54.7356103           # platform axis v_i from +z (platform frame)
proximal:                     # link 2-3 of every leg
  radius: 0.12                # m, arc radius about the centre O
  section: {shape: rectangle, radial: 0.008, normal: 0.020}   # m
  material: {E: 70.0e9, nu: 0.33}                             # Pa, -
distal:                       # link 4-5 of every leg
  radius: 0.12
  section: {shape: rectangle, radial: 0.008, normal: 0.020}
  material: {E: 70.0e9, nu: 0.33}
actuator:
  stiffness: 1.0e4            # N m/rad, torsional stiffness of each actuated joint
actuation: base               # joint 1-2 about u_i actuated, as in the paper
beam_theory: timoshenko
