# dsmc tests: unit, contract (every scheme) and verification against kinetic
# theory. Fast set under label dsmc; longer verification under labels "dsmc;long".
riser_add_test(dsmc_tests
  SOURCES test_collisions.cpp test_coupling.cpp test_agglomerate_motion.cpp test_body_collisions.cpp
          test_bond_counting.cpp
  LIBS riser_dsmc GSL::gsl
  LABELS dsmc TIMEOUT 300)
riser_add_test(dsmc_shear_tests
  SOURCES test_shear.cpp
  LIBS riser_dsmc
  LABELS dsmc TIMEOUT 300)
riser_add_test(dsmc_verification_tests
  SOURCES test_verification.cpp
  LIBS riser_dsmc
  LABELS dsmc TIMEOUT 300)
# The long set carries labels "dsmc;long", which riser_add_test cannot set (gtest_discover_tests
# keeps only the first label of a list; tests/CMakeLists.txt), so it is declared here, one
# CTest test per case, with both labels set directly.
add_executable(dsmc_long_tests test_long.cpp)
target_link_libraries(dsmc_long_tests PRIVATE riser_dsmc GTest::gtest GTest::gtest_main riser_warnings)
target_include_directories(dsmc_long_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(dsmc_long_tests PRIVATE RISER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
                                                   RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(case E08 E095 ProbabilitySchemeE06 MoreParcelsE06 Cube3dE09 Cube3dE07)
  add_test(NAME HaffLong.${case} COMMAND dsmc_long_tests --gtest_filter=HaffLong.${case})
  set_tests_properties(HaffLong.${case} PROPERTIES LABELS "dsmc;long" TIMEOUT 600 ENVIRONMENT "${RISER_TEST_ENV}")
endforeach()
foreach(case Cube3dE097 SlabE09)
  add_test(NAME SimpleShearLong.${case} COMMAND dsmc_long_tests --gtest_filter=SimpleShearLong.${case})
  set_tests_properties(SimpleShearLong.${case} PROPERTIES LABELS "dsmc;long" TIMEOUT 900 ENVIRONMENT "${RISER_TEST_ENV}")
endforeach()
add_executable(dsmc_verify run_verification.cpp)
target_link_libraries(dsmc_verify PRIVATE riser_dsmc riser_warnings)
target_include_directories(dsmc_verify PRIVATE ${CMAKE_SOURCE_DIR}/tests)

riser_skip_in_sanitizer_build(dsmc_long_tests dsmc_verify)
