riser_add_test(app_tests
  SOURCES CaseTest.cpp SimulationTest.cpp SweepTest.cpp CliTest.cpp ParticlePathsTest.cpp CorruptFilesTest.cpp ConcurrencyTest.cpp
  LIBS riser_app
  LABELS app
  TIMEOUT 900)
target_compile_definitions(app_tests PRIVATE RISER_BINARY="$<TARGET_FILE:riser>")
add_dependencies(app_tests riser)

# The reduced base case as a regression test (about a minute on 2 cores): labels app and long.
add_executable(app_regression_tests RegressionTest.cpp)
target_link_libraries(app_regression_tests PRIVATE riser_app GTest::gtest GTest::gtest_main
                                                   riser_warnings)
target_compile_definitions(app_regression_tests PRIVATE RISER_BINARY="$<TARGET_FILE:riser>"
                                                         RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_regression_tests riser)
add_test(NAME RiserRegression.ReducedBaseCase COMMAND app_regression_tests)
set_tests_properties(RiserRegression.ReducedBaseCase PROPERTIES LABELS "app;long" TIMEOUT 1800 ENVIRONMENT "${RISER_TEST_ENV}")

# `riser sweep --emit-slurm` against a real Slurm on localhost (slurm-wlm + munge, root);
# exit 77 = cannot run here, which CTest reports as skipped.
add_test(NAME Sweep.SlurmJobArrayOnLocalhost
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_localhost_test.sh $<TARGET_FILE:riser> ${PROJECT_SOURCE_DIR}/tests/data/tiny_riser.yaml)
set_tests_properties(Sweep.SlurmJobArrayOnLocalhost PROPERTIES LABELS "app" TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "${RISER_TEST_ENV}")

