# The app's own sources are compiled into the test too (lab_session, args), not through a library,
# since app/ is the top layer.
cglab_test(app_cli_tests
  SOURCES cli_test.cpp replay_test.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_session.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_registry.cpp
          ${PROJECT_SOURCE_DIR}/src/app/args.cpp
  DEPS cglab::labs)
target_include_directories(app_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(app_cli_tests cglab)
