#include "core/Obstacle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace riser::core {

SurfaceQuery Obstacle::surface(double px, double py) const {
  const double dx = px - x, dy = py - y;
  if (shape == ObstacleShape::Circle) {
    const double rho = std::hypot(dx, dy);
    if (rho == 0.0) return {-0.5 * width, 1.0, 0.0};
    return {rho - 0.5 * width, dx / rho, dy / rho};
  }
  // Box: q = |p − c| − half extents; outside |max(q, 0)|, inside max(q_x, q_y) (Quilez's box SDF).
  const double qx = std::abs(dx) - 0.5 * width, qy = std::abs(dy) - 0.5 * height;
  const double sx = dx < 0.0 ? -1.0 : 1.0, sy = dy < 0.0 ? -1.0 : 1.0;
  if (qx > 0.0 || qy > 0.0) {
    // Outside: towards the nearest point of a face (one of q_x, q_y > 0) or of a corner (both).
    const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0), len = std::hypot(ox, oy);
    return {len, sx * ox / len, sy * oy / len};
  }
  // Inside (or on the surface): the nearest face is the one of the larger q.
  return qx >= qy ? SurfaceQuery{qx, sx, 0.0} : SurfaceQuery{qy, 0.0, sy};
}

double obstacleDistance(const std::vector<Obstacle>& obstacles, double px, double py, int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  int k_best = -1;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const double d = obstacles[k].signedDistance(px, py);
    if (d < best) { best = d; k_best = static_cast<int>(k); }
  }
  if (nearest) *nearest = k_best;
  return best;
}

bool overlapsObstacle(const std::vector<Obstacle>& obstacles, double px, double py, double r) {
  return obstacleDistance(obstacles, px, py) < r;
}

namespace {

Obstacle readOne(const Node& item) {
  const std::string shape = item.choice("shape", {"circle", "rectangle"}, "circle", "obstacle shape");
  const std::vector<double> c = item.requiredQuantities("centre", "m", {}, "centre [x, y] of the obstacle");
  if (c.size() != 2) item.fail("centre", "needs two components [x, y]");
  if (shape == "circle") {
    return Obstacle::circle(c[0], c[1], item.quantity("diameter", "m", Range::positive(), "circle diameter"));
  }
  const std::vector<double> s = item.requiredQuantities("size", "m", Range::positive(), "rectangle extents [along x, along y]");
  if (s.size() != 2) item.fail("size", "needs two components [along x, along y]");
  return Obstacle::rectangle(c[0], c[1], s[0], s[1]);
}

// Two bodies overlap when one's surface reaches into the other: circle–circle by the centre
// distance, box–box by the intervals, circle–box by the box's distance to the circle centre.
bool overlap(const Obstacle& a, const Obstacle& b) {
  if (a.shape == ObstacleShape::Circle) return b.signedDistance(a.x, a.y) < 0.5 * a.width;
  if (b.shape == ObstacleShape::Circle) return a.signedDistance(b.x, b.y) < 0.5 * b.width;
  return std::abs(a.x - b.x) < 0.5 * (a.width + b.width) && std::abs(a.y - b.y) < 0.5 * (a.height + b.height);
}

}  // namespace

std::vector<Obstacle> readObstacles(const Node& geometry, double width, double height, double dx, double dy) {
  std::vector<Obstacle> out;
  for (const Node& item : geometry.items("obstacles")) {
    const Obstacle o = readOne(item);
    const double clear_x = 2.0 * dx, clear_y = 2.0 * dy;
    if (o.x - 0.5 * o.width < clear_x || o.x + 0.5 * o.width > width - clear_x || o.y - 0.5 * o.height < clear_y ||
        o.y + 0.5 * o.height > height - clear_y) {
      item.fail("centre", fmt::format("the obstacle must lie inside the domain [0, {:g}] x [0, {:g}] m with two cells "
                                      "({:g} m, {:g} m) to spare at every side",
                                      width, height, clear_x, clear_y));
    }
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (overlap(o, out[k])) {
        item.fail("centre", fmt::format("overlaps obstacle {} (geometry.obstacles.{}): their forces could not be "
                                        "told apart",
                                        k, k));
      }
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace riser::core
