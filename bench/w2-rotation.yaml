# W2 of docs/workloads.md as a scene: 120 frames at 1280x720 of a frame
# rotating by theta_k = 2 pi k / 120 about v = (1,1,1)/sqrt(3) (Rodrigues,
# eq. 7.17), over the fixed grey frame, with the dashed rotation axis.
figure: {size: [1280, 720], dpi: 150}
camera: {target: [0, 0, 0], elevation: 20, azimuth: -40, distance: 7, fov: 22}
animate: {frames: 120, fps: 30, loop: true, params: {theta: {from: 0, to: 2*pi}}}
let:
  v: {vector: 'normalize([1, 1, 1])'}
  R: {rotation: {axis: v, angle: theta}}
draw:
  - vector: 1.3 * ex
    style: cone
    color: '#888888'
    width: 0.8
  - vector: 1.3 * ey
    style: cone
    color: '#888888'
    width: 0.8
  - vector: 1.3 * ez
    style: cone
    color: '#888888'
    width: 0.8
  - vector: R.matrix * ex
    style: cone
    color: '#d62728'
    width: 1.8
  - vector: R.matrix * ey
    style: cone
    color: '#2ca02c'
    width: 1.8
  - vector: R.matrix * ez
    style: cone
    color: '#1f77b4'
    width: 1.8
  - segment: [-1.6 * v, 1.6 * v]
    dashed: true
    width: 0.72
