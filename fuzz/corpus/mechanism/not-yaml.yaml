kind: mechanism
nodes: {a: [0, 0, 0
