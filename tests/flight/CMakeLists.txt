# flight/ tests: the logic (camera, poses, scene graph, shadow matrix), the lab's model without GL,
# the `cglab flight dump` contract run as a program, and pixel checks of headless renders of the lab.
cglab_test(flight_tests SOURCES follow_camera_test.cpp helicopter_state_test.cpp scene_graph_test.cpp DEPS cglab::flight)
cglab_test(flight_model_tests SOURCES model_test.cpp DEPS cglab::flight_model)
cglab_test(flight_dump_tests SOURCES dump_command_test.cpp DEPS cglab::helicopter)
add_dependencies(flight_dump_tests cglab)
cglab_test(flight_render_tests SOURCES render_test.cpp DEPS cglab::flight_view)
