# Shared build settings: warnings as errors on our own code only, and the sanitizer switch.
set(CGLAB_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
# The libFuzzer build (CGLAB_FUZZ, fuzz/) sanitizes every cglab target like the asan preset unless
# CGLAB_SANITIZE names others, and instruments it for libFuzzer's coverage feedback.
if(CGLAB_FUZZ AND NOT CGLAB_SANITIZE)
  set(CGLAB_SANITIZE "address,undefined")
endif()

function(cglab_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  # GCC 12 reports false -Wrestrict errors inside libstdc++'s std::string operator+ at -O3
  # (GCC bug 105329); the warning stays on for clang.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(CGLAB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${CGLAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${CGLAB_SANITIZE})
  endif()
  if(CGLAB_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# cglab_library(NAME SOURCES... [DEPS ...]) — a static library under src/NAME, included as "NAME/file.h".
function(cglab_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cglab_${name} STATIC ${ARG_SOURCES})
  add_library(cglab::${name} ALIAS cglab_${name})
  target_include_directories(cglab_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(cglab_${name} PUBLIC ${ARG_DEPS})
  cglab_target_options(cglab_${name})
endfunction()

# cglab_test(NAME SOURCES... [DEPS ...]) — one GoogleTest executable registered with CTest.
function(cglab_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CGLAB_BINARY="$<TARGET_FILE_DIR:${name}>/cglab")
  cglab_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
