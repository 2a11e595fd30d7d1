# app/ — main, command line, launcher window, shot, bench, homework. Subcommands live one per file
# in commands/ and are listed in command_registry.cpp.
file(GLOB CGLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(cglab ${CGLAB_APP_SOURCES})
target_link_libraries(cglab PRIVATE cglab::labs Threads::Threads)
target_link_libraries(cglab PRIVATE cglab::homework)  # `cglab homework` (no lab front-end to bring it in)
target_link_libraries(cglab PRIVATE cglab::spd)  # `cglab spd` and the SPD rows of `cglab bench raytrace`
cglab_expose(cglab PRIVATE)  # its own app/ headers; everything else through the libraries it links
target_compile_definitions(cglab PRIVATE CGLAB_VERSION="${PROJECT_VERSION}")
cglab_target_options(cglab)
if(TARGET benchmark::benchmark)
  target_link_libraries(cglab PRIVATE benchmark::benchmark)
endif()
# Embree 3 is a benchmark peer of `cglab bench raytrace` only; the renderer never links it.
find_package(embree 3 QUIET)
if(TARGET embree)
  target_link_libraries(cglab PRIVATE embree)
  target_compile_definitions(cglab PRIVATE CGLAB_HAVE_EMBREE=1)
endif()
install(TARGETS cglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
