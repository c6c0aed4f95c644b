# The strings of docs/typeset-reference.tex, set by geofig's typesetter, to
# compare with TeX's rendering (docs/typeset-reference-tex.png) by eye:
#   geofig render docs/typeset-geofig.yaml -o docs
figure: {size: [2000, 300], dpi: 300, style: {label: 12}}
camera: {projection: orthographic, target: [3.3, 0], height: 1.0}
draw:
  - {label: '\vec{b}''_1', at: [0, 0.22], placement: right}
  - {label: '\vec{o}''_\sigma', at: [0.6, 0.22], placement: right}
  - {label: "P''", at: [1.2, 0.22], placement: right}
  - {label: 'A_{(o,x)}', at: [1.8, 0.22], placement: right}
  - {label: '\vec{x}\oplus\vec{y}', at: [2.7, 0.22], placement: right}
  - {label: 'x_1\vec{b}_1', at: [3.75, 0.22], placement: right}
  - {label: '\beta^*', at: [4.55, 0.22], placement: right}
  - {label: '\vec{x}_\beta', at: [5.2, 0.22], placement: right}
  - {label: '\vec{v}\times\vec{x}', at: [0, -0.22], placement: right}
  - {label: 'a_{21}', at: [0.9, -0.22], placement: right}
  - {label: '\vec{x}_\parallel', at: [1.5, -0.22], placement: right}
  - {label: '\vec{x}_\perp', at: [2.1, -0.22], placement: right}
  - {label: 'x^{y^{z}}_{i_j}', at: [2.7, -0.22], placement: right}
  - {label: '\mathbb{R}^3', at: [3.3, -0.22], placement: right}
  - {label: '\cos\theta = \frac{1}{2}(\mathrm{tr}\,\mathbf{R} - 1)', at: [4.0, -0.22], placement: right}
