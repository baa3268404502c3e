# written by msa-stiffness: the robot at one pose as a mechanism file (SI units)
kind: "mechanism"
name: "wrist-rehab at one pose"
beam_theory: "timoshenko"
materials:
  proximal: {E: 2e+09, nu: 0.37, density: 1240}
  distal: {E: 2e+09, nu: 0.37, density: 1240}
sections:
  proximal: {shape: "rectangle", radial: 0.01, normal: 0.01}
  distal: {shape: "rectangle", radial: 0.01, normal: 0.01}
nodes:
  O: [0, 0, 0]
  base 1: [0, 0, -0.15]
  proximal 1 start: [0, 0, -0.15]
  proximal 1 end: [7.036004064527048e-18, 0.1149066664678467, -0.0964181414529809]
  distal 1 start: [7.036004064527048e-18, 0.1149066664678467, -0.0964181414529809]
  distal 1 end: [0.15, 0, 9.184850993605149e-18]
  platform 1: [0.15, 0, 9.184850993605149e-18]
  base 2: [0, 0, -0.15]
  proximal 2 start: [0, 0, -0.15]
  proximal 2 end: [-0.09951209222534076, -0.057453333233923314, -0.0964181414529809]
  distal 2 start: [-0.09951209222534076, -0.057453333233923314, -0.0964181414529809]
  distal 2 end: [-0.07499999999999997, 0.1299038105676658, 9.184850993605149e-18]
  platform 2: [-0.07499999999999997, 0.1299038105676658, 9.184850993605149e-18]
  base 3: [0, 0, -0.15]
  proximal 3 start: [0, 0, -0.15]
  proximal 3 end: [0.09951209222534073, -0.0574533332339234, -0.0964181414529809]
  distal 3 start: [0.09951209222534073, -0.0574533332339234, -0.0964181414529809]
  distal 3 end: [-0.07500000000000007, -0.12990381056766576, 9.184850993605149e-18]
  platform 3: [-0.07500000000000007, -0.12990381056766576, 9.184850993605149e-18]
ground: ["base 1", "base 2", "base 3"]
output: "O"
elements:
  - {type: "joint", name: "joint 1-2 leg 1", joint: "revolute", from: "base 1", to: "proximal 1 start", axis: [0, 0, -1], stiffness: 50}
  - {type: "arc", name: "proximal link 1", from: "proximal 1 start", to: "proximal 1 end", centre: [0, 0, 0], section: "proximal", material: "proximal"}
  - {type: "joint", name: "joint 3-4 leg 1", joint: "revolute", from: "proximal 1 end", to: "distal 1 start", axis: [4.6906693763513654e-17, 0.766044443118978, -0.6427876096865394]}
  - {type: "arc", name: "distal link 1", from: "distal 1 start", to: "distal 1 end", centre: [0, 0, 0], section: "distal", material: "distal"}
  - {type: "joint", name: "joint 5-6 leg 1", joint: "revolute", from: "distal 1 end", to: "platform 1", axis: [1, 0, 6.123233995736766e-17]}
  - {type: "rigid", name: "platform 1", from: "platform 1", to: "O"}
  - {type: "joint", name: "joint 1-2 leg 2", joint: "revolute", from: "base 2", to: "proximal 2 start", axis: [0, 0, -1], stiffness: 50}
  - {type: "arc", name: "proximal link 2", from: "proximal 2 start", to: "proximal 2 end", centre: [0, 0, 0], section: "proximal", material: "proximal"}
  - {type: "joint", name: "joint 3-4 leg 2", joint: "revolute", from: "proximal 2 end", to: "distal 2 start", axis: [-0.6634139481689384, -0.3830222215594888, -0.6427876096865394]}
  - {type: "arc", name: "distal link 2", from: "distal 2 start", to: "distal 2 end", centre: [0, 0, 0], section: "distal", material: "distal"}
  - {type: "joint", name: "joint 5-6 leg 2", joint: "revolute", from: "distal 2 end", to: "platform 2", axis: [-0.4999999999999998, 0.8660254037844387, 6.123233995736766e-17]}
  - {type: "rigid", name: "platform 2", from: "platform 2", to: "O"}
  - {type: "joint", name: "joint 1-2 leg 3", joint: "revolute", from: "base 3", to: "proximal 3 start", axis: [0, 0, -1], stiffness: 50}
  - {type: "arc", name: "proximal link 3", from: "proximal 3 start", to: "proximal 3 end", centre: [0, 0, 0], section: "proximal", material: "proximal"}
  - {type: "joint", name: "joint 3-4 leg 3", joint: "revolute", from: "proximal 3 end", to: "distal 3 start", axis: [0.6634139481689382, -0.38302222155948934, -0.6427876096865394]}
  - {type: "arc", name: "distal link 3", from: "distal 3 start", to: "distal 3 end", centre: [0, 0, 0], section: "distal", material: "distal"}
  - {type: "joint", name: "joint 5-6 leg 3", joint: "revolute", from: "distal 3 end", to: "platform 3", axis: [-0.5000000000000004, -0.8660254037844384, 6.123233995736766e-17]}
  - {type: "rigid", name: "platform 3", from: "platform 3", to: "O"}
