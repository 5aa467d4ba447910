// Haff's law in the 3D DEM cube (issue #19, labels dem;long): phi = 0.05, frictionless linear
// contacts, theta(t)/theta0 against 1/(1 + t/tau)^2 at 20 times up to 10 tau0, tau0 =
// 6/((1 - e^2) nu0) (Haff 1983 with the Enskog frequency nu0 = 4 d^2 n g0 sqrt(pi theta0),
// Carnahan-Starling g0; derived in cube_box.hpp's header), tau = tau0/(1 + 3 a2/16) with the
// cooling rate's first Sonine correction and van Noije & Ernst's (1998) 3D a2 (dsmc::sonineA2:
// -0.0146 at e = 0.9, -0.27% in the rate), e the restitution the gas's contacts have
// (phaseAveragedRestitution).
//
// What the DEM cube does beyond this theory (docs/dem.md "3D Haff", measured with
// tests/dem/haff3d_study.cpp, data in tests/dem/haff3d_study/):
//  - soft contacts: a pair in contact for t_c is not free (collision frequency ~ -nu t_c:
//    elastic cube 0.9887 +- 0.0034 of Enskog at t_c nu = 0.01, 1.0028 +- 0.0044 at 0.003), and
//    an oblique soft contact is more elastic than a head-on one (the normal turns during the
//    contact; two-body sampling of a gas's impacts at theta0: 1 - e^2 lower by 0.8% at
//    e = 0.9, t_c nu0 = 0.01). Both scale with v t_c / d, so they fade as the gas cools
//    (theta/theta0 = 1/121 at 10 tau0) and shrink with stiffer contacts.
//  - pre-collisional velocity correlations (deterministic dynamics; Soto & Mareschal 2001,
//    Kawahara & Nakanishi, cond-mat/0309130): colliding pairs slightly less frequent and
//    slower than molecular chaos says. Measured: the DEM cools 1.5% slower at e = 0.7 whatever the contact
//    stiffness, step or box size, ~0.3% at e = 0.9; DSMC, which has molecular chaos, has none.
//  - the shear modes of the cooling state (Goldhirsch & Zanetti 1993): unstable beyond L_c =
//    57 d at e = 0.9 and 36 d at 0.7 (Enskog transverse mode, Garzo & Dufty 1999 viscosity,
//    phi = 0.05: scripts/dem3d_haff_study.py); the cube of 1728 is 26 d wide (0.46 L_c at
//    e = 0.9), so they are only enhanced fluctuations, whose flow the local temperature
//    (velocities relative to their cell's mean) leaves out.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cube_box.hpp"
#include "dsmc/PeriodicBox.hpp"

