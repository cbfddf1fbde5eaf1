nmg_add_test(dds_tests
  SOURCES gettid_cache_test.cpp
  LIBS nmg_gettid_cache
  LABELS unit)
