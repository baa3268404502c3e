# Which geometry, working mode and actuation make the wrist robot stiffest over the wrist's range
# of motion, and at what mass? docs/design-studies.md works it through.
#   msa-stiffness sweep examples/wrist-study.yaml --out out/wrist-sweep
#   msa-stiffness optimize examples/wrist-study.yaml --out out/wrist-study
name: wrist-study
design: wrist-rehab.yaml            # the default design; the variables below replace its values
workspace:
  preset: wrist                     # AAOS: flexion 80 / extension 70, radial 20 / ulnar 30 deg
mode: any                           # the best single working mode of each design
point: tool                         # the handle, 80 mm above O (the design's tool.point)
# A pose closer than this to a serial or parallel singularity (measures 0..1) is not usable:
# it counts as out of reach, and the stiffness is taken over the usable poses only.
singularity_threshold: 0.05
variables:                          # design-file keys; angles in deg, lengths with units
  angles.alpha1: [30, 90]
  angles.alpha2: [60, 120]
  angles.beta1: [0, 40]             # motor axes tilted from the common vertical
  angles.beta2: [60, 110]
  proximal.section.radial: [6 mm, 20 mm]
  distal.section.radial: [6 mm, 20 mm]
choices:
  actuation: [base, middle]
objectives:
  - {maximize: effective-rot-stiffness, over: min}    # the weakest usable pose, N m/rad
  - {minimize: mass}                                  # the six links, kg
constraints:
  # The whole AAOS range is reachable only through near-singular poses (docs/design-studies.md):
  # ask for 70 % of it, usable.
  - {index: reachable, min: 0.7}
  - {index: mass, max: 0.6 kg}
sweep: {method: lhs, samples: 200, seed: 1}
optimize: {seed: 1, evaluations: 4000, population: 40}
