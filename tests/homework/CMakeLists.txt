# homework/ tests against hand-derived answers: the Solution, its JSON and text (homework_tests),
# and the real `cglab homework` program (homework_cli_tests, which needs bin/cglab built).
find_package(glm REQUIRED)  # GLM's lookAt: the figure test's oracle for the view
cglab_test(homework_tests
  SOURCES homework_test.cpp homework_expected.cpp homework_figure_test.cpp
  DEPS cglab::homework glm::glm)
cglab_test(homework_cli_tests
  SOURCES homework_cli_test.cpp homework_expected.cpp
  DEPS cglab::homework)
add_dependencies(homework_cli_tests cglab)
# The homework lab: its model without GL, and its picture through the real `cglab shot` (the
# docked panel's layout rule compiled in, as app_panel_tests does).
cglab_test(homework_lab_tests
  SOURCES homework_lab_model_test.cpp homework_lab_shot_test.cpp ${PROJECT_SOURCE_DIR}/src/app/docked_panel.cpp
  DEPS cglab::homework_view glm::glm)
target_include_directories(homework_lab_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(homework_lab_tests cglab)
