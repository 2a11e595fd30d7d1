# rotations/ — Assignment 2's four orientation schemes (Euler angles, local matrix, world matrix,
# quaternion) and the GL calls each needs; no GL here.
cglab_library(rotations
  SOURCES rotation_input.cpp gl_call.cpp euler_orientation.cpp matrix_orientation.cpp
          quaternion_orientation.cpp helicopter_fleet.cpp
  DEPS cglab::core)