namespace riser::dem::test {
namespace {

constexpr int SAMPLES = 20;

struct HaffCase {
  double e = 0.9;
  double contact_fraction = 0.01;  ///< t_c nu0
  int n_side = 12;                 ///< N = n_side^3
  std::vector<std::uint64_t> seeds;
};

/// theta(t_k)/theta0 of one replica at t_k = 10 tau0 k/SAMPLES, tau0 from `e_theory` and
/// the replica's own theta0.
std::vector<double> cooling(const HaffCase& c, double e_theory, std::uint64_t seed) {
  auto dem = makeBox3d(
      {.n_side = c.n_side, .phi = 0.05, .e = c.e, .contact_fraction = c.contact_fraction, .seed = seed});
  const double side = std::cbrt(static_cast<double>(dem->parcels().size()) / numberDensity3(0.05));
  // Thermal temperature in cells of ~27 particles (~3 mean free paths): the flow of the
  // enhanced shear modes is not temperature.
  const int cells = std::max(1, static_cast<int>(std::lround(c.n_side / 3.0)));
  auto theta = [&] { return localTemperature3d(*dem, side, cells); };
  const double theta0 = theta();
  const double tau0 = 6.0 / ((1.0 - e_theory * e_theory) * enskogFrequency(0.05, theta0));
  const double t0 = dem->time();
  std::vector<double> ratio;
  for (int k = 1; k <= SAMPLES; ++k) {
    while (dem->time() - t0 < 10.0 * tau0 * k / SAMPLES) dem->step(dem->timeStep());
    ratio.push_back(theta() / theta0);
  }
  return ratio;
}

struct HaffResult {
  std::vector<double> mean, sd;  ///< per sample: replica mean of measured/theory, replica s.d.
  double worst = 0.0;
};

HaffResult runHaff(const HaffCase& c) {
  const double e_gas = phaseAveragedRestitution({.e = c.e, .contact_fraction = c.contact_fraction});
  ::testing::Test::RecordProperty("integrated_restitution", std::to_string(e_gas));
  ::testing::Test::RecordProperty("replicas", std::to_string(c.seeds.size()));
  ::testing::Test::RecordProperty("particles", std::to_string(c.n_side * c.n_side * c.n_side));
  const double factor = dsmc::sonineCoolingFactor(dsmc::sonineA2(e_gas, 3));
  const double r = static_cast<double>(c.seeds.size());
  HaffResult out;
  out.mean.assign(SAMPLES, 0.0);
  std::vector<double> sq(SAMPLES, 0.0);
  for (std::uint64_t seed : c.seeds) {
    const std::vector<double> ratio = cooling(c, e_gas, seed);
    for (int k = 0; k < SAMPLES; ++k) {
      const double x = 10.0 * (k + 1) / SAMPLES * factor;  // t/tau
      const double q = ratio[k] * (1.0 + x) * (1.0 + x);   // measured / theory
      out.mean[k] += q / r;
      sq[k] += q * q / r;
    }
  }
  for (int k = 0; k < SAMPLES; ++k) {
    out.sd.push_back(r > 1.0 ? std::sqrt(std::max(0.0, (sq[k] - out.mean[k] * out.mean[k]) * r / (r - 1.0)))
                             : 0.0);
    out.worst = std::max(out.worst, std::abs(out.mean[k] - 1.0));
    ::testing::Test::RecordProperty("ratio_at_" + std::to_string(k + 1), std::to_string(out.mean[k]));
    ::testing::Test::RecordProperty("sd_at_" + std::to_string(k + 1), std::to_string(out.sd[k]));
  }
  ::testing::Test::RecordProperty("worst", std::to_string(out.worst));
  return out;
}

// e = 0.9, N = 1728 (26 d = 0.46 L_c), t_c nu0 = 0.005, 30 steps per contact, four replicas.
// Tolerance: the 3% on the worst of the 20 times, which these terms fill:
//  - statistics: theta/theta0 of a replica wanders by the randomness of the losses. Each
//    collision loses an exponentially distributed m (1 - e^2) g_n^2/4 (collision-weighted
//    g_n^2 has mean 4 theta), so over one collision time per particle ln E gains a variance
//    (4/9)(1 - e^2)^2/N, and a kick at s is forgotten as (tau + s)/(tau + t) (Haff's law is
//    attracted to itself): var ln theta(t) = (4/3)(1 - e^2)(1 - (1 + t/tau)^-2)/N, s.d. 1.2%
//    at 10 tau0 (measured over 8 replicas at t_c nu0 = 0.01: 0.65-1.2%; this test's four:
//    0.7-2.8%, mean 1.5%), 0.6% for the mean of four, 1.8% at three standard errors;
//  - soft contacts at t_c nu0 = 0.005: half the ~1.3% (t < 2 tau0) and 0.8% (10 tau0) measured
//    at 0.01, i.e. <= 0.7%;
//  - velocity correlations at e = 0.9: <= 0.5% (measured 0.3%).
// Sum 3.0%. At t_c nu0 = 0.01 eight replicas measured +1.2 to +2.3% (the soft-contact shift
// on top of the replica error); this test measured (2026-12-18) a worst +1.86%, +1.0 to +1.9%
// from 1.5 tau0 on (docs/dem.md; 204 s CPU on one thread).
TEST(Haff3dLong, CubeE09) {
  const HaffResult h = runHaff({.e = 0.9, .contact_fraction = 0.005, .seeds = {31, 32, 33, 34}});
  EXPECT_LT(h.worst, 0.03);
}

// Run by hand (not registered with CTest; docs/dem.md): e = 0.7, where the DEM cools slower
// than Haff's law by ~3% at 10 tau0 (velocity correlations, 1.5% in the rate, plus the
// near-critical shear modes of a 0.73 L_c box). Eight replicas of 1728 at t_c nu0 = 0.01
// measured +3.0% at 10 tau0 with a standard error of 0.55%; the test checks that documented
// excess, within 3 standard errors of four replicas (3 x 1.6%/2 = 2.4%). Measured +2.47%.
TEST(Haff3dLong, CubeE07ExcessByHand) {
  const HaffResult h = runHaff({.e = 0.7, .contact_fraction = 0.01, .seeds = {31, 32, 33, 34}});
  EXPECT_NEAR(h.mean.back(), 1.030, 0.024);
}

}  // namespace
}  // namespace riser::dem::test
