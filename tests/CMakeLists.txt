# Tests mirror src/: tests/NAME/ holds the tests of src/NAME/, each folder with its CMakeLists.txt
# calling cglab_test(...).
foreach(dir core homework gl app raster rotations helicopter flight raytrace particles splat curves spd labs robustness layering)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
