# W3 of docs/workloads.md as a scene: 2000 rotation axes from
# bench/w3_points.csv on a translucent unit sphere, coloured by angle; the
# first 50 with their antipodes -p, joined through the centre.
figure: {size: [1600, 1200], dpi: 300}
camera: {target: [0, 0, 0], elevation: 20, azimuth: 35, distance: 7, fov: 24}
draw:
  - sphere: {center: origin, radius: 1}
    color: '#9ecae1'
    opacity: 0.25
  - csv_points: {file: w3_points.csv}
    radius: 0.72
    antipodes: 50
    line_color: '#555555'
    width: 0.24
