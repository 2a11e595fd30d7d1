# Tests of src/raster (scan conversion), the raster lab and `cglab raster render` / `bench raster`.
cglab_test(raster_tests
  SOURCES scan_convert_ascii_test.cpp scan_convert_random_test.cpp scan_convert_reference_test.cpp scan_steps_test.cpp sketch_test.cpp span_fill_test.cpp
  DEPS cglab::raster)
cglab_test(raster_cli_tests SOURCES raster_cli_test.cpp raster_trace_test.cpp DEPS cglab::raster)
add_dependencies(raster_cli_tests cglab)
cglab_test(raster_lab_tests SOURCES raster_lab_test.cpp DEPS cglab::raster_view)
# The lab's GL-free model: no EGL, no cglab::gl.
cglab_test(raster_model_tests SOURCES raster_model_test.cpp DEPS cglab::raster_model)
