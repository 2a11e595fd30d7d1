# labs/particles — the particles-and-curves front-end (Assignment 5).
target_link_libraries(cglab_labs PUBLIC cglab::particles cglab::curves)
