# gas: staggered-grid porosity-weighted SIMPLEC solver, subgrid models, pressure solvers.
# Depends only on core (CONVENTIONS.md, pattern 15). See README.md.
add_library(riser_gas
  ConvergenceMonitor.cpp
  Deardorff.cpp
  EigenPressureSolver.cpp
  FftPressureSolver.cpp
  FlowLimits.cpp
  GasField.cpp
  GasMomentum.cpp
  GasObstacles.cpp
  GasParams.cpp
  GasPhases.cpp
  GasSolver.cpp
  ImmersedBoundary.cpp
  KfixGasPhase.cpp
  PressureSolvers.cpp
  PressureSystem.cpp
  QuiescentGasPhase.cpp
  SubgridModels.cpp
)
target_include_directories(riser_gas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_gas PUBLIC riser_core Eigen3::Eigen PkgConfig::FFTW3 PRIVATE riser_warnings)
# No errno from sqrt (nothing here reads errno): lets the strain-rate loop vectorise; results
# are unchanged.
target_compile_options(riser_gas PRIVATE -fno-math-errno)
