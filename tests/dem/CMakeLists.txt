# dem tests: contact mechanics (two-particle), cohesion (critical sticking velocity),
# homogeneous cooling (Haff) and counters. Fast set under label dem.
riser_add_test(dem_tests
  SOURCES test_contact.cpp
  LIBS riser_dem
  LABELS dem TIMEOUT 300)
