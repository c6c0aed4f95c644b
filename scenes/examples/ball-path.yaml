# A path of rotations in the Euler-vector ball (Fig. 7.2, § 7.4): R(t) turns
# by t about an axis that itself turns. Its Euler vector theta v walks out to
# the boundary sphere theta = pi, and reappears at the opposite point -- the
# same rotation -- to walk on: the path is broken there, not joined across.
figure: {size: ["9 cm", "8 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 22, azimuth: -58, fit: content, fov: 28}
params: {tilt: 0.5}
draw:
  - sphere: {radius: pi}
    color: red
    opacity: 0.12
  - curve: {point: 'euler_vector(rotation([cos(tilt*s), sin(tilt*s), 0.4], s))', over: {s: [0.3, 5.2]}, samples: 300}
    jump: 1
    width: 1.2
    arrow: true
  - for: {s: [1, 2, 3, 4, 5]}
    draw:
      - point: 'euler_vector(rotation([cos(tilt*s), sin(tilt*s), 0.4], s))'
        label: {text: 't = {= s}', placement: right}
  - segment: ['pi * normalize([cos(tilt*pi), sin(tilt*pi), 0.4])', '-pi * normalize([cos(tilt*pi), sin(tilt*pi), 0.4])']
    dashed: true
    width: 0.4
  - for: {side: [1, -1]}
    draw:
      - point: 'side * pi * normalize([cos(tilt*pi), sin(tilt*pi), 0.4])'
        hollow: true
  - point: origin
    label: {text: 'I', placement: below}
