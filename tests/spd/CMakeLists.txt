# spd/ tests: the generators against SPD's published counts (and SPD's own files when ../shared is
# there), the scene catalog and cache.
cglab_test(spd_catalog_tests SOURCES scene_catalog_test.cpp DEPS cglab::spd)
# The patch-based generators (gears, teapot): counts, geometry, a second patch evaluation, NFF load.
cglab_test(spd_patch_tests SOURCES gears_teapot_test.cpp DEPS cglab::spd cglab::raytrace)
