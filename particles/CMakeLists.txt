# particles: the Lagrangian phase shared by the DSMC and DEM paths: parcels (SoA, sorted by
# cell), their parameters, the equation of motion and its exact integrator, drag laws, gas
# sampling, porosity, boundaries and inlet, bonded bodies, and the ParticlePhase interface.
# Depends on core, gas (the field it samples) and agglomeration (the bond graph bodies move
# with); CONVENTIONS.md, patterns 15-16. See README.md.
add_library(riser_particles
  Parcels.cpp
  ParticleParams.cpp
  ParticleMotion.cpp
  GasSampler.cpp
  ParticleBoundaries.cpp
  ObstacleContacts.cpp
  Porosity.cpp
  LeesEdwards.cpp
  AgglomerateMotion.cpp
  CellStatistics.cpp
  drag/DragLaws.cpp
  drag/DiFelice.cpp
  drag/Beetstra.cpp
  drag/WenYu.cpp
  drag/Stokes.cpp
  drag/NoDrag.cpp
  drag/TerminalVelocity.cpp
)
target_include_directories(riser_particles PUBLIC ${PROJECT_SOURCE_DIR})
# The per-parcel loops (drag, gas sampling, exponential step) vectorise only if sqrt need not
# set errno and comparisons may be evaluated unconditionally (if-conversion of the selects).
# Neither flag changes a computed value. -ffp-contract=fast (GCC's C++ default, as in gas/)
# lets the AVX2 clones fuse a*b+c: the short per-cell loops are latency-bound Horner chains,
# and FMA halves their latency (particle step 1.5x faster, measured). Results stay
# bit-identical for any thread count and on restart, and across machines that run the same
# clone; a CPU without AVX2/FMA runs the baseline version and differs at round-off. Scalar
# entry points that tests compare with a batch (DiFelice::coefficient) call the same clone.
target_compile_options(riser_particles PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=fast)
target_link_libraries(riser_particles
  PUBLIC riser_core riser_gas riser_agglomeration Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog
  PRIVATE riser_warnings)
