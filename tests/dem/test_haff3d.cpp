// Haff's law in the 3D DEM cube (issue #19, labels dem;long): e = 0.9 and 0.7, phi = 0.05,
// the test of dsmc's haff_3d: theta(t)/theta0 against 1/(1 + t/tau)^2 at 20 times up to
// 10 tau0, tau0 = 6/((1 - e^2) nu0) (cube_box.hpp), tau = tau0/(1 + 3 a2/16) with van Noije
// & Ernst's 3D a2 (-0.0146 at e = 0.9: -0.27% in the rate; +0.0013 at 0.7).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "cube_box.hpp"
#include "dsmc/PeriodicBox.hpp"

namespace riser::dem::test {
namespace {

constexpr int SAMPLES = 20;

/// theta(t_k)/theta0 at t_k = 10 tau0 k/SAMPLES for one replica, and its tau0.
/// tau0 from the restitution `e_theory`.
std::vector<double> cooling(double e, double e_theory, double contact_fraction, std::uint64_t seed, double& tau0) {
  auto dem = makeBox3d({.n_side = 12, .phi = 0.05, .e = e, .contact_fraction = contact_fraction, .seed = seed});
  const double side = std::cbrt(static_cast<double>(dem->parcels().size()) / numberDensity3(0.05));
  // Thermal temperature in 4^3 cells of 27 particles (~3 mean free paths): the vortices of
  // the shear instability (box 12.5 mean free paths) are flow, not temperature.
  auto theta = [&] { return localTemperature3d(*dem, side, 4); };
  const double theta0 = theta();
  tau0 = 6.0 / ((1.0 - e_theory * e_theory) * enskogFrequency(0.05, theta0));
  const double t0 = dem->time();
  std::vector<double> ratio;
  for (int k = 1; k <= SAMPLES; ++k) {
    while (dem->time() - t0 < 10.0 * tau0 * k / SAMPLES) dem->step(dem->timeStep());
    ratio.push_back(theta() / theta0);
  }
  return ratio;
}

// Two replicas of N = 1728 (t_c = t_free/100 at theta0, 30 steps per contact), averaged.
// Scatter: theta/theta0 of one replica wanders by the randomness of the losses, s.d. of
// order (1 - e^2) sqrt(C_p/(4.5 N)) with C_p the collisions per particle (76 at e = 0.9, 28
// at 0.7), at most 1.9% and 2.9%, less in fact because a hotter gas cools faster (Haff's law
// forgets theta0 as t grows); the mean of two: <= 1.4% and 2.1%. The soft contact shifts the
// rate by O(t_c nu) <= 1%. Tolerance 3% on the worst time, the and dsmc's. The
// theory takes the restitution the integrator gives a pair at 30 steps per contact
// (integratedRestitution: 0.89967 at e = 0.9, +0.3% in 1 - e^2; 0.69579 at 0.7, +1.2%).
// With the global theta <|v|^2>/3 instead of the local one, e = 0.9 measured a worst 3.2%.
void expectHaff(double e, double contact_fraction = 0.01) {
  const double e_int = integratedRestitution({.e = e, .contact_fraction = contact_fraction});
  ::testing::Test::RecordProperty("integrated_restitution", std::to_string(e_int));
  const double a2 = dsmc::sonineA2(e_int, 3);
  double worst = 0.0;
  double tau0 = 0.0;
  std::vector<double> mean(SAMPLES, 0.0);
  for (std::uint64_t seed : {31u, 32u}) {
    const std::vector<double> r = cooling(e, e_int, contact_fraction, seed, tau0);
    for (int k = 0; k < SAMPLES; ++k) mean[k] += 0.5 * r[k];
  }
  for (int k = 0; k < SAMPLES; ++k) {
    // tau0 of the second replica: both start at theta0 = THETA3 within 1/sqrt(3N) = 1.4%;
    // t is in units of each replica's own tau0.
    const double x = 10.0 * (k + 1) / SAMPLES * dsmc::sonineCoolingFactor(a2);
    const double theory = 1.0 / ((1.0 + x) * (1.0 + x));
    worst = std::max(worst, std::abs(mean[k] / theory - 1.0));
    ::testing::Test::RecordProperty("ratio_at_" + std::to_string(k + 1), std::to_string(mean[k] / theory));
  }
  ::testing::Test::RecordProperty("worst", std::to_string(worst));
  EXPECT_LT(worst, 0.03);
}

TEST(Haff3dLong, CubeE09) { expectHaff(0.9); }
TEST(Haff3dLong, CubeE07) { expectHaff(0.7); }
// The same with contacts three times shorter (t_c = t_free/333): a bias that comes from the
// contact duration shrinks with it.
TEST(Haff3dLong, CubeE07StifferContacts) { expectHaff(0.7, 0.003); }

}  // namespace
}  // namespace riser::dem::test
