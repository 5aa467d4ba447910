#pragma once
// DEM against DSMC in the same dilute periodic box (docs/dem.md, "DEM vs DSMC").
//
// The DEM slab is a 2D disk gas for collisions (centres in the plane), the DSMC path a 3D
// sphere gas. The same particles in a slab of depth d: areal fraction phi (DEM, disks of
// diameter d) is the volume fraction eps_s = (2/3) phi (seed 000 Eq. 13), number per volume
// n_V = n_A / d. Per particle, at the same theta (variance of one velocity component):
//   2D disks:   nu_2 = 2 d n_A g0_H(phi) sqrt(pi theta)            (Henderson g0)
//   3D spheres: nu_3 = 4 d^2 n_V g0_CS(eps_s) sqrt(pi theta)        (= seed 000 Eq. 19, x2)
// so nu_3 / nu_2 = 2 g0_CS(eps_s) / g0_H(phi): the dimensional correction. Both paths are
// measured against their own theory; after the correction the DEM frequency equals the
// DSMC one exactly when the two ratios agree.

#include <string>

#include "cooling_box.hpp"
#include "core/Config.hpp"
#include "dsmc/CollisionOperator.hpp"
#include "dsmc/Verification.hpp"

namespace riser::dem::test {

/// eps_s of the slab holding disks at areal fraction phi (seed 000 Eq. 13).
inline double slabVolumeFraction(double phi) { return 2.0 / 3.0 * phi; }

/// nu_3D / nu_2D for the same particles at the same theta.
inline double dimensionalCorrection(double phi) {
  return 2.0 * dsmc::carnahanStarling(slabVolumeFraction(phi)) / henderson(phi);
}

/// DSMC elastic box (inputs/verification/collision_frequency.yaml) with the DEM box's
/// particles, temperature and volume fraction, Carnahan-Starling g0: measured / theory.
inline dsmc::verification::VerificationResult dsmcFrequency(double phi, std::uint64_t seed) {
  core::Config cfg = core::Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/collision_frequency.yaml");
  for (const std::string& s :
       {"particles.diameter=" + std::to_string(D), "particles.density=" + std::to_string(RHO),
        "box.granular_temperature=" + std::to_string(THETA0), "box.solids_fraction=" + std::to_string(slabVolumeFraction(phi)),
        std::string("collision.enskog=true"), "run.seed=" + std::to_string(seed)})
    cfg.set(s);
  return dsmc::verification::runVerification("collision_frequency", cfg);
}

}  // namespace riser::dem::test
