%YAML:1.0
image_size: [ 640, 480 ]
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
dist_coeffs: !!opencv-matrix
   rows: 8
   cols: 1
   dt: d
   data: [ 0.1, -0.2, 0., 0., 0.05, 0.01, 0., 0. ]
