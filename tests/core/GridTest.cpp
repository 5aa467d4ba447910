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
