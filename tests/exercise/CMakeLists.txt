# The exercises and the grader (docs/exercises.md): students' libraries written in C from the
# spec — for every lab a correct one (BUG=0) and three with one mistake each (BUG=1..3) — and
# raster libraries that crash, hang, return NaN, exit or throw; each a shared library the tests grade.
set(CGLAB_STUDENT_DIR ${CMAKE_CURRENT_BINARY_DIR}/students)
set(CGLAB_STUDENT_LIBRARIES "")
function(cglab_student_library name source)
  add_library(${name} SHARED students/${source})
  target_compile_definitions(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(${name} PRIVATE m)
  set_target_properties(${name} PROPERTIES C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CGLAB_STUDENT_DIR})
endfunction()
foreach(lab raster rotations flight raytrace particles)
  foreach(bug 0 1 2 3)
    cglab_student_library(student_${lab}_${bug} ${lab}_student.c BUG=${bug})
    list(APPEND CGLAB_STUDENT_LIBRARIES student_${lab}_${bug})
  endforeach()
endforeach()
foreach(behavior 1 2 3 4)
  cglab_student_library(student_misbehaving_${behavior} misbehaving_student.c BEHAVIOR=${behavior})
  list(APPEND CGLAB_STUDENT_LIBRARIES student_misbehaving_${behavior})
endforeach()
cglab_student_library(student_misbehaving_5 throwing_student.cpp)
target_link_libraries(student_misbehaving_5 PRIVATE stdc++)
list(APPEND CGLAB_STUDENT_LIBRARIES student_misbehaving_5)

cglab_test(exercise_tests SOURCES exercise_test.cpp starter_test.cpp raster_lab_student_test.cpp rotations_lab_student_test.cpp
           particles_lab_student_test.cpp flight_lab_student_test.cpp raytrace_lab_student_test.cpp student_choice_test.cpp
           DEPS cglab::exercise cglab::raster_model cglab::rotations_model cglab::particles_model cglab::flight_model cglab::raytrace_model cglab_app_shared)
target_compile_definitions(exercise_tests PRIVATE CGLAB_STUDENT_DIR="${CGLAB_STUDENT_DIR}"
  CGLAB_CMAKE_COMMAND="${CMAKE_COMMAND}" CGLAB_BUILD_DIR="${CMAKE_BINARY_DIR}"
  CGLAB_RUNNER="$<TARGET_FILE:cglab-exercise-runner>")
add_dependencies(exercise_tests cglab cglab-exercise-runner ${CGLAB_STUDENT_LIBRARIES})
