# Which link lengths and sections make the planar 3-RRR machining robot stiffest over a 200 x 200
# mm work area, and at what mass? docs/design-studies.md ("The planar 3-RRR") works it through.
#   msa-stiffness sweep examples/planar-study.yaml --out out/planar-sweep
#   msa-stiffness optimize examples/planar-study.yaml --out out/planar-study
name: planar-study
design: planar-3rrr.yaml            # the machining robot; the variables below replace its values
workspace:
  grid: y:-0.1:0.1:11,x:-0.1:0.1:11 # m; the platform orientation off the grid, deg
  at: [0, 0, 15]                    # x, y (m), phi (deg): the tool turned 15 deg
mode: any                           # the best single working mode of each design
singularity_threshold: 0.05
variables:                          # design-file keys; lengths with units
  proximal.length: [300 mm, 500 mm]
  distal.length: [300 mm, 500 mm]
  proximal.section.width: [20 mm, 60 mm]
  distal.section.width: [20 mm, 60 mm]
choices:
  actuation: [base, middle]
objectives:
  - {maximize: effective-trans-stiffness, over: min}  # the weakest usable pose, N/m
  - {minimize: mass}                                  # the six links, kg
constraints:
  - {index: reachable, min: 1}
  - {index: mass, max: 40 kg}
sweep: {method: lhs, samples: 40, seed: 1}
optimize: {seed: 1, evaluations: 1200, population: 40}
