# spd/ tests: the generators against SPD's published counts (and SPD's own files when ../shared is
# there), the scene catalog and cache.
cglab_test(spd_catalog_tests SOURCES scene_catalog_test.cpp DEPS cglab::spd)
