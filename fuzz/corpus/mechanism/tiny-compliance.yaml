kind: mechanism
nodes:
  g: [0, 0, 0]
  b: [0, 0, 0]
ground: g
output: b
wrench: [1, 0, 0, 0, 0, 0]
elements:
  - type: compliance
    name: mount
    from: g
    to: b
    matrix:
      - [1e-320, 0, 0, 0, 0, 0]
      - [0, 1e-320, 0, 0, 0, 0]
      - [0, 0, 1e-320, 0, 0, 0]
      - [0, 0, 0, 1e-320, 0, 0]
      - [0, 0, 0, 0, 1e-320, 0]
      - [0, 0, 0, 0, 0, 1e-320]
