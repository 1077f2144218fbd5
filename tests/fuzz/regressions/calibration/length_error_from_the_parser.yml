%YAML:1.0
---
nframes: 13
image_width: 640
image_height: 480
board_width: 9
board_height: 6
squere_size: 2.5000000372529030e-02
aspectRatio:% 1.
flags: emcra2
a_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   :td d
   data: [ 5.3591573396163199e+02, 0., 3.4228315473308373e+02, 0.,
      9999999999999999999999999999999999999999999901, -3.85pencv-matrix"><rows>1</rows><cols>4</cols><dt>d</dt>
<data>-0.26 -0.04 0.0018 -0.0003</data></   data: [ 2.92911e-01, 1.59574091e-01, 1.79683909e-01, 2.3e-00 ]distortion_coefficients>
</open
cv_storage>
