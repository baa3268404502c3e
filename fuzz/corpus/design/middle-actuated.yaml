# A design with unequal link radii (R1 != R2: a rigid segment along w_i joins the links) and the
# motors on the middle joints (about w_i), as in the later version of the authors' prototype
# (../shared/docs/paper-notes.md section 3). Steel proximal tubes, aluminium distal links.
name: middle-actuated
legs: 3
angles:
  alpha1: 60                  # deg
  alpha2: 80
  beta1: 30
  beta2: 45
proximal:
  radius: 0.160               # m
  section: {shape: tube, outer_diameter: 0.016, wall: 0.002}
  material: steel             # preset: E = 210 GPa, nu = 0.30
distal:
  radius: 0.120               # m: 40 mm inside the proximal arcs
  section: {shape: rectangle, radial: 0.010, normal: 0.014}
  material: aluminium-6061    # preset: E = 68.9 GPa, nu = 0.33
actuator:
  stiffness: 2.0e3            # N m/rad (assumed: a geared motor with a stiff reducer)
actuation: middle
beam_theory: timoshenko
