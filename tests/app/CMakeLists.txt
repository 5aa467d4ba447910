riser_add_test(app_tests
  SOURCES CaseTest.cpp SimulationTest.cpp SweepTest.cpp CliTest.cpp
  LIBS riser_app
  LABELS app
  TIMEOUT 900)
target_compile_definitions(app_tests PRIVATE RISER_BINARY="$<TARGET_FILE:riser>")
add_dependencies(app_tests riser)

# Every input runs for a few gas steps (CONVENTIONS.md, pattern 14).
file(GLOB input_files ${PROJECT_SOURCE_DIR}/inputs/*.yaml)
foreach(input ${input_files})
  get_filename_component(name ${input} NAME_WE)
  if(name MATCHES "^sweep_")
    add_test(NAME input_${name} COMMAND riser sweep ${input} --dry-run)
  else()
    add_test(NAME input_${name}
             COMMAND riser run ${input} --out ${CMAKE_CURRENT_BINARY_DIR}/input_runs/${name} --overwrite --no-post
                     --set run.end_time=3e-5 --set run.series_interval=1e-5 --set run.sample_interval=1e-5)
  endif()
  set_tests_properties(input_${name} PROPERTIES LABELS "inputs" TIMEOUT 300)
endforeach()
