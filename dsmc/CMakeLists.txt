# dsmc: the stochastic collision path: the DSMC collision operator and its schemes, the
# cohesive force between parcels of a sub-cell, the DSMC particle step and phase, and the
# periodic-box verification cases. Depends on particles, agglomeration, gas and core, never
# on dem/ (CONVENTIONS.md, patterns 15-16). See README.md.
add_library(riser_dsmc
  BodyTable.cpp
  CollisionOperator.cpp
  CollisionSchemes.cpp
  NoTimeCounter.cpp
  CollisionProbability.cpp
  NoCollisions.cpp
  CohesiveForce.cpp
  DsmcStep.cpp
  DsmcPhase.cpp
  PeriodicBox.cpp
  ShearTheory.cpp
  ShearMeasurement.cpp
  Verification.cpp
)
target_include_directories(riser_dsmc PUBLIC ${PROJECT_SOURCE_DIR})
# Same flags as particles/ (see there): the collision and sort loops vectorise with them.
target_compile_options(riser_dsmc PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=fast)
target_link_libraries(riser_dsmc
  PUBLIC riser_particles riser_core riser_gas riser_agglomeration Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog
  PRIVATE riser_warnings)
