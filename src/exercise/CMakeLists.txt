# exercise/ — the students' side (docs/exercises.md): the C interface include/cglab/exercise.h,
# the child process that runs a student's library (cglab-exercise-runner), the grader's
# batteries against cglab's references, and the starter project. No GL.
cglab_library(exercise
  SOURCES exercise_catalog.cpp wire.cpp student_library.cpp grader.cpp grade_raster.cpp raster_exercise.cpp grade_rotations.cpp rotations_exercise.cpp
          grade_flight.cpp grade_raytrace.cpp raytrace_exercise.cpp grade_particles.cpp starter.cpp
  DEPS cglab::core cglab::raster cglab::rotations cglab::flight cglab::raytrace cglab::particles cglab::curves)
target_include_directories(cglab_exercise PUBLIC ${PROJECT_SOURCE_DIR}/include)

# The child process: small, no GL, started by fork + exec so that the student's code never runs
# inside cglab.
add_executable(cglab-exercise-runner runner_main.cpp exercise_catalog.cpp wire.cpp)
target_link_libraries(cglab-exercise-runner PRIVATE cglab::core ${CMAKE_DL_LIBS})
target_include_directories(cglab-exercise-runner PRIVATE ${PROJECT_SOURCE_DIR}/include)
cglab_expose(cglab-exercise-runner PRIVATE)
cglab_target_options(cglab-exercise-runner)
install(TARGETS cglab-exercise-runner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The SDK: the header (include/cglab/ and share/cglab/sdk/include/cglab/) and a package config
# (lib/cmake/cglab/), laid out the same in the build folder, so that
# `-DCMAKE_PREFIX_PATH=<build folder or install prefix>` finds it either way.
set(CGLAB_SDK_CONFIG_DIR lib/cmake/cglab)
include(CMakePackageConfigHelpers)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cglabConfig.cmake ${CMAKE_BINARY_DIR}/${CGLAB_SDK_CONFIG_DIR}/cglabConfig.cmake COPYONLY)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/${CGLAB_SDK_CONFIG_DIR}/cglabConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/cglab/sdk/include)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/cglab ${CMAKE_BINARY_DIR}/share/cglab/sdk/include/cglab SYMBOLIC)
install(FILES ${PROJECT_SOURCE_DIR}/include/cglab/exercise.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cglab)
install(FILES ${PROJECT_SOURCE_DIR}/include/cglab/exercise.h DESTINATION ${CMAKE_INSTALL_DATADIR}/cglab/sdk/include/cglab)
install(FILES ${CMAKE_BINARY_DIR}/${CGLAB_SDK_CONFIG_DIR}/cglabConfig.cmake
              ${CMAKE_BINARY_DIR}/${CGLAB_SDK_CONFIG_DIR}/cglabConfigVersion.cmake
        DESTINATION ${CGLAB_SDK_CONFIG_DIR})
