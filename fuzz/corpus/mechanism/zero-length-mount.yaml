kind: mechanism
nodes:
  g: [0, 0, 0]
  b: [0, 0, 0]
ground: g
output: b
wrench: [1, 2, 3, 0.1, 0.2, 0.3]
elements:
  - type: compliance
    name: mount
    from: g
    to: b
    matrix:
      - [1e-3, 0, 0, 0, 0, 0]
      - [0, 1e-3, 0, 0, 0, 0]
      - [0, 0, 1e-3, 0, 0, 0]
      - [0, 0, 0, 1e-3, 0, 0]
      - [0, 0, 0, 0, 1e-3, 0]
      - [0, 0, 0, 0, 0, 1e-3]
