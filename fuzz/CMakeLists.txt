# fuzz/ — libFuzzer targets for every reader of untrusted input (docs/hardening.md).
# Configured by the `fuzz` preset (clang 14, CGLAB_FUZZ=ON): cmake/cglab.cmake then builds every
# cglab library with -fsanitize=fuzzer-no-link,address,undefined, and each target here links
# libFuzzer's driver. `fuzz_all` builds them all; scripts/fuzz-smoke.sh runs each briefly.
add_custom_target(fuzz_all)

# cglab_fuzzer(NAME SOURCES... DEPS...) — executable fuzz_NAME, seeds in fuzz/corpus/NAME/.
function(cglab_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  cglab_target_options(fuzz_${name})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

cglab_fuzzer(image SOURCES fuzz_image.cpp stb_image_instrumented.c DEPS cglab::core)
# Third-party code: compiled with our sanitizers, but not held to our warning flags, nor to two
# UBSan checks that an empty IDAT chunk trips in stb_image: `idata + 0` and memcpy(idata, src, 0)
# on a still-null buffer (stb_image.h:5130 and 1663; formally undefined in C, harmless), which
# would stop every run. ASan and the other UBSan checks stay on for it.
set_source_files_properties(stb_image_instrumented.c PROPERTIES COMPILE_OPTIONS "-w;-Wno-error;-fno-sanitize=pointer-overflow,nonnull-attribute")
cglab_fuzzer(text_input SOURCES fuzz_text_input.cpp DEPS cglab::core)
cglab_fuzzer(controls SOURCES fuzz_controls.cpp DEPS cglab::core)
# lab_session.cpp also holds the headless frame loop, hence cglab::gl, and finds the students'
# runner for --student, hence cglab::exercise (neither is called here).
cglab_fuzzer(replay
  SOURCES fuzz_replay.cpp lab_registry_without_labs.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_session.cpp ${PROJECT_SOURCE_DIR}/src/app/args.cpp
  DEPS cglab::core cglab::gl cglab::exercise)
if(TARGET cglab::raytrace)
  cglab_fuzzer(scene SOURCES fuzz_scene.cpp DEPS cglab::raytrace)
  cglab_fuzzer(nff SOURCES fuzz_nff.cpp DEPS cglab::raytrace)
endif()
if(TARGET cglab::curves)
  cglab_fuzzer(curve SOURCES fuzz_curve.cpp DEPS cglab::curves)
  cglab_fuzzer(curve_sampling SOURCES fuzz_curve_sampling.cpp DEPS cglab::curves)
endif()
if(TARGET cglab::particles)
  cglab_fuzzer(particle_config SOURCES fuzz_particle_config.cpp DEPS cglab::particles)
  cglab_fuzzer(particle_state SOURCES fuzz_particle_state.cpp DEPS cglab::particles)
  cglab_fuzzer(particle_simulation SOURCES fuzz_particle_simulation.cpp DEPS cglab::particles)
endif()
