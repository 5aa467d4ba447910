# app: the `riser` command line and the run driver that wires the modules together.
add_library(riser_app
  Case.cpp
  CaseChecks.cpp
  CaseEstimates.cpp
  Checkpoint.cpp
  Commands.cpp
  ParticlePhases.cpp
  RunSettings.cpp
  Simulation.cpp
  Sweep.cpp
  Verify.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(riser_app PUBLIC ${PROJECT_SOURCE_DIR} ${CLI11_INCLUDE_DIR})
target_link_libraries(riser_app
  PUBLIC riser_core riser_gas riser_agglomeration riser_particles riser_dsmc riser_dem riser_postproc nlohmann_json::nlohmann_json
  PRIVATE riser_warnings)

add_executable(riser main.cpp)
target_link_libraries(riser PRIVATE riser_app riser_warnings)
target_compile_definitions(riser_app PRIVATE RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
