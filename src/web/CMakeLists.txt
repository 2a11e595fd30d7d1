# web/ — the page: the web front-end in place of app/main.cpp, with the app files that
# drive a lab the same way everywhere (registry, --set/--input/replay, the docked panel, arguments).
set(CGLAB_WEB_APP_SOURCES
  ${PROJECT_SOURCE_DIR}/src/app/args.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_registry.cpp
  ${PROJECT_SOURCE_DIR}/src/app/lab_session.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_host.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_shell.cpp
  ${PROJECT_SOURCE_DIR}/src/app/docked_panel.cpp ${PROJECT_SOURCE_DIR}/src/app/launcher_input.cpp
  ${PROJECT_SOURCE_DIR}/src/app/student_choice.cpp)
add_executable(cglab web_main.cpp web_shell.cpp ${CGLAB_WEB_APP_SOURCES})
target_link_libraries(cglab PRIVATE cglab::lab_views Threads::Threads)
target_include_directories(cglab PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(cglab PRIVATE CGLAB_VERSION="${PROJECT_VERSION}")
cglab_target_options(cglab)
# build-web/cglab.js + cglab.wasm (+ cglab.worker.js, cglab.data) beside index.html; the shipped
# assets and scenes are preloaded where the data rule looks (PREFIX/share/cglab, PREFIX=/cglab).
set_target_properties(cglab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} SUFFIX ".js")
set(CGLAB_WEB_DATA_DIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/cglab)
target_link_options(cglab PRIVATE
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=268435456 -sEXIT_RUNTIME=0 -sENVIRONMENT=web,worker
  -sEXPORTED_RUNTIME_METHODS=callMain -sINVOKE_RUN=0
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/assets@${CGLAB_WEB_DATA_DIR}/assets"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/scenes@${CGLAB_WEB_DATA_DIR}/scenes")
if(CGLAB_WEB_THREADS)
  # Workers ready before main (the app's one thread pool, up to one per core, with room to spare) start
  # without waiting for the page's event loop, which a blocked main thread never returns to.
  target_link_options(cglab PRIVATE -sPTHREAD_POOL_SIZE=2*navigator.hardwareConcurrency)
endif()
configure_file(index.html ${CMAKE_BINARY_DIR}/index.html COPYONLY)
