# Fig. 7.2 (notes § 7.4): rotations about axes v in the xy plane; points of
# one colour are the same rotation. Left: [theta, v] on the cylinder of
# radius 1, theta in (-pi, pi]; opposite points of the top rim are one
# rotation, the top rim is glued to the bottom rim, and the middle circle is
# the identity. Middle: [theta, theta v] on the double cone, and the Euler
# vectors theta v on the red disc of radius pi, whose opposite boundary
# points are one rotation. Right: unit quaternions: both halves of the cone
# land on the upper (blue) hemisphere; the lower (green) one holds -q, the
# same rotation as q.
figure: {width: a4-article, height: 5.3 cm, dpi: 300, style: {label: 10}}
panels:
  - tag: '(a)'
    width: 0.8  # a tall cylinder: a narrower panel
    camera: {elevation: 16, azimuth: -60, fit: content, fov: 36}
    draw:
      - rotation_space: {diagram: cylinder, samples: 8}
  - tag: '(b)'
    camera: {elevation: 22, azimuth: -60, fit: content, fov: 38}
    draw:
      - rotation_space: {diagram: disc, samples: 8}
  - tag: '(c)'
    camera: {elevation: 22, azimuth: -60, fit: content, fov: 34}
    draw:
      - rotation_space: {diagram: sphere, samples: 8}
