<?xml version="1.0"?>
<opencv_storage>
<camera_matrix>1 2 3</camera_matrix>
</opencv_storage>
