# Which arm and rod lengths (and arm tube) make the Delta robot of delta.yaml stiffest over a
# cylinder of workspace 300 mm in diameter, 100 mm high, for at most 0.6 kg of moving links?
# docs/parallel-robot.md ("A design study: the Delta's arms and rods") works it through.
#   msa-stiffness sweep examples/parallel/delta-study.yaml --out out/delta-sweep
#   msa-stiffness optimize examples/parallel/delta-study.yaml --out out/delta-study
name: delta-study
design: delta.yaml                 # the variables below replace its parameters and sections
workspace:
  # The cylinder's two end discs, x, y, z in m: the axis, a ring of 6 at 75 mm and a ring of 12
  # at 150 mm (its rim), at z = -550 mm and -650 mm (the base plane at z = 0).
  poses:
    - [0, 0, -0.55]
    - [0.075, 0, -0.55]
    - [0.0375, 0.064952, -0.55]
    - [-0.0375, 0.064952, -0.55]
    - [-0.075, 0, -0.55]
    - [-0.0375, -0.064952, -0.55]
    - [0.0375, -0.064952, -0.55]
    - [0.15, 0, -0.55]
    - [0.129904, 0.075, -0.55]
    - [0.075, 0.129904, -0.55]
    - [0, 0.15, -0.55]
    - [-0.075, 0.129904, -0.55]
    - [-0.129904, 0.075, -0.55]
    - [-0.15, 0, -0.55]
    - [-0.129904, -0.075, -0.55]
    - [-0.075, -0.129904, -0.55]
    - [-0, -0.15, -0.55]
    - [0.075, -0.129904, -0.55]
    - [0.129904, -0.075, -0.55]
    - [0, 0, -0.65]
    - [0.075, 0, -0.65]
    - [0.0375, 0.064952, -0.65]
    - [-0.0375, 0.064952, -0.65]
    - [-0.075, 0, -0.65]
    - [-0.0375, -0.064952, -0.65]
    - [0.0375, -0.064952, -0.65]
    - [0.15, 0, -0.65]
    - [0.129904, 0.075, -0.65]
    - [0.075, 0.129904, -0.65]
    - [0, 0.15, -0.65]
    - [-0.075, 0.129904, -0.65]
    - [-0.129904, 0.075, -0.65]
    - [-0.15, 0, -0.65]
    - [-0.129904, -0.075, -0.65]
    - [-0.075, -0.129904, -0.65]
    - [-0, -0.15, -0.65]
    - [0.075, -0.129904, -0.65]
    - [0.129904, -0.075, -0.65]
singularity_threshold: 0.02        # a pose nearer a singularity counts as out of reach
variables:                         # the design file's keys (docs/parallel-robot.md)
  parameters.arm: [150 mm, 350 mm]
  parameters.rod: [400 mm, 700 mm]
  sections.arm.outer_diameter: [20 mm, 40 mm]
objectives:
  - {maximize: effective-trans-stiffness, over: min}  # the weakest pose of the cylinder, N/m
constraints:
  - {index: reachable, min: 1}                        # the whole cylinder
  - {index: mass, max: 0.6 kg}                        # arms and rods (0.49 kg in delta.yaml)
sweep: {method: grid, points: 3}
optimize: {seed: 1, evaluations: 400, population: 16}
