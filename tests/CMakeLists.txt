# riser_add_test(NAME SOURCES a.cpp b.cpp LIBS riser_gas LABELS gas [TIMEOUT s])
# Every test executable is discovered into CTest with its module's label. Tests that take
# long carry the extra label "long" (run by ./test.sh too, see README); they are registered
# with add_test in their module's CMakeLists.txt, because of the label list (below).
# Every test writes its scratch files under this build's own directory (TMPDIR is what
# std::filesystem::temp_directory_path reads), so two build trees running their suites at
# once never share a fixed /tmp name.
set(RISER_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${RISER_TEST_TMPDIR})
set(RISER_TEST_ENV "TMPDIR=${RISER_TEST_TMPDIR}")

function(riser_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main riser_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE RISER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
                                             RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  # ASan + UBSan make the physics tests several times slower: on the loaded 2-core machine two
  # tests with a 300 s limit (HomogeneousCooling.FollowsHaffLaw, a CriticalVelocity case)
  # ran past it in the sanitizer build.
  if(RISER_SANITIZE)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")
  endif()
  # LABELS takes one label. The ';' of a list is escaped here, but gtest_discover_tests
  # (CMake 3.25) still sets only the first element, so a test with two labels ("dsmc;long")
  # is registered directly with add_test (tests/dsmc, tests/gas, tests/dem).
  string(REPLACE ";" "\\;" labels "${T_LABELS}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT}
                                              ENVIRONMENT "${RISER_TEST_ENV}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The sanitizer build runs the fast labels (and fuzz) only: it leaves the executables of the
# long tests and the figure tools out of `all`.
function(riser_skip_in_sanitizer_build)
  if(RISER_SANITIZE)
    set_target_properties(${ARGN} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endfunction()

foreach(module core gas agglomeration particles dsmc dem postproc app fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
