cglab_test(splat_tests SOURCES splat_layer_test.cpp DEPS cglab::splat)
