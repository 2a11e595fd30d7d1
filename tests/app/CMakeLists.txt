# The app's shared part (lab_session, lab_registry, args: cglab_app_shared) is linked as the programs link it.
cglab_test(app_cli_tests SOURCES cli_test.cpp replay_test.cpp recording_test.cpp video_cli_test.cpp panel_failure_test.cpp DEPS cglab_app_shared)
target_include_directories(app_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(app_cli_tests cglab)
# Installation and the data search path: runs `cmake --install` of this build tree.
cglab_test(app_install_tests SOURCES install_test.cpp)
target_compile_definitions(app_install_tests PRIVATE CGLAB_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(app_install_tests cglab)
# The real window under Xvfb, driven with xdotool (skips without them); minutes, so labelled long.
cglab_test(app_window_tests SOURCES window_keys_test.cpp DEPS cglab::core LABELS window long TIMEOUT 900)
add_dependencies(app_window_tests cglab)
# Recordings replay to what the user did, for every lab: random sessions through the headless lab
# host, and every action and parameter once, replayed by `cglab shot --replay`.
cglab_test(app_recording_tests SOURCES recording_property_test.cpp DEPS cglab_app_shared LABELS long TIMEOUT 900)
add_dependencies(app_recording_tests cglab)
# Command-line conventions: usage errors, suggestions, option spellings.
cglab_test(app_usage_tests SOURCES usage_test.cpp)
add_dependencies(app_usage_tests cglab)
# `shot --panel`: the docked ImGui panel rendered headlessly (docked_panel.cpp compiled in for the layout rule).
cglab_test(app_panel_tests SOURCES panel_shot_test.cpp panel_click_test.cpp ${PROJECT_SOURCE_DIR}/src/app/docked_panel.cpp DEPS cglab::labs)
target_include_directories(app_panel_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(app_panel_tests cglab)
# The about.md embedding (app/lab_about.h) on fixture labs: alpha (quotes, delimiters, CMake syntax),
# beta (longer than one literal piece), gamma (none).
cglab_embed_about(${CMAKE_CURRENT_BINARY_DIR}/fixture_lab_about.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/labs)
cglab_test(app_about_tests SOURCES about_test.cpp ${CMAKE_CURRENT_BINARY_DIR}/fixture_lab_about.cpp)
target_include_directories(app_about_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(app_about_tests PRIVATE CGLAB_FIXTURE_LABS="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/labs")
# The launcher's keyboard, shared by the window and the page (app/launcher_input.cpp compiled in).
cglab_test(app_launcher_tests SOURCES launcher_input_test.cpp ${PROJECT_SOURCE_DIR}/src/app/launcher_input.cpp)
target_include_directories(app_launcher_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The labs' status lines: counts agree with their nouns in number.
cglab_test(app_status_tests SOURCES status_number_test.cpp DEPS cglab_app_shared)
target_include_directories(app_status_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The window's layout at five sizes, every lab and teaching window: the shell the window runs
# (lab_shell.cpp, with the launcher's keys and the about pages it draws) headless, no renderer.
cglab_test(app_layout_tests SOURCES layout_test.cpp ${PROJECT_SOURCE_DIR}/src/app/lab_shell.cpp
  ${PROJECT_SOURCE_DIR}/src/app/launcher_input.cpp ${CMAKE_BINARY_DIR}/src/app/lab_about.cpp DEPS cglab_app_shared)
target_include_directories(app_layout_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
