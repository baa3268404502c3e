robot: parallel
pose: {coordinates: [yaw, pitch, roll], kept: [x, y, z]}
sections: {link: {shape: rectangle, radial: 10 mm, normal: 10 mm}}
platform: {point: [0, 0, 0]}
legs:
  - from: [0, 0, -0.15]
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      - {joint: revolute, axis: [0, 0, -1], actuated: true, stiffness: 50}
      - {link: arc, to: [0, 0.15, 0], centre: [0, 0, 0], normal: [1, 0, 0], section: link, material: pla}
      - {link: parallelogram, to: [0, 0.1, 0], width: 0.02, axis: [0, 0, 1], section: link, material: steel}
      - {joint: universal, axes: [[1, 0, 0], [0, 1, 0]]}
