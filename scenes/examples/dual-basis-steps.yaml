# The dual basis revealed on five slides (notes § 13, eq. 2.79), one page of
# one PDF per step, every step framed alike: 1 the basis b1, b2, b3; 2 the
# plane of b1 and b2; 3 b*_3, perpendicular to that plane (the right-angle
# marks); 4 b*_1 and b*_2; 5 the basis drawn faint, as flat line art, so the
# dual basis stands out. The plane is stronger in the step it appears in.
figure: {size: [1600, 1200], dpi: 300, steps: 5}
camera: {elevation: 16, azimuth: 132, fit: content, fov: 28}
let:
  beta: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}
  beta_star: {dual_of: beta}
draw:
  - point: origin
    label: {text: 'o', placement: below_left}
  - basis: beta
    style: cone
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2', '\vec{b}_3']
    show: -4
  - basis: beta
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2', '\vec{b}_3']
    opacity: 0.4
    show: 5
  - plane: {span: [beta.b1, beta.b2]}
    opacity: 'if(step == 2, 0.4, 0.25)'
    show: 2-
  - vector: beta_star.b3
    style: cone
    color: red
    label: '\vec{b}^*_3'
    show: 3
  - basis: beta_star
    style: cone
    color: red
    labels: ['\vec{b}^*_1', '\vec{b}^*_2', '\vec{b}^*_3']
    show: 4-
  - right_angle: {between: [beta_star.b3, beta.b1], size: 0.2}
    show: 3-
  - right_angle: {between: [beta_star.b3, beta.b2], size: 0.2}
    show: 3-
