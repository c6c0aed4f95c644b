# Motions do not commute: the body moved by m then n (left) and by n then m
# (right); n * m is n after m (eq. 4.7 twice).
figure: {size: ["14 cm", "6.5 cm"], dpi: 200}
let:
  m: {motion: {rotation: {axis: ez, angle: 90 deg}, translation: [2, 0, 0]}}
  n: {motion: {rotation: {axis: ex, angle: 90 deg}, translation: [0, 1.5, 0.5]}}
  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
camera: {target: [0.9, 1.0, 0.6], elevation: 24, azimuth: -50, distance: 6.5, fov: 28}
panels:
  - tag: '(a)'
    draw:
      - frame: F
        scale: 0.7
        origin_label: 'I'
      - frame: F
        motion: m
        scale: 0.7
        color: blue
        origin_label: 'm'
      - frame: F
        motion: n * m
        scale: 0.7
        color: red
        origin_label: {text: 'n\,m', placement: right}
  - tag: '(b)'
    draw:
      - frame: F
        scale: 0.7
        origin_label: 'I'
      - frame: F
        motion: n
        scale: 0.7
        color: blue
        origin_label: {text: 'n', placement: below}
      - frame: F
        motion: m * n
        scale: 0.7
        color: red
        # The frame's own label, as n m in (a): placement sets it right of the
        # origin between the frame's own arrows, clear of the identity's x-arrow.
        origin_label: 'm\,n'
