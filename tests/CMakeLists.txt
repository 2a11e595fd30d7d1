# Tests mirror src/: tests/NAME/ holds the tests of src/NAME/, each folder with its CMakeLists.txt
# calling cglab_test(...); every such folder is added (support/ and web/ have none: shared test
# headers, and the browser tests that scripts/web.sh's build runs).
file(GLOB CGLAB_TEST_FOLDERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS CGLAB_TEST_FOLDERS)
  get_filename_component(folder ${list_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