# Every input runs for a few gas steps (CONVENTIONS.md, pattern 14). An input whose gas
# step is longer than the sampling interval below also gets a shorter step here.
file(GLOB input_files ${PROJECT_SOURCE_DIR}/inputs/*.yaml)
set(input_overrides_cylinder_wake_re40 --set gas.time_step=1e-4)
set(input_overrides_cylinder_wake_re100 --set gas.time_step=1e-4 --set particles.time_step=1e-4)
foreach(input ${input_files})
  get_filename_component(name ${input} NAME_WE)
  if(name MATCHES "^sweep_")
    add_test(NAME input_${name} COMMAND riser sweep ${input} --dry-run)
  else()
    add_test(NAME input_${name}
             COMMAND riser run ${input} --out ${CMAKE_CURRENT_BINARY_DIR}/input_runs/${name} --overwrite --no-post --threads 1
                     --set run.end_time=3e-4 --set run.series_interval=1e-4 --set run.sample_interval=1e-4
                     --set run.parcel_snapshot_interval=3e-4 ${input_overrides_${name}})
  endif()
  set_tests_properties(input_${name} PROPERTIES LABELS "inputs" TIMEOUT 300 ENVIRONMENT "${RISER_TEST_ENV}")
endforeach()

# docs/input-reference.md is generated from the code; it must not drift.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SYSTEM_PYTHON3)
  add_test(NAME input_reference_up_to_date
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/input_reference.py $<TARGET_FILE:riser> --check)
  set_tests_properties(input_reference_up_to_date PROPERTIES LABELS "app" ENVIRONMENT "${RISER_TEST_ENV}")
endif()

# collision.model: dem through the run driver (inputs/dem_small_riser.yaml).
riser_add_test(app_dem_tests
  SOURCES DemRunTest.cpp
  LIBS riser_app
  LABELS app
  TIMEOUT 300)

# The quickstart and the DEM small riser against references of the code before the
# architecture change (issue #17), bit for bit; skipped on a SIMD class without references.
# The references are the Release build's (gcc, target_clones): the sanitizer build, compiled
# by clang without the clones, differs at round-off and does not run this test.
if(NOT RISER_SANITIZE)
  add_test(NAME App.BitIdentityWithReferences
           COMMAND ${PROJECT_SOURCE_DIR}/tests/app/bit_identity_test.sh $<TARGET_FILE:riser> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/bit_identity)
  set_tests_properties(App.BitIdentityWithReferences PROPERTIES LABELS "app" TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "${RISER_TEST_ENV}")
endif()

# Issue #25: h5py, `riser post`, `riser status` and run.xmf (ParaView, if installed) on a
# running run see a consistent file, and the run they watched is identical to one nobody watched.
if(SYSTEM_PYTHON3)
  add_test(NAME App.WatchARunningRun
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/app/watch_running_run.py $<TARGET_FILE:riser>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/watch_running_run)
  set_tests_properties(App.WatchARunningRun PROPERTIES LABELS "app" TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "${RISER_TEST_ENV}")
endif()

# Tracers in a developing channel keep a uniform concentration at the walls (issue #18,
# tests/data/tracer_channel.yaml, about 1-2 min on 2 cores): labels app and long.
add_executable(app_tracer_tests TracerChannelTest.cpp)
target_link_libraries(app_tracer_tests PRIVATE riser_app GTest::gtest GTest::gtest_main riser_warnings)
target_compile_definitions(app_tracer_tests PRIVATE RISER_BINARY="$<TARGET_FILE:riser>"
                                                     RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tracer_tests riser)
add_test(NAME TracerChannel.WallColumnsKeepTheInletConcentration COMMAND app_tracer_tests)
set_tests_properties(TracerChannel.WallColumnsKeepTheInletConcentration PROPERTIES LABELS "app;long" TIMEOUT 1200 ENVIRONMENT "${RISER_TEST_ENV}")

# Issue #24, faults while writing: a file-size limit, a full disk (a tmpfs in a private mount
# namespace) on run.h5 and on checkpoint.h5, a disk that cannot reserve space ahead (the
# fallocate shim below), unusable output directories.
add_library(riser_no_fallocate MODULE no_fallocate.c)
if(SYSTEM_PYTHON3)
  add_test(NAME App.WriteFaults
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/app/write_faults.py $<TARGET_FILE:riser>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/write_faults $<TARGET_FILE:riser_no_fallocate>)
  set_tests_properties(App.WriteFaults PROPERTIES LABELS "app" TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "${RISER_TEST_ENV}")
endif()

# Issue #24, repeated kills: the quickstart killed with SIGKILL at three random (seeded, printed)
# moments and restarted each time equals an uninterrupted run bit for bit (45 s on 2 cores,
# the reference running beside it): labels app and long.
if(SYSTEM_PYTHON3)
  add_test(NAME App.RepeatedKillsChangeNothing
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/app/repeated_kills.py $<TARGET_FILE:riser>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/repeated_kills)
  set_tests_properties(App.RepeatedKillsChangeNothing PROPERTIES LABELS "app;long" TIMEOUT 1800 SKIP_RETURN_CODE 77
                       ENVIRONMENT "${RISER_TEST_ENV}")
endif()

# Issue #24, ParaView for real: run.xmf of a DSMC and a DEM run opened by pvpython (under
# xvfb-run), fields and parcels checked against run.h5, a PNG of the solids fraction (label
# paraview; scripts/setup.sh installs ParaView when RISER_WITH_PARAVIEW=1, as .ci/run sets).
if(SYSTEM_PYTHON3)
  add_test(NAME App.ParaViewReadsRunXmf
           COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/app/paraview_test.py $<TARGET_FILE:riser>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview)
  set_tests_properties(App.ParaViewReadsRunXmf PROPERTIES LABELS "paraview" TIMEOUT 900 SKIP_RETURN_CODE 77
                       ENVIRONMENT "${RISER_TEST_ENV}")
endif()

riser_skip_in_sanitizer_build(app_regression_tests app_tracer_tests)

# Seed 002's cylinder channel, reduced (issue #22): particle balance, cylinder contacts, eta,
# both paths, and the bit-identical restart with obstacles (CliTest-style, through the binary).
riser_add_test(app_cylinder_wake_tests
  SOURCES CylinderWakeTest.cpp
  LIBS riser_app
  LABELS app
  TIMEOUT 600)
target_compile_definitions(app_cylinder_wake_tests PRIVATE RISER_BINARY="$<TARGET_FILE:riser>")
add_dependencies(app_cylinder_wake_tests riser)
