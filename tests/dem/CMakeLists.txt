# dem tests: contact mechanics (two-particle), cohesion (critical sticking velocity),
# homogeneous cooling (Haff) and counters. Fast set under label dem.
riser_add_test(dem_tests
  SOURCES test_contact.cpp test_cohesion.cpp test_cooling.cpp test_jkr.cpp
  LIBS riser_dem
  LABELS dem TIMEOUT 300)
# Data behind docs/figures/dem_*.png (scripts/dem_plots.py).
add_executable(dem_verify run_verification.cpp)
target_link_libraries(dem_verify PRIVATE riser_dem riser_warnings)
