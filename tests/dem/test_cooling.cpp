// Many-particle DEM against kinetic theory of the in-plane gas: the collision frequency of an
// elastic box and Haff's cooling law. DEM particles have their centres in the x-y plane,
// so contacts have in-plane normals and the gas is a 2D hard-disk gas for collisions
// (docs/dem.md): with n the number per area, g0 = (1 - 7 phi/16)/(1 - phi)^2 (Henderson) and
// theta the in-plane temperature (variance of u and v), the per-particle collision frequency
// is nu = 2 d n g0 sqrt(pi theta) and, frictionless, d theta/dt = -(1 - e^2) nu theta / 2, i.e.
// theta = theta0/(1 + t/tau)^2 with 1/tau = (1 - e^2) nu0 / 4 (derivation in docs/dem.md).

#include <gtest/gtest.h>

#include <cmath>

#include "core/Random.hpp"
#include "core/RandomStreams.hpp"
#include "dem_test_util.hpp"

namespace riser::dem {
namespace {

constexpr double D = 1.0e-3, RHO = 2500.0, THETA0 = 1.0e-2, PHI = 0.05;

double henderson(double phi) { return (1.0 - 7.0 * phi / 16.0) / ((1.0 - phi) * (1.0 - phi)); }
double numberDensity(double phi) { return phi / (core::PI * D * D / 4.0); }
double collisionFrequency(double phi, double theta) {
  return 2.0 * D * numberDensity(phi) * henderson(phi) * std::sqrt(core::PI * theta);
}

/// Frictionless linear contacts with t_c = t_free / 100 (t_free = 1/nu0), 30 steps per contact.
std::unique_ptr<DemPhase> emptyBox(double side, double e, double contact_fraction) {
  const double m_eff = 0.5 * RHO * core::PI * D * D * D / 6.0;
  const double t_c = contact_fraction / collisionFrequency(PHI, THETA0);
  LinearSpringDashpotParams p;
  p.restitution = e;
  p.friction = 0.0;
  const double zeta = dampingRatio(e);
  p.normal_stiffness = m_eff * core::PI * core::PI / (t_c * t_c) / (1.0 - zeta * zeta);  // t_c = pi/omega_d
  DemPhaseSetup s;
  s.grid = core::Grid::uniform(4, 4, side, side, D);
  s.sides = core::Boundaries::periodicBox();
  s.dem.steps_per_contact = 30.0;
  s.contact = std::make_unique<LinearSpringDashpot>(p);
  s.reference_diameter = D;
  s.reference_density = RHO;
  return std::make_unique<DemPhase>(std::move(s));
}

/// n_side^2 particles on a jittered square lattice with Maxwellian in-plane velocities (zero
/// mean), relaxed elastically for 5 collision times so the pair structure is that of the
/// equilibrium disk gas, then handed to a box with restitution e.
std::unique_ptr<DemPhase> makeBox(int n_side, double e, std::uint64_t seed, double contact_fraction = 0.01) {
  const int n = n_side * n_side;
  const double side = std::sqrt(n / numberDensity(PHI));
  auto warm = emptyBox(side, 1.0, contact_fraction);
  const double pitch = side / n_side, jitter = 0.5 * (pitch - D) * 0.9;
  std::vector<double> u(n), v(n);
  double mu = 0.0, mv = 0.0;
  for (int k = 0; k < n; ++k) {
    core::RandomStream rng(seed, core::Stream::DemInitial, 0, static_cast<std::uint64_t>(k));
    u[k] = std::sqrt(THETA0) * rng.normal();
    v[k] = std::sqrt(THETA0) * rng.normal();
    mu += u[k] / n, mv += v[k] / n;
  }
  for (int k = 0; k < n; ++k) {
    core::RandomStream rng(seed, core::Stream::Verification, 0, static_cast<std::uint64_t>(k));
    const double x = (k % n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double y = (k / n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    warm->add({{.x = x, .y = y, .u = u[k] - mu, .v = v[k] - mv, .diameter = D, .density = RHO}});
  }
  const double t_warm = 5.0 / collisionFrequency(PHI, THETA0);
  while (warm->time() < t_warm) warm->step(warm->timeStep());
  if (e == 1.0) return warm;
  auto dem = emptyBox(side, e, contact_fraction);
  const dsmc::Parcels& p = warm->parcels();
  for (std::size_t k = 0; k < p.size(); ++k)
    dem->add({{.x = p.x()[k], .y = p.y()[k], .u = p.u()[k], .v = p.v()[k], .diameter = D, .density = RHO}});
  return dem;
}

double inPlaneTemperature(const DemPhase& dem) {
  const auto u = dem.parcels().u(), v = dem.parcels().v();
  double s = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) s += u[k] * u[k] + v[k] * v[k];
  return s / (2.0 * static_cast<double>(u.size()));  // mean velocity is zero (momentum conserved)
}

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

/// tau from the fit of sqrt(theta0/theta) - 1 = t/tau through the origin over t < 1.5 tau,
/// divided by Haff's tau.
double haffTauRatio(int n_side, double e, std::uint64_t seed, double contact_fraction) {
  auto dem = makeBox(n_side, e, seed, contact_fraction);
  const double theta0 = inPlaneTemperature(*dem);
  const double tau = 4.0 / ((1.0 - e * e) * collisionFrequency(PHI, theta0));
  const double t0 = dem->time();
  double sxy = 0.0, sxx = 0.0;
  const int samples = 30;
  for (int k = 1; k <= samples; ++k) {
    const double t = 1.5 * tau * k / samples;
    while (dem->time() - t0 < t) dem->step(dem->timeStep());
    const double y = std::sqrt(theta0 / inPlaneTemperature(*dem)) - 1.0;
    sxy += (dem->time() - t0) * y;
    sxx += (dem->time() - t0) * (dem->time() - t0);
  }
  return sxx / sxy / tau;
}

TEST(HomogeneousCooling, FollowsHaffLaw) {
  // e = 0.9, phi = 0.05, N = 1024, two independent initial states, t_c = t_free/100.
  // Expected deviations: soft contact (rate shift O(t_c nu) = 1%), 2D a2 = -0.012 changes the
  // cooling rate by 3 a2/16 = -0.2%, and the replica scatter of the fitted tau, measured as
  // 3.7% (s.d.) at N = 256 and so ~1.9% per run at N = 1024 (1/sqrt(N)), 1.3% for the mean
  // of two. Tolerance 5% (the required bound; about 3 standard errors plus the bias).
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
