# dem: the resolved soft-sphere collision path: contact laws, the velocity-Verlet DEM step
# with a cell list and contact counting, agglomerates as connected components, and the DEM
# phase with its gas coupling and inlet. Depends on particles, agglomeration and core, never
# on dsmc/ (CONVENTIONS.md, patterns 15-16). See README.md.
add_library(riser_dem
  ContactLaws.cpp
  LinearSpringDashpot.cpp
  HertzMindlin.cpp
  DemParams.cpp
  NeighbourList.cpp
  DemStep.cpp
  DemStepCheckpoint.cpp
  ObstacleContact.cpp
  DemPhase.cpp
)
target_include_directories(riser_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_dem PUBLIC riser_particles riser_core riser_agglomeration Eigen3::Eigen PRIVATE riser_warnings)
