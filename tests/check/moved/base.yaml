# The check's must-fail cases start from this scene: one pixel is 0.01 units.
figure: {size: [400, 300], dpi: 100}
camera: {projection: orthographic, target: [0, 0], height: 3}
draw:
  - vector: [1, 0.5]
    color: blue
  - point: [0.51, 1]
    radius: 2.5
  - segment: [[-1.6, -1.1], [1.6, -0.9]]
    width: 0.3
  - label: '\vec{b}_2'
    at: [-1, 0.8]
