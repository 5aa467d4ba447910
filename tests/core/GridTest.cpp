#include <gtest/gtest.h>

#include "core/Boundaries.hpp"
#include "core/Config.hpp"
#include "core/Grid.hpp"

using namespace riser::core;

TEST(Grid, SpacingAndIndexing) {
  const Grid g = Grid::uniform(40, 150, 0.05, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(g.dx, 0.05 / 40);
  EXPECT_DOUBLE_EQ(g.dy, 1.0 / 150);
  EXPECT_EQ(g.cells(), 6000u);
  EXPECT_EQ(g.index(3, 2), 83u);
  EXPECT_EQ(g.column(0.05), 39);
  EXPECT_EQ(g.column(-1e-9), 0);
  EXPECT_EQ(g.row(0.5 * g.dy), 0);
  EXPECT_DOUBLE_EQ(g.cellVolume(), g.dx * g.dy * 1e-6);
}

TEST(Grid, FromYamlDefaultsDepthToParticleDiameter) {
  auto cfg = Config::fromString("geometry: {width: 50 mm, height: 1 m, nx: 40, ny: 150}\n");
  const Grid g = Grid::fromYaml(cfg.root().child("geometry"), 1e-6);
  EXPECT_DOUBLE_EQ(g.width, 0.05);
  EXPECT_DOUBLE_EQ(g.depth, 1e-6);
}

TEST(Boundaries, RiserDefaultsAndPeriodicBox) {
  auto cfg = Config::fromString("boundaries: {bottom: {gas_velocity: 46 cm/s}}\n");
  const Boundaries b = Boundaries::fromYaml(cfg.root().child("boundaries"));
  EXPECT_EQ(b.left.kind, BoundaryKind::Wall);
  EXPECT_EQ(b.bottom.kind, BoundaryKind::Inlet);
  EXPECT_DOUBLE_EQ(b.bottom.gas_velocity, 0.46);
  EXPECT_EQ(b.top.kind, BoundaryKind::Outlet);
  EXPECT_FALSE(b.periodicX());
  EXPECT_TRUE(Boundaries::periodicBox().periodicY());
}

// boundaries.bottom.profile: parabolic. The faces carry the profile integrated over each
// face, so their sum is exactly the mean inflow; the peak is 1.5 U (Schaefer & Turek 1996).
TEST(Boundaries, ParabolicInletCarriesTheMeanFlowExactly) {
  auto cfg = Config::fromString("boundaries: {bottom: {gas_velocity: 2 m/s, profile: parabolic}}\n");
  const Boundaries b = Boundaries::fromYaml(cfg.root().child("boundaries"));
  EXPECT_EQ(b.bottom.profile, InletProfile::Parabolic);
  EXPECT_DOUBLE_EQ(b.bottom.peakInletVelocity(), 3.0);
  const double width = 0.41;
  for (int nx : {3, 41, 82}) {
    const double dx = width / nx;
    double flow = 0.0;
    for (int i = 0; i < nx; ++i) flow += b.bottom.inletVelocity(i * dx, (i + 1) * dx, width) * dx;
    EXPECT_NEAR(flow, 2.0 * width, 1e-14) << nx;
  }
  // one face over the whole side: the mean; a narrow face at the centre: the peak
  EXPECT_NEAR(b.bottom.inletVelocity(0.0, width, width), 2.0, 1e-15);
  EXPECT_NEAR(b.bottom.inletVelocity(0.5 * width - 1e-6, 0.5 * width + 1e-6, width), 3.0, 1e-9);
  Boundary uniform;
  uniform.gas_velocity = 0.46;
  EXPECT_EQ(uniform.inletVelocity(0.0, 0.01, width), 0.46);  // exactly: runs without a profile are unchanged
}

// geometry.obstacles: circles and rectangles with their signed distances, and the three
// input errors, each at the item's line.
TEST(Obstacles, ReadWithSignedDistances) {
  auto cfg = Config::fromString(
      "geometry:\n  width: 30 mm\n  height: 40 mm\n  nx: 30\n  ny: 40\n  obstacles:\n"
      "    - {shape: circle, centre: [15 mm, 10 mm], diameter: 2 mm}\n"
      "    - {shape: rectangle, centre: [15 mm, 30 mm], size: [4 mm, 2 mm]}\n");
  const Grid g = Grid::fromYaml(cfg.root().child("geometry"), 1e-3);
  ASSERT_EQ(g.obstacles.size(), 2u);
  EXPECT_NEAR(g.obstacles[0].signedDistance(0.015, 0.010), -0.001, 1e-15);
  EXPECT_NEAR(g.obstacles[0].signedDistance(0.018, 0.010), 0.002, 1e-15);
  EXPECT_NEAR(g.obstacles[1].signedDistance(0.015, 0.030), -0.001, 1e-15);  // nearer the long sides
  EXPECT_NEAR(g.obstacles[1].signedDistance(0.020, 0.030), 0.003, 1e-15);
  EXPECT_NEAR(g.obstacles[1].signedDistance(0.020, 0.035), 0.005, 1e-15);  // corner: Euclidean 3-4-5
  int nearest = -1;
  EXPECT_LT(obstacleDistance(g.obstacles, 0.015, 0.0305, &nearest), 0.0);
  EXPECT_EQ(nearest, 1);
}

TEST(Obstacles, BadInputIsAnErrorAtItsLine) {
  const auto fails = [](const std::string& item, const std::string& what) {
    auto cfg = Config::fromString("geometry:\n  width: 30 mm\n  height: 40 mm\n  nx: 30\n  ny: 40\n  obstacles:\n"
                                  "    - {shape: circle, centre: [15 mm, 10 mm], diameter: 2 mm}\n" + item);
    try {
      Grid::fromYaml(cfg.root().child("geometry"), 1e-3);
      ADD_FAILURE() << "accepted: " << item;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(":8:"), std::string::npos) << m;  // the second item's line
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  fails("    - {shape: ellipse, centre: [15 mm, 30 mm]}\n", unknownName("ellipse", {"circle", "rectangle"}));
  fails("    - {shape: circle, centre: [1 mm, 30 mm], diameter: 2 mm}\n", "must lie inside the domain");
  fails("    - {shape: rectangle, centre: [15 mm, 39 mm], size: [2 mm, 2 mm]}\n", "must lie inside the domain");
  fails("    - {shape: rectangle, centre: [16.5 mm, 10 mm], size: [2 mm, 2 mm]}\n", "overlaps obstacle 0");
  fails("    - {shape: circle, centre: [15 mm, 10 mm], size: [2 mm, 2 mm]}\n", "diameter");
}
