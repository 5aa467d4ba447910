# dem: soft-sphere DEM collision path (contact laws, velocity-Verlet integrator with a cell
# list, contact counting, agglomerates as connected components). See README.md.
add_library(riser_dem
  ContactLaws.cpp
  LinearSpringDashpot.cpp
  HertzMindlin.cpp
  DemParams.cpp
  DemPhase.cpp
)
target_include_directories(riser_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_dem PUBLIC riser_dsmc riser_core riser_agglomeration Eigen3::Eigen PRIVATE riser_warnings)
