# Fig. 4.1 (notes § 21-22): a rigid body with its frame (O, beta), and the
# body moved by (R, o') with its frame (O', beta'). The point X has position
# vector x from O and x' from O' (alias: x_beta = R x'_beta' + o'_beta,
# eq. 4.4); moving X with the body gives Y (alibi: y_beta = R x_beta + o'_beta,
# eq. 4.7). The body is the mesh scenes/meshes/bracket.obj.
figure: {width: a4-article, dpi: 300, crop: content}  # the wide view fitted, the band above and below cut
camera: {elevation: 26, azimuth: -64, fit: content, fov: 30}
let:
  m: {motion: {rotation: {axis: [0.15, 0.2, 1], angle: 55 deg}, translation: [2.4, 1.0, 0.35]}}
  X: {point: [0.9, 0.25, 0.55]}
  Y: {moved: {point: X, by: m, as: alibi}}
draw:
  - mesh: {file: meshes/bracket.obj}
    color: sand
  - mesh: {file: meshes/bracket.obj, motion: m}
    color: sand
  - vector: ex
    color: blue
    label: {text: '\vec{b}_1', placement: below}  # on the front face by its hidden tip: to the right of it runs the face's edge
  - vector: ey
    color: blue
    label: '\vec{b}_2'
  - vector: ez
    color: blue
    label: '\vec{b}_3'
  - vector: m.b1_prime
    at: m.o_prime
    color: red
    label: "\\vec{b}'_1"
  - vector: m.b2_prime
    at: m.o_prime
    color: red
    label: "\\vec{b}'_2"
  - vector: m.b3_prime
    at: m.o_prime
    color: red
    label: "\\vec{b}'_3"
  - vector: m.o_prime
    color: black
    label_at: middle
    label: {text: "\\vec{o}'", placement: below_right}
  - vector: X
    color: blue
    hidden: faded
    label_at: middle
    label: {text: '\vec{x}', placement: above_left}
  - arrow: {from: m.o_prime, to: X}
    color: red
    hidden: faded
    label_at: middle
    label: {text: "\\vec{x}'", placement: below}
  - point: origin
    label: {text: 'O', placement: below_left}
  - point: m.o_prime
    label: {text: "O'", placement: below}
  - point: X
    hidden: on_top
    label: {text: 'X', placement: above}
  - point: Y
    hidden: on_top
    label: {text: 'Y', placement: above}
  - label: '\beta'
    at: [-0.2, -0.2, 0.9]
    color: blue
    placement: left
  - label: "\\beta'"
    at: m.o_prime + 0.9 * m.b3_prime + 0.5 * m.b2_prime
    color: red
    placement: left
