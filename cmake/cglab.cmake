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

# cglab_expose(TARGET SCOPE [HEADERS file...]) — gives TARGET an include folder of its own that
# holds only its source folder (or only the listed headers of it), under its path below src/: a
# file can then include "x/..." only from a library it links, directly or through a library that
# links it publicly. A wrong include fails to compile; scripts/check-layers.sh
# adds the rules a compiler cannot see (no GL in logic libraries, link only what you include).
function(cglab_expose target scope)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  file(REMOVE_RECURSE ${root})
  if(ARG_HEADERS)
    foreach(header IN LISTS ARG_HEADERS)
      get_filename_component(parent ${root}/${folder}/${header} DIRECTORY)
      file(MAKE_DIRECTORY ${parent})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${header} ${root}/${folder}/${header} SYMBOLIC)
    endforeach()
  else()
    get_filename_component(parent ${root}/${folder} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${root})
endfunction()

# cglab_library(NAME SOURCES... [DEPS ...] [HEADERS ...]) — a static library in its folder under
# src/, included as "FOLDER/file.h"; it exposes only its own headers (all of its folder, or HEADERS).
function(cglab_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;HEADERS" ${ARGN})
  add_library(cglab_${name} STATIC ${ARG_SOURCES})
  add_library(cglab::${name} ALIAS cglab_${name})
  cglab_expose(cglab_${name} PUBLIC HEADERS ${ARG_HEADERS})
  target_link_libraries(cglab_${name} PUBLIC ${ARG_DEPS})
  cglab_target_options(cglab_${name})
endfunction()

# cglab_test(NAME SOURCES... [DEPS ...]) — one GoogleTest executable registered with CTest.
# cglab_test(NAME SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT SECONDS]): a GoogleTest program whose
# tests CTest lists one by one; LABELS and TIMEOUT go to each of them (`ctest -LE long` skips the
# long ones).
function(cglab_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CGLAB_BINARY="$<TARGET_FILE_DIR:${name}>/cglab")
  cglab_target_options(${name})
  set(properties "")
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# cglab_embed_files(OUTPUT NAME=FILE...) — generates OUTPUT, a source file that defines for each
# pair `std::span<const unsigned char> cglab::NAME()` holding FILE's bytes (fonts the binary and
# the page must carry with them). CMake re-runs when a FILE changes; OUTPUT is rewritten only when
# its content changes.
function(cglab_embed_files output)
  set(definitions "")
  foreach(pair IN LISTS ARGN)
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 0 name)
    list(GET parts 1 path)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    file(READ ${path} hex HEX)
    string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
    string(APPEND definitions "namespace {\nconst unsigned char k_${name}[] = {${bytes}};\n}  // namespace\n"
                              "std::span<const unsigned char> ${name}() { return k_${name}; }\n")
  endforeach()
  file(WRITE ${output}.new "// Generated by cglab_embed_files (cmake/cglab.cmake): do not edit.\n#include <span>\n"
                           "namespace cglab {\n${definitions}}  // namespace cglab\n")
  file(COPY_FILE ${output}.new ${output} ONLY_IF_DIFFERENT)
  file(REMOVE ${output}.new)
endfunction()
