robot: parallel
pose: {coordinates: [x, y, z], kept: [roll, pitch, yaw]}
sections: {rod: {shape: tube, outer_diameter: 10 mm, wall: 1 mm}}
platform: {point: [0, 0, 0.5]}
legs:
  - from: [0.3, 0, 0]
    copies: {count: 3}
    chain:
      - {joint: spherical}
      - {link: beam, to: [0.1, 0, 0.5], section: rod, material: steel}
      - {joint: spherical}
