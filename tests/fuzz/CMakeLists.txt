# Fuzzing of the input layer (issue #24; README.md here): the configuration loader with --set
# overrides and the whole case validation, and the unit parser.
add_library(riser_fuzz_inputs STATIC FuzzInputs.cpp)
target_link_libraries(riser_fuzz_inputs PUBLIC riser_app PRIVATE riser_warnings)

# The committed reproducers and corpus, replayed in every build (label fuzz).
riser_add_test(fuzz_regression_tests SOURCES FuzzRegressionTest.cpp LIBS riser_fuzz_inputs LABELS fuzz)
target_compile_definitions(fuzz_regression_tests PRIVATE RISER_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(RISER_FUZZ)
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/)
  file(MAKE_DIRECTORY ${artifacts})
  # fuzz_config 60 s and fuzz_units 20 s per CI run, one core each. New inputs go to the
  # build's own corpus directory (the first one named), never into the source tree; a crash
  # leaves its input in artifacts/ and fails the test.
  foreach(target_seconds config:60 units:20)
    string(REPLACE ":" ";" pair ${target_seconds})
    list(GET pair 0 target)
    list(GET pair 1 seconds)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE riser_fuzz_inputs riser_warnings)
    set(grown ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
    file(MAKE_DIRECTORY ${grown})
    add_test(NAME Fuzz.${target}_${seconds}s
             COMMAND fuzz_${target} -max_total_time=${seconds} -timeout=120 -rss_limit_mb=2048 -print_final_stats=1
                     -artifact_prefix=${artifacts}${target}- ${grown}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target})
    math(EXPR limit "${seconds} + 300")
    set_tests_properties(Fuzz.${target}_${seconds}s PROPERTIES LABELS fuzz TIMEOUT ${limit} ENVIRONMENT "${RISER_TEST_ENV}")
  endforeach()
endif()
