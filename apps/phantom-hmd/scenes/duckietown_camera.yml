%YAML:1.0
---
# The camera of tests/data/apriltag/duckietown/test_image_multiple_01.png: K from
# ../shared/data/MANIFEST.md; the photo is already undistorted, so the distortion is zero.
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 338.5633, 0., 336.4550, 0., 338.9393, 230.4870, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
