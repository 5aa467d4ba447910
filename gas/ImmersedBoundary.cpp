#include "gas/ImmersedBoundary.hpp"

#include <algorithm>
#include <cmath>

namespace riser::gas {
namespace {

using core::obstacleDistance;

// Fraction t in (0, 1] of the segment a → a + t (b − a) at which the signed distance changes
// sign, φ(a) > 0 ≥ φ(b): bisection (60 halvings reach round-off for any body shape).
double crossing(const std::vector<core::Obstacle>& obs, double ax, double ay, double bx, double by) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (obstacleDistance(obs, ax + mid * (bx - ax), ay + mid * (by - ay)) > 0.0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Classifies the faces at points (x0 + i hx, y0 + j hy), i in [i_lo, i_hi), j in [j_lo, j_hi)
// of an array with row stride `stride`; neighbours are one spacing hx (east/west) or hy
// (north/south) away.
ImmersedFaces classify(const std::vector<core::Obstacle>& obs, double x0, double y0, double hx, double hy, int i_lo,
                       int i_hi, int j_lo, int j_hi, std::size_t stride) {
  ImmersedFaces out;
  const double reach = std::max(hx, hy);
  const double step[4][2] = {{hx, 0.0}, {-hx, 0.0}, {0.0, hy}, {0.0, -hy}};  // east, west, north, south
  for (int j = j_lo; j < j_hi; ++j) {
    for (int i = i_lo; i < i_hi; ++i) {
      const double x = x0 + i * hx, y = y0 + j * hy;
      const std::size_t f = static_cast<std::size_t>(i) + stride * static_cast<std::size_t>(j);
      int nearest = -1;
      const double phi = obstacleDistance(obs, x, y, &nearest);
      if (phi <= 0.0) {
        out.solid.push_back(f);
        out.solid_obstacle.push_back(nearest);
        continue;
      }
      if (phi > reach) continue;  // no neighbour can be inside
      CutFace cut{f, nearest, {1.0, 1.0, 1.0, 1.0}};
      bool any = false;
      for (int d = 0; d < 4; ++d) {
        const double nx = x + step[d][0], ny = y + step[d][1];
        if (obstacleDistance(obs, nx, ny) > 0.0) continue;
        cut.theta[d] = std::max(crossing(obs, x, y, nx, ny), ImmersedBoundary::THETA_MIN);
        any = true;
      }
      if (any) out.cut.push_back(cut);
    }
  }
  return out;
}

}  // namespace

ImmersedBoundary::ImmersedBoundary(const core::Grid& grid, int iu_lo, int iu_hi, int jv_lo, int jv_hi)
    : m_obstacles(grid.obstacles.size()) {
  if (empty()) return;
  const int nx = grid.nx, ny = grid.ny;
  const std::size_t su = static_cast<std::size_t>(nx) + 1, sv = static_cast<std::size_t>(nx);
  m_u = classify(grid.obstacles, 0.0, 0.5 * grid.dy, grid.dx, grid.dy, iu_lo, iu_hi, 0, ny, su);
  m_v = classify(grid.obstacles, 0.5 * grid.dx, 0.0, grid.dx, grid.dy, 0, nx, jv_lo, jv_hi, sv);
}

}  // namespace riser::gas
