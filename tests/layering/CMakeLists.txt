# The layering of docs/architecture.md checked on every include under src/ (scripts/check-layers.sh),
# and the checker itself on a fixture tree with each rule planted once.
add_test(NAME Layering.IncludesFollowTheLayers
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Layering.CheckerCatchesEveryRule
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.sh ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
set_tests_properties(Layering.CheckerCatchesEveryRule PROPERTIES TIMEOUT 600)
