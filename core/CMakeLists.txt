# core: configuration, units, grid and boundaries, random streams, HDF5 I/O, run output.
# Knows no physics module (CONVENTIONS.md, pattern 15).
add_library(riser_core
  Boundaries.cpp
  Config.cpp
  Grid.cpp
  Hdf5.cpp
  Obstacle.cpp
  Progress.cpp
  RootFinding.cpp
  RunLock.cpp
  RunOutput.cpp
  SpaceReserve.cpp
  Units.cpp
)
target_include_directories(riser_core PUBLIC ${PROJECT_SOURCE_DIR} ${RANDOM123_INCLUDE_DIR})
target_link_libraries(riser_core
  PUBLIC yaml-cpp fmt::fmt GSL::gsl spdlog::spdlog Eigen3::Eigen hdf5::hdf5 OpenMP::OpenMP_CXX
  PRIVATE riser_warnings)
target_compile_definitions(riser_core PUBLIC RISER_VERSION="${PROJECT_VERSION}")
