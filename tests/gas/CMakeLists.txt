# gas verification tests (label gas); long runs carry the extra label "long".
riser_add_test(gas_unit_tests SOURCES test_pressure_solvers.cpp test_subgrid.cpp test_gas_params.cpp test_gas_field.cpp
               test_gas_phases.cpp
               test_convergence_monitor.cpp
               LIBS riser_gas LABELS gas TIMEOUT 120)
riser_add_test(gas_verification_tests SOURCES test_channel.cpp test_porosity.cpp test_taylor_green.cpp test_obstacles.cpp
               LIBS riser_gas LABELS gas TIMEOUT 300)
# The cavity carries labels "gas;long", which riser_add_test cannot set (gtest_discover_tests
# keeps only the first label of a list; tests/CMakeLists.txt), so this one test is registered
# directly with both labels.
add_executable(gas_cavity_tests test_cavity.cpp)
target_link_libraries(gas_cavity_tests PRIVATE riser_gas GTest::gtest GTest::gtest_main riser_warnings)
target_compile_definitions(gas_cavity_tests PRIVATE RISER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
add_test(NAME GasCavity.Re100CentrelinesMatchGhia COMMAND gas_cavity_tests --gtest_filter=GasCavity.Re100CentrelinesMatchGhia)
set_tests_properties(GasCavity.Re100CentrelinesMatchGhia PROPERTIES LABELS "gas;long" TIMEOUT 480 ENVIRONMENT "${RISER_TEST_ENV}")

# Not a test: runs the cavity at Re = 100/400/1000 and writes the centreline CSVs used by
# scripts/gas_plots.py and the deviations quoted in docs/gas.md.
add_executable(gas_cavity_tool cavity_tool.cpp)
target_link_libraries(gas_cavity_tool PRIVATE riser_gas riser_warnings)
target_compile_definitions(gas_cavity_tool PRIVATE RISER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")

# Not a test: the cylinder wake at any Re, resolution and domain (docs/gas.md sec. 8.7).
add_executable(gas_wake_tool wake_tool.cpp)
target_link_libraries(gas_wake_tool PRIVATE riser_gas riser_warnings)

# The steady cylinder wakes (labels "gas;long", registered as the cavity is).
add_executable(gas_wake_tests test_wake.cpp)
target_link_libraries(gas_wake_tests PRIVATE riser_gas GTest::gtest GTest::gtest_main riser_warnings)
foreach(re 20 40)
  add_test(NAME GasWake.Re${re}DragAndRecirculationMatchDennisChang
           COMMAND gas_wake_tests --gtest_filter=GasWake.Re${re}DragAndRecirculationMatchDennisChang)
  set_tests_properties(GasWake.Re${re}DragAndRecirculationMatchDennisChang PROPERTIES LABELS "gas;long" TIMEOUT 900
                       ENVIRONMENT "${RISER_TEST_ENV}")
endforeach()

riser_skip_in_sanitizer_build(gas_cavity_tests gas_cavity_tool gas_wake_tests gas_wake_tool)

# Periodic shedding at Re = 100 (Schäfer & Turek 2D-2, Shedding.hpp): the fast check that the
# shedding starts (label gas) and the Strouhal number on the finer grid (labels "gas;long",
# registered as the cavity is).
add_executable(gas_shedding_tests test_shedding.cpp)
target_link_libraries(gas_shedding_tests PRIVATE riser_gas GTest::gtest GTest::gtest_main riser_warnings)
add_test(NAME GasShedding.SheddingStarts COMMAND gas_shedding_tests --gtest_filter=GasShedding.SheddingStarts)
# The fast check also runs in the sanitizer build (4 x the limit, as riser_add_test gives).
set(shedding_timeout 300)
if(RISER_SANITIZE)
  set(shedding_timeout 1200)
endif()
set_tests_properties(GasShedding.SheddingStarts PROPERTIES LABELS "gas" TIMEOUT ${shedding_timeout} ENVIRONMENT "${RISER_TEST_ENV}")
add_test(NAME GasShedding.StrouhalAndForcesMatchSchaferTurek
         COMMAND gas_shedding_tests --gtest_filter=GasShedding.StrouhalAndForcesMatchSchaferTurek)
set_tests_properties(GasShedding.StrouhalAndForcesMatchSchaferTurek PROPERTIES LABELS "gas;long" TIMEOUT 3600
                     ENVIRONMENT "${RISER_TEST_ENV}")
