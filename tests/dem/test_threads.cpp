// OpenMP: the DEM step gives bit-identical results for 1 and 2 threads (contact records are
// merged in (id_lo, id_hi) order before any force is added, DemStep.hpp).
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "core/Random.hpp"
#include "core/RandomStreams.hpp"
#include "dem_test_util.hpp"

namespace riser::dem::test {
namespace {

struct Snapshot {
  std::vector<double> state;  // x, y, u, v, w, omega_x, omega_y, omega_z of every particle
  std::uint64_t collisions = 0, wall_collisions = 0, contact_steps = 0;
  std::uint64_t bonding = 0;  // new bonds + re-collisions of bonded pairs
  std::size_t contacts = 0;
};

/// 600 frictional particles packed (gaps 0.02 d) with random velocities on the floor of a
/// walled box under gravity: lasting contacts (tangential springs at the Coulomb limit),
/// wall contacts and fresh collisions within a few thousand steps.
Snapshot settle(int threads) {
  omp_set_num_threads(threads);
  DemStepSetup s;
  const double width = 30 * DIAMETER, height = 60 * DIAMETER;
  s.grid = core::Grid::uniform(6, 12, width, height, DIAMETER);
  s.sides = core::Boundaries{};  // four walls
  s.dem.steps_per_contact = 30.0;
  s.contact = linearLaw(0.7, 0.15, 0.33);
  s.reference_diameter = DIAMETER;
  s.reference_density = DENSITY;
  s.gravity = {0.0, -9.80665};
  DemStep dem(std::move(s));
  for (int k = 0; k < 600; ++k) {
    core::RandomStream rng(5, core::Stream::Test, 0, static_cast<std::uint64_t>(k));
    const double x = (k % 20 + 5.0) * 1.02 * DIAMETER, y = (k / 20) * 1.02 * DIAMETER + 0.51 * DIAMETER;
    dem.add({.state = {.x = x, .y = y, .u = 0.3 * rng.normal(), .v = 0.3 * rng.normal(), .w = 0.0,
                       .diameter = DIAMETER, .density = DENSITY}});
  }
  for (int k = 0; k < 3000; ++k) dem.step(dem.timeStep());
  Snapshot out;
  const particles::Parcels& p = dem.parcels();
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (double v : {p.x()[k], p.y()[k], p.u()[k], p.v()[k], p.w()[k], dem.omegaX()[k], dem.omegaY()[k],
                     dem.omegaZ()[k]})
      out.state.push_back(v);
  }
  out.collisions = dem.counters().total_collisions;
  out.wall_collisions = dem.counters().total_wall_collisions;
  out.contact_steps = dem.counters().total_contact_steps;
  out.bonding = dem.counters().total_new_bonds + dem.counters().total_bonded_recollisions;
  out.contacts = dem.touchingContacts();
  return out;
}

}  // namespace

TEST(DemThreads, OneAndTwoThreadsAreBitIdentical) {
  const int before = omp_get_max_threads();
  const Snapshot one = settle(1), two = settle(2);
  omp_set_num_threads(before);
  EXPECT_GT(one.collisions, 100u);  // the test exercises contacts, walls and persistent springs
  EXPECT_GT(one.wall_collisions, 10u);
  EXPECT_GT(one.contacts, 5u);
  EXPECT_GT(one.contact_steps, 20 * one.collisions);  // contacts last ~30 steps: springs carried over
  RecordProperty("collisions", std::to_string(one.collisions));
  EXPECT_EQ(one.collisions, two.collisions);
  EXPECT_EQ(one.wall_collisions, two.wall_collisions);
  EXPECT_EQ(one.contact_steps, two.contact_steps);
  EXPECT_EQ(one.bonding, 0u);  // no cohesion: collisions make no bonds
  EXPECT_EQ(one.contacts, two.contacts);
  ASSERT_EQ(one.state.size(), two.state.size());
  for (std::size_t k = 0; k < one.state.size(); ++k) ASSERT_EQ(one.state[k], two.state[k]) << "value " << k;
}

}  // namespace riser::dem::test
