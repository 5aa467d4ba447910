# dem tests: contact mechanics (two-particle), cohesion (critical sticking velocity),
# homogeneous cooling (Haff) and counters. Fast set under label dem.
riser_add_test(dem_tests
  SOURCES test_contact.cpp test_cohesion.cpp test_cooling.cpp test_jkr.cpp test_threads.cpp test_dem_vs_dsmc.cpp test_cube.cpp test_obstacle.cpp test_shear.cpp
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
# 3D Haff (issue #19): four replicas of 1728 spheres at e = 0.9 to 10 tau0 (test_haff3d.cpp:
# the tolerance and what the DEM does beyond Haff's law; docs/dem.md "3D Haff"). The e = 0.7
# case (Haff3dLong.CubeE07ExcessByHand, ~3% slower than Haff from velocity correlations and
# near-critical shear modes) is run by hand.
add_executable(dem_haff3d_tests test_haff3d.cpp)
target_link_libraries(dem_haff3d_tests PRIVATE riser_dem riser_dsmc GTest::gtest GTest::gtest_main riser_warnings)
add_test(NAME Haff3dLong.CubeE09 COMMAND dem_haff3d_tests --gtest_filter=Haff3dLong.CubeE09)
set_tests_properties(Haff3dLong.CubeE09 PROPERTIES LABELS "dem;long" TIMEOUT 1800 ENVIRONMENT "${RISER_TEST_ENV}")
# Diagnostics behind docs/dem.md "3D Haff" (collision statistics, Fourier modes, two-body
# restitution); its outputs are tests/dem/haff3d_study/*.txt.
add_executable(dem_haff3d_study haff3d_study.cpp)
target_link_libraries(dem_haff3d_study PRIVATE riser_dem riser_dsmc riser_warnings)

# Simple shear of the 3D cube with Lees-Edwards images (issue #19): the steady theta against
# Grad x the Enskog transfer factor at phi = 0.05 (e = 0.9, 0.97) and against the DSMC cube at
# phi = 0.01 (tests/dem/shear_box.hpp). 40-120 s of CPU each; the e = 0.97 case took 889 s of
# wall time at load 9.
add_executable(dem_shear_long_tests test_shear_long.cpp)
target_link_libraries(dem_shear_long_tests PRIVATE riser_dem riser_dsmc GTest::gtest GTest::gtest_main riser_warnings)
target_compile_definitions(dem_shear_long_tests PRIVATE RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(t CubeE09Phi005AgainstEnskog CubeE097Phi005AgainstEnskog DemAndDsmcAgreeAtPhi001)
  add_test(NAME DemShearLong.${t} COMMAND dem_shear_long_tests --gtest_filter=DemShearLong.${t})
  set_tests_properties(DemShearLong.${t} PROPERTIES LABELS "dem;long" TIMEOUT 1800 ENVIRONMENT "${RISER_TEST_ENV}")
endforeach()

riser_skip_in_sanitizer_build(dem_long_tests dem_verify dem_haff3d_tests dem_haff3d_study dem_shear_long_tests)
