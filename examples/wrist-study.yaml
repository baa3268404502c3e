# Which geometry, working mode and actuation make the wrist robot stiffest at its handle over the
# wrist's whole range of motion, and at what mass? (docs/design-studies.md works it through.)
#   msa-stiffness sweep examples/wrist-study.yaml --out out/wrist-sweep
#   msa-stiffness optimize examples/wrist-study.yaml --out out/wrist-optimum
name: wrist-study
design: wrist-rehab.yaml            # the default design; the variables below replace its values
workspace:
  preset: wrist                     # AAOS ranges: flexion 80 / extension 70, radial 20 / ulnar 30
mode: any                           # the best single working mode of each design
point: tool                         # the handle, 80 mm above O (the design's tool.point)
variables:                          # design-file keys; angles in deg, lengths with units
  angles.alpha1: [30, 90]
  angles.alpha2: [60, 120]
  angles.beta2: [60, 110]
  proximal.section.radial: [6 mm, 20 mm]
  distal.section.radial: [6 mm, 20 mm]
choices:
  actuation: [base, middle]
objectives:
  - {maximize: effective-rot-stiffness, over: min}    # the weakest pose's rotational stiffness
  - {minimize: mass}                                  # of the six links, kg
constraints:
  - {index: reachable, min: 1.0}                      # every pose of the range of motion
  - {index: parallel-singularity, over: min, min: 0.05}
  - {index: serial-singularity, over: min, min: 0.05}
  - {index: clearance, over: min, min: 2 mm}          # links of different legs never touch
  - {index: mass, max: 0.6 kg}
sweep: {method: lhs, samples: 300, seed: 1}
optimize: {seed: 1, evaluations: 3000, population: 60}
