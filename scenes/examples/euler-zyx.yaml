# Z-Y'-X'' Euler angles (intrinsic zyx: yaw psi, pitch theta, roll phi), written with
# the defaults a lecturer starts from: each panel framed by what it draws
# (fit: content), labels placed automatically. Each panel shows the frame
# before (faint) and after one rotation about the moving axis.
figure: {size: ["15 cm", "6 cm"], dpi: 200}
camera: {elevation: 20, azimuth: -55, fov: 28, fit: content}
let:
  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
  R1: {rotation: {euler: [40 deg, 0, 0], order: zyx}}
  R2: {rotation: {euler: [40 deg, 30 deg, 0], order: zyx}}
  R3: {rotation: {euler: [40 deg, 30 deg, 25 deg], order: zyx}}
panels:
  - tag: '(a)'
    draw:
      - frame: F
        color: grey
        opacity: 0.4
        labels: [x, y, z]
      - frame: {origin: [0, 0, 0], basis: [R1.matrix * ex, R1.matrix * ey, R1.matrix * ez]}
        color: blue
        labels: ["x'", "y'", "z'"]
      - arc: {center: origin, axis: ez, from: ex, angle: 40 deg, radius: 0.75}
        label: '\psi'
  - tag: '(b)'
    draw:
      - frame: {origin: [0, 0, 0], basis: [R1.matrix * ex, R1.matrix * ey, R1.matrix * ez]}
        color: blue
        opacity: 0.4
        labels: ["x'", "y'", "z'"]
      - frame: {origin: [0, 0, 0], basis: [R2.matrix * ex, R2.matrix * ey, R2.matrix * ez]}
        color: red
        labels: ["x''", "y''", "z''"]
      - arc: {center: origin, axis: R1.matrix * ey, from: R1.matrix * ex, angle: 30 deg, radius: 0.75}
        label: '\theta'
  - tag: '(c)'
    draw:
      - frame: {origin: [0, 0, 0], basis: [R2.matrix * ex, R2.matrix * ey, R2.matrix * ez]}
        color: red
        opacity: 0.4
        labels: ["x''", "y''", "z''"]
      - frame: {origin: [0, 0, 0], basis: [R3.matrix * ex, R3.matrix * ey, R3.matrix * ez]}
        color: green
        labels: ["x'''", "y'''", "z'''"]
      - arc: {center: origin, axis: R2.matrix * ex, from: R2.matrix * ey, angle: 25 deg, radius: 0.75}
        label: '\phi'
