# A body at five poses along a screw motion m, and the helix its corner
# traces: m^k is m applied k times, m^t for real t the screw along m's axis
# of motion (notes § 29-31), so the helix is t -> m^t p.
figure: {size: ["12 cm", "9 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 16, azimuth: -80, fit: content, fov: 28}
let:
  m: {motion: {rotation: {axis: ez, angle: 72 deg}, translation: [0, 0, 0.9]}}
  p: {point: [1.6, 0, 0]}
  F: {frame: {origin: p, basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
draw:
  - curve: {point: 'm^t * p', over: {t: [0, 4]}}
    color: gray
    arrow: true
  - segment: ['[0, 0, -0.4]', '[0, 0, 4]']
    dashed: true
  - label: {text: 'a', placement: right}
    at: '[0, 0, 4]'
  - for: {k: range(5)}
    draw:
      - mesh: {file: ../meshes/bracket.obj, motion: 'm^k * motion(rotation(ez, 0), p)', scale: 0.35}
      - frame: F
        motion: m^k
        scale: 0.45
        color: blue
      - label: 'm^{= k}'
        at: 'm^k * p + [0, 0, -0.35]'
