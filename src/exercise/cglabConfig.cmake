# find_package(cglab): cglab's exercise SDK (docs/exercises.md). The same file serves an
# installed prefix (PREFIX/lib/cmake/cglab/) and a build folder (BUILD/lib/cmake/cglab/).
#   cglab::exercise              the header <cglab/exercise.h>
#   cglab_add_exercise(NAME SRC...)  one shared library of a student's exercises
#   CGLAB_EXECUTABLE             PREFIX/bin/cglab
get_filename_component(_cglab_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
set(CGLAB_SDK_INCLUDE_DIR "${_cglab_prefix}/share/cglab/sdk/include")
set(CGLAB_EXECUTABLE "${_cglab_prefix}/bin/cglab")
if(NOT EXISTS "${CGLAB_SDK_INCLUDE_DIR}/cglab/exercise.h")
  set(cglab_FOUND FALSE)
  set(cglab_NOT_FOUND_MESSAGE "no cglab/exercise.h under ${CGLAB_SDK_INCLUDE_DIR}")
  return()
endif()
if(NOT TARGET cglab::exercise)
  add_library(cglab::exercise INTERFACE IMPORTED)
  set_target_properties(cglab::exercise PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CGLAB_SDK_INCLUDE_DIR}")
endif()
function(cglab_add_exercise name)
  add_library(${name} SHARED ${ARGN})
  target_link_libraries(${name} PRIVATE cglab::exercise)
  # Only the table functions (CGLAB_EXPORT) are visible: helpers of the student stay private.
  set_target_properties(${name} PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden)
  if(UNIX)
    target_link_libraries(${name} PRIVATE m)
  endif()
endfunction()
