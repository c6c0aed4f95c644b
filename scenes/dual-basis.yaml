# The dual basis of a non-orthogonal basis (notes § 13, eq. 2.79): each dual
# vector b*_i is perpendicular to the plane of the other two basis vectors,
# and b*_i . b_i = 1. The right-angle marks show b*_3 perpendicular to b_1
# and b_2, which span the translucent plane.
figure: {width: a4-article, dpi: 300}
camera: {elevation: 16, azimuth: 132, fit: content, fov: 28}
let:
  beta: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}
  beta_star: {dual_of: beta}
draw:
  - plane: {span: [beta.b1, beta.b2]}
    opacity: 0.25
  - basis: beta
    style: cone
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2', '\vec{b}_3']
  - basis: beta_star
    style: cone
    color: red
    labels: ['\vec{b}^*_1', '\vec{b}^*_2', '\vec{b}^*_3']
  - right_angle: {between: [beta_star.b3, beta.b1], size: 0.2}
  - right_angle: {between: [beta_star.b3, beta.b2], size: 0.2}
  - point: origin
    label: {text: 'o', placement: below_left}
