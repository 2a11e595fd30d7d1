# The raytrace lab (window front end of src/raytrace).
target_link_libraries(cglab_labs PUBLIC cglab::raytrace)
