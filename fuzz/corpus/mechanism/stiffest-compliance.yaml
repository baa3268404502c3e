kind: mechanism
nodes:
  g: [0, 0, 0]
  b: [0, 0, 0]
ground: g
output: b
wrench: [1e9, 1e9, 1e9, 1e9, 1e9, 1e9]
elements:
  - type: compliance
    name: mount
    from: g
    to: b
    matrix:
      - [1e-15, 0, 0, 0, 0, 0]
      - [0, 1e-15, 0, 0, 0, 0]
      - [0, 0, 1e-15, 0, 0, 0]
      - [0, 0, 0, 1e-15, 0, 0]
      - [0, 0, 0, 0, 1e-15, 0]
      - [0, 0, 0, 0, 0, 1e-15]
