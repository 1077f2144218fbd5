<?xml version="1.0"?>
<opencv_storage>
<image_width>640</image_width>
<image_height>480</image_height>
<M1 type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>
<data>534.8032684505131 0.0 335.6864320439489 0.0 534.8032684505131 240.66183054066337 0.0 0.0 1.0</data></M1>
<D1 type_id="opencv-matrix"><rows>1</rows><cols>5</cols><dt>d</dt>
<data>0.2958943955272433 -1.0354662043042675 0.0 0.0 0.0</data></D1>
<M2 type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>
<data>534.8032684505131 0.0 334.55744527912015 0.0 534.8032684505131 242.053245733766 0.0 0.0 1.0</data></M2>
<D2 type_id="opencv-matrix"><rows>1</rows><cols>5</cols><dt>d</dt>
<data>-0.16916358306948096 -0.11214173641213163 0.0 0.0 0.0</data></D2>
<R type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>
<data>1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0</data></R>
<T type_id="opencv-matrix"><rows>3</rows><cols>1</cols><dt>d</dt>
<data>-0.033 0.0001 0.0002</data></T>
</opencv_storage>
