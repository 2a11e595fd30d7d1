cglab_test(helicopter_tests SOURCES helicopter_model_test.cpp DEPS cglab::helicopter)
