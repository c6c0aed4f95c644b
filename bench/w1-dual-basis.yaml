# W1 of docs/workloads.md as a scene: the basis b1=(1,0,0), b2=(1,1,0),
# b3=(0,1,1) and its dual (eq. 2.79), cone arrows of the workload's sizes,
# the translucent patch spanned by b1 and b2, six math labels.
figure: {size: [1600, 1200], dpi: 300, style: {label: 14}}
camera: {target: [0.8, 0.2, 0.6], elevation: 20, azimuth: -50, distance: 7, fov: 24}
let:
  B: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}
  D: {dual_of: B}
draw:
  - plane: {span: [B.b1, B.b2]}
    color: '#6fa8dc'
    opacity: 0.35
  - basis: B
    style: cone
    color: '#1f5fbf'
    labels: ['b_1', 'b_2', 'b_3']
  - basis: D
    style: cone
    color: '#d6402b'
    labels: ['b^*_1', 'b^*_2', 'b^*_3']
