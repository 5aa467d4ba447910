// Spatial cluster detection (seed 001 sec. 3.1/4.3, seed 003) on planted elliptical blobs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Constants.hpp"
#include "postproc/Clusters.hpp"

namespace riser::postproc {
namespace {

struct Blob {
  double cx, cy, a, b, angle;  // centre (m), semi-axes (m), orientation (rad)
  double value;                // solids fraction inside
  bool core;                   // one cell raised above 0.4 at the centre
};

constexpr double BACKGROUND = 0.01;

/// Cells whose centre lies inside the ellipse get the blob's value.
std::vector<double> plant(const core::Grid& g, const std::vector<Blob>& blobs) {
  std::vector<double> eps(g.cells(), BACKGROUND);
  for (const Blob& b : blobs) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double x = g.xCentre(i) - b.cx, y = g.yCentre(j) - b.cy;
        const double p = x * std::cos(b.angle) + y * std::sin(b.angle), q = -x * std::sin(b.angle) + y * std::cos(b.angle);
        if ((p * p) / (b.a * b.a) + (q * q) / (b.b * b.b) <= 1.0) eps[g.index(i, j)] = b.value;
      }
    }
    if (b.core) eps[g.index(g.column(b.cx), g.row(b.cy))] = 0.5;
  }
  return eps;
}

double perimeter(double a, double b) {  // Ramanujan's approximation, relative error < 1e-5 here
  return core::PI * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
}

class PlantedEllipses : public ::testing::Test {
 protected:
  const core::Grid grid = core::Grid::uniform(200, 200, 0.2, 0.2, 1e-3);  // 1 mm cells
  // Centres on cell centres so that the planted sets are symmetric about them.
  const std::vector<Blob> blobs{{0.0505, 0.0505, 0.020, 0.008, 0.0, 0.3, true},
                                {0.1405, 0.0605, 0.015, 0.015, 0.0, 0.3, true},
                                {0.1005, 0.1505, 0.025, 0.010, core::PI / 6, 0.3, false}};
};

TEST_F(PlantedEllipses, CountAreaAspectRatio) {
  const std::vector<double> eps = plant(grid, blobs);
  ClusterFinder finder(grid, 1600.0);
  ClusterCriterion k;
  k.threshold = 0.2;
  const std::vector<Cluster> found = finder.find(eps, k);
  ASSERT_EQ(found.size(), 3u);
  for (const Blob& b : blobs) {
    const auto it = std::min_element(found.begin(), found.end(), [&](const Cluster& p, const Cluster& q) {
      return std::hypot(p.x - b.cx, p.y - b.cy) < std::hypot(q.x - b.cx, q.y - b.cy);
    });
    // Cells differ from the ellipse only where they cut its boundary: those lie within
    // sqrt(2)/2 dx of the curve, so the area error is at most sqrt(2) dx * perimeter.
    EXPECT_NEAR(it->area, core::PI * b.a * b.b, std::sqrt(2.0) * grid.dx * perimeter(b.a, b.b));
    // Aspect ratio of the moment-equivalent ellipse within 5 %.
    EXPECT_NEAR(it->aspect_ratio, b.a / b.b, 0.05 * b.a / b.b);
    EXPECT_NEAR(it->x, b.cx, 0.5 * grid.dx);
    EXPECT_NEAR(it->y, b.cy, 0.5 * grid.dx);
    // Mass = rho_s * sum eps * cell volume; holdup = mean eps over the cells.
    const double sum_eps = it->holdup * it->cells;
    EXPECT_NEAR(it->mass, 1600.0 * sum_eps * grid.cellVolume(), 1e-12 * it->mass);
  }
}

TEST_F(PlantedEllipses, DenseCoreAndMinimumArea) {
  const std::vector<double> eps = plant(grid, blobs);
  ClusterFinder finder(grid, 1600.0);
  ClusterCriterion k;
  k.threshold = 0.2;
  k.core_threshold = 0.4;  // seed 001: one cell above 0.4; the third blob has none
  EXPECT_EQ(finder.find(eps, k).size(), 2u);
  k.core_threshold = 0.0;
  k.min_area = 0.9 * core::PI * 0.015 * 0.015;  // the 15 mm circle passes, the 20 x 8 mm ellipse does not
  const auto& big = finder.find(eps, k);
  ASSERT_EQ(big.size(), 2u);
  for (const Cluster& c : big) EXPECT_GT(c.area, k.min_area);
  // Rejected regions are unlabelled.
  EXPECT_EQ(finder.labels()[grid.index(grid.column(0.0505), grid.row(0.0505))], -1);
}

TEST(ClusterFinder, EightConnectivity) {
  const core::Grid g = core::Grid::uniform(6, 6, 0.006, 0.006, 1e-3);
  std::vector<double> eps(g.cells(), 0.0);
  eps[g.index(1, 1)] = eps[g.index(2, 2)] = eps[g.index(3, 3)] = 0.5;  // a diagonal line
  eps[g.index(5, 0)] = 0.5;                                            // an isolated cell
  ClusterFinder finder(g, 1000.0);
  ClusterCriterion k;
  const auto& found = finder.find(eps, k);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].cells + found[1].cells, 4);
  // The diagonal line's moment ellipse is elongated along the diagonal.
  const Cluster& line = found[0].cells == 3 ? found[0] : found[1];
  EXPECT_GT(line.aspect_ratio, 2.0);
  EXPECT_NEAR(line.x, g.xCentre(2), 1e-12);
}

TEST(ClusterFinder, LocalThresholdAndWeightedVelocity) {
  const core::Grid g = core::Grid::uniform(4, 4, 0.004, 0.004, 1e-3);
  std::vector<double> eps(g.cells(), 0.001), threshold(g.cells(), 0.002), u(g.cells(), 0.0), v(g.cells(), 0.0),
      theta(g.cells(), 0.0);
  eps[g.index(1, 1)] = 0.003;  // above its local threshold
  eps[g.index(2, 1)] = 0.009;
  v[g.index(1, 1)] = 1.0;
  v[g.index(2, 1)] = -1.0;
  theta[g.index(1, 1)] = 4.0;
  threshold[g.index(2, 2)] = 0.0005;  // a cell that is above only because its threshold is low
  ClusterFinder finder(g, 1000.0);
  ClusterCriterion k;
  k.local_threshold = threshold;
  const auto& found = finder.find(eps, k, u, v, theta);
  ASSERT_EQ(found.size(), 1u);  // (2,2) touches (1,1) and (2,1) diagonally/vertically: one region
  EXPECT_EQ(found[0].cells, 3);
  // eps-weighted velocity: (0.003*1 - 0.009*1 + 0.001*0) / 0.013
  EXPECT_NEAR(found[0].v, -0.006 / 0.013, 1e-12);
  EXPECT_NEAR(found[0].theta, 0.012 / 0.013, 1e-12);
}

}  // namespace
}  // namespace riser::postproc
