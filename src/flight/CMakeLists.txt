# flight/ — Lab 3's logic: follow camera, helicopter poses and subparts, light, ground shadow, scene graph. No GL.
cglab_library(flight
  SOURCES follow_camera.cpp helicopter_state.cpp light_and_ground.cpp flight_scene.cpp
  DEPS cglab::core cglab::geometry cglab::helicopter)
