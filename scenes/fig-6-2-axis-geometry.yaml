# Fig. 6.2: the axis of motion a of m(x) = R x + o' (notes § 29-31) is
# parallel to the rotation axis r and meets the plane sigma through O
# perpendicular to r at P. P is rotated in sigma to P' and translated by o'
# to P'' on a; o' = o'_r + o'_sigma, along r and in sigma.
figure: {width: a4-article, dpi: 300}
camera: {elevation: 20, azimuth: -35, fit: content, fov: 30}
let:
  m: {motion: {rotation: {axis: [0, 0, 1], angle: 80 deg}, translation: [1.6, 0.4, 1.2]}}
  a: {axis_of_motion: m}
draw:
  - axis_of_motion: a
