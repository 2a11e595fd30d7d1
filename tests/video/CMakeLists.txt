cglab_test(video_tests SOURCES video_encoder_test.cpp DEPS cglab::video)
