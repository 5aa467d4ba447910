# dem tests: contact mechanics (two-particle), cohesion (critical sticking velocity),
# homogeneous cooling (Haff) and counters. Fast set under label dem.
riser_add_test(dem_tests
  SOURCES test_contact.cpp test_cohesion.cpp test_cooling.cpp test_jkr.cpp test_threads.cpp test_dem_vs_dsmc.cpp test_obstacle.cpp
  LIBS riser_dem riser_dsmc
  LABELS dem TIMEOUT 300)
# Data behind docs/figures/dem_*.png (scripts/dem_plots.py).
add_executable(dem_verify run_verification.cpp)
target_link_libraries(dem_verify PRIVATE riser_dem riser_dsmc riser_warnings)
target_compile_definitions(dem_verify PRIVATE RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Long verification (labels "dem;long"), declared directly so both labels are set
# (riser_add_test sets one label; see tests/CMakeLists.txt).
add_executable(dem_long_tests test_long.cpp)
target_link_libraries(dem_long_tests PRIVATE riser_dem riser_dsmc GTest::gtest GTest::gtest_main riser_warnings)
# 413 s measured at load 7-12 on 2 cores, so the limit leaves room for a loaded machine.
add_test(NAME HaffLong.FourReplicasOf4096 COMMAND dem_long_tests --gtest_filter=HaffLong.FourReplicasOf4096)
set_tests_properties(HaffLong.FourReplicasOf4096 PROPERTIES LABELS "dem;long" TIMEOUT 900 ENVIRONMENT "${RISER_TEST_ENV}")
