#pragma once
/// \file Every random stream of the code, in one list (CONVENTIONS.md, pattern 8).
///
/// A stream id is part of the Philox key, so two streams never share numbers. Add new
/// streams at the end; never renumber (it would change every stored result).

#include <cstdint>

namespace riser::core {

enum class Stream : std::uint32_t {
  Test = 0,                 ///< unit tests
  InitialParcels = 1,       ///< positions and velocities of parcels placed at t = 0
  Injection = 2,            ///< inlet parcels: count rounding, position, velocity (per step)
  CollisionPairs = 3,       ///< DSMC candidate selection (per step, per sub-cell)
  CollisionGeometry = 4,    ///< DSMC impact parameter on the cross-section (per step, per pair)
  CollisionAcceptance = 5,  ///< DSMC acceptance test (per step, per sub-cell)
  Agglomeration = 6,        ///< outcome rules that draw random numbers (per step, per pair)
  WallRebound = 7,          ///< stochastic wall models (per step, per parcel)
  GasPerturbation = 8,      ///< initial gas disturbance
  DemInitial = 9,           ///< DEM initial packing
  Verification = 10,        ///< verification-case initial states
  Sweep = 11,               ///< replicate seeds of sweeps
};

}  // namespace riser::core
