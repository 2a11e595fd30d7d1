# spd/ tests: the generators against SPD's published counts (and SPD's own files when they are beside
# the checkout, tests/support/spd_reference.h), the scene catalog and cache, and `cglab spd`.
# balls, mount, rings, tetra, tree: counts, views and geometry from SPD's formulas, NFF load, SPD's files.
cglab_test(spd_tests SOURCES generators_test.cpp DEPS cglab::spd cglab::raytrace)
cglab_test(spd_cli_tests SOURCES cli_test.cpp DEPS cglab::spd)
add_dependencies(spd_cli_tests cglab)
cglab_test(spd_catalog_tests SOURCES scene_catalog_test.cpp DEPS cglab::spd)
# The patch-based generators (gears, teapot): counts, geometry, a second patch evaluation, NFF load.
cglab_test(spd_patch_tests SOURCES gears_teapot_test.cpp DEPS cglab::spd cglab::raytrace)
