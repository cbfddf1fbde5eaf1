nmg_add_test(dds_tests
  SOURCES gettid_cache_test.cpp writer_owner_test.cpp
  LIBS nmg_gettid_cache nmg_dds
  LABELS unit)
