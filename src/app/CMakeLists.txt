# app/ — main, command line, launcher window, shot, bench, homework. Subcommands live one per file
# in commands/ and are listed in command_registry.cpp.
file(GLOB CGLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
# What cglab and cglab-bench (bench/CMakeLists.txt) share is compiled once: the argument parser,
# the lab registry and sessions, and the lab host (with the docked panel it draws) that every frame
# of a lab — the window's, shot's, the benches' — goes through. Each program adds main.cpp and its
# own command table (command_registry.cpp, bench_registry.cpp).
set(CGLAB_APP_SHARED_SOURCES args.cpp lab_session.cpp lab_registry.cpp lab_host.cpp docked_panel.cpp student_choice.cpp)
list(TRANSFORM CGLAB_APP_SHARED_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE shared_paths)
list(REMOVE_ITEM CGLAB_APP_SOURCES ${shared_paths})
add_library(cglab_app_shared STATIC ${CGLAB_APP_SHARED_SOURCES})
target_link_libraries(cglab_app_shared PUBLIC cglab::lab_views cglab::exercise Threads::Threads)
cglab_expose(cglab_app_shared PUBLIC)
cglab_target_options(cglab_app_shared)
# cglab_embed_about(OUTPUT LABS_DIR): generates OUTPUT, the lab_about() table (app/lab_about.h)
# holding the text of every LABS_DIR/<lab>/about.md. CMake re-runs when one of them changes or
# one is added (the glob is CONFIGURE_DEPENDS). Each line becomes an escaped string literal (not a
# raw one: a backslash ending a line would draw a compiler warning there).
function(cglab_embed_about output labs_dir)
  file(GLOB abouts CONFIGURE_DEPENDS ${labs_dir}/*/about.md)
  set(entries "")
  foreach(about ${abouts})
    get_filename_component(folder ${about} DIRECTORY)
    get_filename_component(lab ${folder} NAME)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${about})
    file(READ ${about} text HEX)
    # Byte by byte from hex, so that no character of the text means anything to CMake.
    string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" escaped "${text}")
    # Hex escapes run on while hex digits follow, so each byte is its own literal piece; a new
    # line of source after each newline byte keeps the generated file readable.
    string(REPLACE "\\x" "\"\"\\x" escaped "${escaped}")
    string(REPLACE "\\x0a" "\\x0a\"\n\"" escaped "${escaped}")
    string(APPEND entries "    {\"${lab}\", \"${escaped}\"},\n")
  endforeach()
  set(CGLAB_ABOUT_GLOB "${labs_dir}/*/about.md")
  set(CGLAB_ABOUT_ENTRIES "${entries}")
  configure_file(${PROJECT_SOURCE_DIR}/src/app/lab_about.cpp.in ${output} @ONLY)
endfunction()
cglab_embed_about(${CMAKE_CURRENT_BINARY_DIR}/lab_about.cpp ${PROJECT_SOURCE_DIR}/src/labs)
add_executable(cglab ${CGLAB_APP_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/lab_about.cpp)
target_link_libraries(cglab PRIVATE cglab_app_shared)
target_link_libraries(cglab PRIVATE cglab::homework)  # `cglab homework` (no lab front-end to bring it in)
target_link_libraries(cglab PRIVATE cglab::spd)  # `cglab spd`
target_link_libraries(cglab PRIVATE cglab::video)  # `cglab shot --video`
add_dependencies(cglab cglab-exercise-runner)  # the child process that runs students' libraries
cglab_expose(cglab PRIVATE)  # its own app/ headers; everything else through the libraries it links
target_compile_definitions(cglab PRIVATE CGLAB_VERSION="${PROJECT_VERSION}")
cglab_target_options(cglab)
install(TARGETS cglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

