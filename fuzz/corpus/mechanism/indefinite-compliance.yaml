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
      - [1, 2, 0, 0, 0, 0]
      - [2, 1, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
