// 3D DEM (issue #19): elastic cube against Enskog, against DSMC in the same cube, wall flux of
// a slab with front/back walls, and a 3D restart and thread count that change no bit. The
// kinetic theory is in cube_box.hpp.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>

#include "core/Config.hpp"
#include "cube_box.hpp"
#include "dsmc/Verification.hpp"

namespace riser::dem::test {
namespace {

// Collision counts are Poisson to a good approximation (collisions of a particle are nearly
// independent over many mean free times), so the relative 1-sigma error is 1/sqrt(C). The
// soft contact removes O(t_c nu) = 1% of the free flight (t_c = t_free/100). Tolerance 3%
// (the issue's): 3 sigma of the sampling (2.3% at C = 1.7e4, 2.7% at 1.25e4) stays inside it
// only with the soft-contact shift below 1%; measured figures in docs/dem.md.
void expectEnskog(const Box3d& b, double collision_times) {
  const Frequency3d f = elasticFrequency3d(b, collision_times);
  const double sigma = 1.0 / std::sqrt(f.collisions);
  ::testing::Test::RecordProperty("ratio", std::to_string(f.measured / f.theory));
  ::testing::Test::RecordProperty("collisions", std::to_string(f.collisions));
  EXPECT_LT(3.0 * sigma, 0.03) << "too few collisions for a 3% test";
  EXPECT_NEAR(f.measured / f.theory, 1.0, 0.03) << "sigma " << sigma;
}

TEST(DemCube, ElasticCollisionFrequencyIsEnskogAtPhi005) {
  expectEnskog({.n_side = 12, .phi = 0.05, .seed = 7}, 20.0);  // N = 1728, C ~ 1.7e4
}

TEST(DemCube, ElasticCollisionFrequencyIsEnskogAtPhi02) {
  expectEnskog({.n_side = 10, .phi = 0.2, .seed = 7}, 25.0);  // N = 1000, C ~ 1.25e4
}

// DEM and DSMC (NTC, Enskog g0, 8 sub-cells through the depth) in the same cube: the same
// particles, volume fraction and temperature, each measured against the same Enskog
// frequency, so their ratio needs no 2D/3D correction. Tolerance: 3 combined Poisson sigmas
// sqrt(1/C_dem + 1/C_dsmc), plus the DEM's soft-contact shift t_c nu = 1%.
TEST(DemCube, CollisionFrequencyAgreesWithDsmcInTheSameCube) {
  const double phi = 0.05;
  const Frequency3d dem = elasticFrequency3d({.n_side = 12, .phi = phi, .seed = 7}, 20.0);
  core::Config cfg =
      core::Config::fromFile(std::string(RISER_SOURCE_DIR) + "/inputs/verification/collision_frequency_3d.yaml");
  for (const std::string& s : {"particles.diameter=" + std::to_string(D3), "particles.density=" + std::to_string(RHO3),
                               "box.granular_temperature=" + std::to_string(THETA3),
                               "box.solids_fraction=" + std::to_string(phi), std::string("run.seed=7")})
    cfg.set(s);
  const auto dsmc = dsmc::verification::runVerification("collision_frequency_3d", cfg);
  const double dsmc_ratio = dsmc.measured / dsmc.theory, dem_ratio = dem.measured / dem.theory;
  // DSMC events: 5e4 parcels x 100 real each... counted per parcel: 4 collisions per parcel.
  const double dsmc_events = 0.5 * 50000.0 * 4.0;
  const double sigma = std::sqrt(1.0 / dem.collisions + 1.0 / dsmc_events);
  RecordProperty("dem_ratio", std::to_string(dem_ratio));
  RecordProperty("dsmc_ratio", std::to_string(dsmc_ratio));
  EXPECT_NEAR(dem_ratio / dsmc_ratio, 1.0, 3.0 * sigma + 0.01) << "sigma " << sigma;
}

// Elastic slab of depth 7.5 d with front/back walls (periodic in x, y), phi = 0.005: the
// centres that reach a wall per area and time are n_w sqrt(theta_z/(2 pi)) (Chapman &
// Cowling 1970, sec. 3.42), n_w the centres' density at contact. For finite spheres the
// contact theorem gives n_w = n Z with Z = p/(n m theta) = 1 + 4 phi g0 (Carnahan-Starling,
// 1.020 here), n = N/(L^2 (depth - d)) (the centres fill [d/2, depth - d/2]; the layering
// near the walls moves the mean density from the bulk one by O((Z - 1) d/depth) = 0.3%).
// Contacts last t_c = 3e-3 of the mean time between hits (t_c,wall = sqrt 2 t_c): <= 0.4%
// less free flight. Tolerance 4 Poisson sigmas of the expected count (as dsmc's slab test).
TEST(DemSlab, FrontBackWallHitsMatchTheKineticTheoryWallFlux) {
  const double phi = 0.005, depth = 7.5 * D3;
  const double theta = THETA3;
  const double wall_rate = 2.0 * std::sqrt(theta / (2.0 * core::PI)) / (depth - D3);  // per particle
  const double t_c = 3.0e-3 / (wall_rate + enskogFrequency(phi, theta));
  auto dem = makeBox3d({.n_side = 18, .phi = phi, .steps = 20.0, .depth = depth, .layers = 3, .seed = 3}, t_c);
  const double n = static_cast<double>(dem->parcels().size());
  const double area = dem->parcels().size() / (numberDensity3(phi) * (depth - D3));
  const std::uint64_t h0 = dem->counters().total_wall_collisions;
  const double t0 = dem->time(), t_run = 1.0e4 / (n * wall_rate);  // ~1e4 hits
  double theta_z = 0.0;
  const int samples = 10;
  for (int k = 1; k <= samples; ++k) {
    while (dem->time() - t0 < t_run * k / samples) dem->step(dem->timeStep());
    double s = 0.0;
    for (double w : dem->parcels().w()) s += w * w;
    theta_z += s / n / samples;
  }
  const double z = 1.0 + 4.0 * phi * dsmc::carnahanStarling(phi);
  const double expected = 2.0 * area * numberDensity3(phi) * z * std::sqrt(theta_z / (2.0 * core::PI)) *
                          (dem->time() - t0);
  const double hits = static_cast<double>(dem->counters().total_wall_collisions - h0);
  RecordProperty("hits", std::to_string(hits));
  RecordProperty("ratio", std::to_string(hits / expected));
  EXPECT_NEAR(hits / expected, 1.0, 4.0 / std::sqrt(expected));
}

/// Positions, velocities, spins and counters of every particle after `steps` steps of a
/// frictional inelastic slab with walls (contacts with springs, wall contacts, z motion).
std::vector<double> slabState(const DemStep& dem) {
  std::vector<double> out;
  const particles::Parcels& p = dem.parcels();
  for (std::size_t k = 0; k < p.size(); ++k)
    for (double v : {p.x()[k], p.y()[k], p.z()[k], p.u()[k], p.v()[k], p.w()[k], dem.omegaX()[k], dem.omegaY()[k],
                     dem.omegaZ()[k]})
      out.push_back(v);
  out.push_back(static_cast<double>(dem.counters().total_collisions));
  out.push_back(static_cast<double>(dem.counters().total_wall_collisions));
  out.push_back(static_cast<double>(dem.counters().total_contact_steps));
  return out;
}

const Box3d DENSE_SLAB{.n_side = 8, .phi = 0.2, .e = 0.7, .depth = 5.0 * D3, .layers = 3, .friction = 0.3, .seed = 5};

TEST(DemSlab, OneAndTwoThreadsAreBitIdentical) {
  const int before = omp_get_max_threads();
  std::vector<double> state[2];
  std::uint64_t walls = 0, contacts = 0;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    auto dem = makeBox3d(DENSE_SLAB);
    for (int k = 0; k < 6000; ++k) dem->step(dem->timeStep());  // ~2 collision times
    state[t - 1] = slabState(*dem);
    walls = dem->counters().total_wall_collisions;
    contacts = dem->counters().total_contact_steps;
  }
  omp_set_num_threads(before);
  EXPECT_GT(walls, 10u);       // front/back walls were hit (~40 expected)
  EXPECT_GT(contacts, 1000u);  // springs carried over many steps
  ASSERT_EQ(state[0].size(), state[1].size());
  for (std::size_t k = 0; k < state[0].size(); ++k) ASSERT_EQ(state[0][k], state[1][k]) << "value " << k;
}

// Save after 1500 steps, restore into a freshly built box of the same case (different
// particles, so everything must come from the file), 1500 more: bit-identical to 3000 straight.
TEST(DemSlab, RestartIsBitIdentical) {
  auto straight = makeBox3d(DENSE_SLAB);
  for (int k = 0; k < 3000; ++k) straight->step(straight->timeStep());
  auto first = makeBox3d(DENSE_SLAB);
  for (int k = 0; k < 1500; ++k) first->step(first->timeStep());
  ASSERT_GT(first->contacts().size(), 0u);
  Box3d other = DENSE_SLAB;
  other.seed = 99;
  auto second = makeBox3d(other);
  restartInto(*first, *second, "riser_dem3d_restart.h5");
  for (int k = 0; k < 1500; ++k) second->step(second->timeStep());
  const auto a = slabState(*straight), b = slabState(*second);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "value " << k;
  EXPECT_NE(a[2], slabState(*makeBox3d(DENSE_SLAB))[2]);  // z has moved
}

}  // namespace
}  // namespace riser::dem::test

namespace riser::dem::test {
namespace {
// The head-on restitution the 3D Haff test feeds its theory: within the velocity-Verlet
// bound 2 zeta omega dt (docs/dem.md; omega dt = pi/30 at 30 steps per contact) of the input.
TEST(DemCube, IntegratedRestitutionIsTheInputWithinTheStepError) {
  for (double e : {0.9, 0.7}) {
    const double e_int = integratedRestitution({.e = e});
    RecordProperty("e_" + std::to_string(e), std::to_string(e_int));
    EXPECT_NEAR(e_int, e, 2.0 * dampingRatio(e) * core::PI / 30.0) << "e = " << e;
  }
}
}  // namespace
}  // namespace riser::dem::test
