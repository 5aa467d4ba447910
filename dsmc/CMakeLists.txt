# dsmc: parcels (SoA, sorted by cell), drag laws, two-way coupling, walls and injection,
# DSMC collision schemes, verification boxes. Depends on core, gas and agglomeration
# (CONVENTIONS.md, pattern 15). See README.md.
add_library(riser_dsmc
  Parcels.cpp
  ParticleParams.cpp
  ParticleMotion.cpp
  GasSampler.cpp
  ParticleBoundaries.cpp
  Porosity.cpp
  CollisionOperator.cpp
  CollisionSchemes.cpp
  NoTimeCounter.cpp
  CollisionProbability.cpp
  NoCollisions.cpp
  CohesiveForce.cpp
  ParticlePhase.cpp
  AgglomerateMotion.cpp
  PeriodicBox.cpp
  Verification.cpp
  drag/DragLaws.cpp
  drag/DiFelice.cpp
  drag/Beetstra.cpp
  drag/WenYu.cpp
  drag/Stokes.cpp
  drag/NoDrag.cpp
)
target_include_directories(riser_dsmc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_dsmc
  PUBLIC riser_core riser_gas riser_agglomeration Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog
  PRIVATE riser_warnings)
add_subdirectory(dem)
