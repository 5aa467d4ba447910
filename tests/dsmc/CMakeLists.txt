# dsmc tests: unit, contract (every drag law, every scheme) and verification against kinetic
# theory. Fast set under label dsmc; longer verification under labels "dsmc;long".
riser_add_test(dsmc_tests
  SOURCES test_parcels.cpp test_drag.cpp test_motion.cpp test_collisions.cpp test_boundaries.cpp test_coupling.cpp
  LIBS riser_dsmc GSL::gsl
  LABELS dsmc TIMEOUT 300)
riser_add_test(dsmc_verification_tests
  SOURCES test_verification.cpp
  LIBS riser_dsmc
  LABELS dsmc TIMEOUT 300)
riser_add_test(dsmc_long_tests
  SOURCES test_long.cpp
  LIBS riser_dsmc
  LABELS dsmc long TIMEOUT 600)
add_executable(dsmc_verify run_verification.cpp)
target_link_libraries(dsmc_verify PRIVATE riser_dsmc riser_warnings)
