// Many-particle DEM against kinetic theory of the in-plane gas: the collision frequency of an
// elastic box and Haff's cooling law. DEM particles have their centres in the x-y plane,
// so contacts have in-plane normals and the gas is a 2D hard-disk gas for collisions
// (docs/dem.md): with n the number per area, g0 = (1 - 7 phi/16)/(1 - phi)^2 (Henderson) and
// theta the in-plane temperature (variance of u and v), the per-particle collision frequency
// is nu = 2 d n g0 sqrt(pi theta) and, frictionless, d theta/dt = -(1 - e^2) nu theta / 2, i.e.
// theta = theta0/(1 + t/tau)^2 with 1/tau = (1 - e^2) nu0 / 4 (derivation in docs/dem.md).

#include <gtest/gtest.h>

#include <cmath>

#include "cooling_box.hpp"

namespace riser::dem {
namespace {
using namespace test;

TEST(ElasticBox, CollisionFrequencyMatchesHardDiskTheory) {
  // N = 1024 over 1 s ~ 1.4e4 collisions: relative sampling error ~ 1/sqrt(C) = 0.9%; the
  // soft contact (t_c = t_free/100) shifts the rate by O(t_c nu) = 1%; Henderson's g0 is
  // exact to < 0.1% at phi = 0.05. Tolerance 3%.
  auto dem = makeBox(32, 1.0, 7);
  const double theta = inPlaneTemperature(*dem);
  const double t_end = dem->time() + 1.0;
  const std::uint64_t c0 = dem->counters().total_collisions;
  const double t0 = dem->time();
  while (dem->time() < t_end) dem->step(dem->timeStep());
  const double n = static_cast<double>(dem->parcels().size());
  const double measured = 2.0 * static_cast<double>(dem->counters().total_collisions - c0) / (n * (dem->time() - t0));
  const double expected = collisionFrequency(PHI, theta);
  EXPECT_NEAR(measured, expected, 0.03 * expected);
  // e = 1: energy conserved, up to the energy held in the springs of the ~N nu t_c / 2 = 5
  // contacts in progress, each <= the pair's kinetic energy ~ 2 m theta: <= 1% of N m theta.
  EXPECT_NEAR(inPlaneTemperature(*dem), theta, 0.01 * theta);
  RecordProperty("frequency_ratio", std::to_string(measured / expected));
}

TEST(HomogeneousCooling, FollowsHaffLaw) {
  // e = 0.9, phi = 0.05, N = 1024, two independent initial states, t_c = t_free/100.
  // Expected deviations: soft contact (rate shift O(t_c nu) = 1%), 2D a2 = -0.012 changes the
  // cooling rate by 3 a2/16 = -0.2%. The replica scatter of the fitted tau at N = 1024 is
  // large: s.d. ~4% (dem_verify haff: 1.036, 0.988, 1.087, 1.020 over seeds and dt), so the
  // mean of two has a ~3% standard error and the required 5% bound is a coarse check with
  // fixed seeds (deterministic: 1.012). The tight check is HaffLong (4 x 4096, 3%).
  const double e = 0.9;
  double mean = 0.0;
  for (std::uint64_t seed : {11u, 12u}) {
    const double r = haffTauRatio(32, e, seed, 0.01);
    RecordProperty("tau_ratio_seed_" + std::to_string(seed), std::to_string(r));
    mean += 0.5 * r;
  }
  EXPECT_NEAR(mean, 1.0, 0.05);
  RecordProperty("tau_ratio_mean", std::to_string(mean));
}

}  // namespace
}  // namespace riser::dem
