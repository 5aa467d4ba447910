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
# The per-parcel loops (drag, gas sampling, exponential step) vectorise only if sqrt need not
# set errno and comparisons may be evaluated unconditionally (if-conversion of the selects).
# Neither flag changes a computed value. -ffp-contract=fast (GCC's C++ default, as in gas/)
# lets the AVX2 clones fuse a*b+c: the short per-cell loops are latency-bound Horner chains,
# and FMA halves their latency (particle step 1.5x faster, measured). Results stay
# bit-identical for any thread count and on restart, and across machines that run the same
# clone; a CPU without AVX2/FMA runs the baseline version and differs at round-off. Scalar
# entry points that tests compare with a batch (DiFelice::coefficient) call the same clone.
target_compile_options(riser_dsmc PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=fast)
target_link_libraries(riser_dsmc
  PUBLIC riser_core riser_gas riser_agglomeration Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog
  PRIVATE riser_warnings)
add_subdirectory(dem)
