# The lecture style: one palette and one set of sizes for every figure of the
# notes, so they look like one family. A scene overrides a value with
# `figure: {style: {label: 10}}`. Sizes are in points (1/72 inch) and follow
# the figure's dpi. Embedded into geofig at build time.
label: 11          # the em of labels
halo: 1.6          # the white halo around labels
stroke: 0.8        # lines, segments, polylines
arrow: 1.1         # the shaft of flat arrows (cone arrows: 2.6 times as thick)
head_length: 7.5   # arrowheads
head_width: 4.8
palette:
  black: '#000000'
  blue: '#1f5fbf'
  red: '#d6402b'
  green: '#2a9d3c'
  orange: '#e08a1e'
  purple: '#7b3fa0'
  grey: '#888888'
  gray: '#888888'
  lightblue: '#6fa8dc'
  sky: '#9ecae1'
  sand: '#f2d39b'
  white: '#ffffff'
  teal: '#1b8a8a'
  brown: '#8c5a2b'
