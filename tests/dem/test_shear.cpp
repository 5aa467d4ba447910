// DEM with Lees-Edwards images (issue #19): the neighbour list across the sliding faces,
// momentum across the shear boundary, threads and restart. The steady temperature against
// kinetic theory is in test_shear_long.cpp (label long).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "core/Random.hpp"
#include "core/RandomStreams.hpp"
#include "dem/NeighbourList.hpp"
#include "shear_box.hpp"

namespace riser::dem::test {
namespace {

// 512 spheres, e = 0.9, phi = 0.05, at the Grad steady shear rate.
const Box3d SMALL{.n_side = 8, .e = 0.9, .shear_rate = shearRateFor(0.9, 0.05)};

// Every pair closer than the list range, by brute force over all pairs with the sliding
// image, is listed, for offsets across the whole period, in a box of 6 x 6 x 6 cells.
TEST(DemShear, ListHoldsEveryPairAcrossTheSlidingFaces) {
  const double side = 12.0, d = 1.0, skin = 0.1;
  const std::size_t n = 900;
  std::vector<double> x(n), y(n), z(n), diameter(n, d);
  for (std::size_t k = 0; k < n; ++k) {
    core::RandomStream rng(3, core::Stream::Test, 0, k);
    x[k] = side * rng.uniform(), y[k] = side * rng.uniform(), z[k] = side * rng.uniform();
  }
  particles::LeesEdwards shear(1.0, side, side);
  for (double offset : {0.0, 0.3, 2.0, 5.99, 6.0, 7.7, 11.95}) {
    shear.setOffset(offset);
    NeighbourBox box{side, side, side, true, true, true, &shear};
    NeighbourList list;
    list.build(box, {x, y, z, diameter}, 0.0, skin, 0.0);
    ASSERT_GT(list.cells(0), 2);
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (const NeighbourPair& p : list.pairs()) {
      const auto key = std::minmax(p.i, p.j);
      EXPECT_TRUE(listed.insert(key).second) << "pair listed twice, offset " << offset;
    }
    std::size_t expected = 0, across = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        const Separation s = separation(box, x[i], y[i], z[i], x[j], y[j], z[j]);
        if (s.dx * s.dx + s.dy * s.dy + s.dz * s.dz >= (d + skin) * (d + skin)) continue;
        ++expected;
        across += s.du != 0.0;
        EXPECT_TRUE(listed.count({i, j})) << i << ", " << j << " not listed at offset " << offset;
      }
    EXPECT_EQ(listed.size(), expected);
    EXPECT_GT(across, 10u);  // the faces are really crossed by listed pairs
  }
}

// Contacts conserve momentum, and a crossing changes u by -+ gamma L_y: the lab momentum
// in x changes by m gamma L_y (down - up) and nothing else; y and z are conserved. The
// peculiar kinetic energy stays near the steady 3 theta/2 (heating balances cooling).
TEST(DemShear, ImagesConserveMomentumAcrossTheShearBoundary) {
  auto dem = makeShearedCube(SMALL);
  const double m = RHO3 * sphereVolume3(), jump = m * SMALL.shear_rate * dem->leesEdwards()->height();
  const Eigen::Vector3d p0 = dem->momentum();
  double scale = 0.0;  // sum of m |u|: the round-off scale of the sums
  for (double u : dem->parcels().u()) scale += m * std::abs(u);
  for (int k = 0; k < 6000; ++k) dem->step(dem->timeStep());
  const auto& crossed = dem->shearCrossings();
  EXPECT_GT(crossed.up + crossed.down, 50u);
  EXPECT_GT(dem->counters().total_collisions, 200u);
  const Eigen::Vector3d p = dem->momentum();
  const double shifted = jump * (static_cast<double>(crossed.down) - static_cast<double>(crossed.up));
  EXPECT_NEAR(p.x() - p0.x(), shifted, 1e-12 * scale);
  EXPECT_NEAR(p.y(), p0.y(), 1e-12 * scale);
  EXPECT_NEAR(p.z(), p0.z(), 1e-12 * scale);
}

std::vector<double> state(const DemStep& dem) {
  const particles::Parcels& p = dem.parcels();
  std::vector<double> s;
  for (std::size_t k = 0; k < p.size(); ++k)
    for (double q : {p.x()[k], p.y()[k], p.z()[k], p.u()[k], p.v()[k], p.w()[k]}) s.push_back(q);
  s.push_back(dem.leesEdwards()->offset());
  s.push_back(static_cast<double>(dem.counters().total_collisions));
  return s;
}

TEST(DemShear, BitIdenticalForOneAndTwoThreads) {
  std::vector<double> s[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    auto dem = makeShearedCube(SMALL);
    for (int k = 0; k < 3000; ++k) dem->step(dem->timeStep());
    s[threads - 1] = state(*dem);
  }
  omp_set_num_threads(1);
  ASSERT_EQ(s[0].size(), s[1].size());
  for (std::size_t k = 0; k < s[0].size(); ++k) ASSERT_EQ(s[0][k], s[1][k]) << "value " << k;
}

// Saved after 1500 steps, restored into a box built from other particles: the offset and the
// crossings come from the file, and 1500 more steps are 3000 straight, bit for bit.
TEST(DemShear, RestartIsBitIdentical) {
  auto straight = makeShearedCube(SMALL);
  for (int k = 0; k < 3000; ++k) straight->step(straight->timeStep());
  auto first = makeShearedCube(SMALL);
  for (int k = 0; k < 1500; ++k) first->step(first->timeStep());
  Box3d other = SMALL;
  other.seed = 7;
  auto second = makeShearedCube(other);
  restartInto(*first, *second, "riser_dem_shear_restart.h5");
  EXPECT_EQ(second->shearCrossings().up, first->shearCrossings().up);
  for (int k = 0; k < 1500; ++k) second->step(second->timeStep());
  const auto a = state(*straight), b = state(*second);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "value " << k;
}

TEST(DemShear, NeedsPeriodicXAndY) {
  DemStepSetup s;
  s.grid = core::Grid::uniform(4, 4, 0.02, 0.02, 0.02);
  s.sides = core::Boundaries{};  // walls
  s.shear_rate = 10.0;
  s.contact = linearLaw(0.9);
  try {
    DemStep dem(std::move(s));
    ADD_FAILURE() << "a sheared box with walls was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Lees-Edwards"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace riser::dem::test
