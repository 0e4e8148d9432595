<?xml version="1.0"?>
<opencv_storage>
<K type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt><data>500 0 320 0 500 240 0 0 1</data></K>
<D>0.1 0 0 0</D>
</opencv_storage>
