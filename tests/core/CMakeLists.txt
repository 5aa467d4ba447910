riser_add_test(core_tests
  SOURCES ConfigTest.cpp MalformedInputTest.cpp UnitsTest.cpp RandomTest.cpp Hdf5Test.cpp GridTest.cpp ProgressTest.cpp RunOutputTest.cpp RunLockTest.cpp UnionFindTest.cpp
  LIBS riser_core
  LABELS core)
