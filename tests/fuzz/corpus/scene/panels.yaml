figure: {size: [96, 48], dpi: 50, columns: 2}
panels:
  - tag: (a)
    camera: {projection: orthographic, target: [0, 0, 0]}
    draw:
      - point: [1, 2]
        label: '$P$'
      - polyline: [[0, 0], [1, 1], [2, 0]]
        dashed: true
  - tag: (b)
    draw:
      - rotation_space: {diagram: sphere, samples: 4}
      - vector: [1, 0, 0]
        style: cone
