#include "particles/ObstacleContacts.hpp"

namespace riser::particles {
namespace {

/// Seed 000 Eq. (17) along the outward normal n of the surface at distance s (< r) from the
/// centre: the overshoot r - s is mirrored and scaled by e_w (the centre ends at r + e_w (r - s)),
/// an approaching normal velocity v_n < 0 becomes -e_w v_n, the tangential part is kept.
void rebound(double& x, double& y, double& u, double& v, const core::SurfaceQuery& q, double r, double e_w) {
  const double shift = (1.0 + e_w) * (r - q.distance);
  x += shift * q.nx;
  y += shift * q.ny;
  const double v_n = u * q.nx + v * q.ny;
  if (v_n < 0.0) {
    u -= (1.0 + e_w) * v_n * q.nx;
    v -= (1.0 + e_w) * v_n * q.ny;
  }
}

}  // namespace

ObstacleContacts::ObstacleContacts(std::vector<core::Obstacle> obstacles, double wall_restitution)
    : m_obstacles(std::move(obstacles)), m_e_w(wall_restitution) {}

std::uint64_t ObstacleContacts::apply(Parcels& parcels) {
  if (m_obstacles.empty()) return 0;
  const std::size_t n = parcels.size();
  double* x = parcels.x().data();
  double* y = parcels.y().data();
  double* u = parcels.u().data();
  double* v = parcels.v().data();
  const double* d = parcels.diameter().data();
  const double e_w = m_e_w;
  std::uint64_t hits = 0;
  // Each parcel on its own (bodies do not overlap, so the nearest one is the only one it can
  // touch); only an integer count is reduced, so the result does not depend on the threads.
#pragma omp parallel for schedule(static) reduction(+ : hits)
  for (std::size_t k = 0; k < n; ++k) {
    const double r = 0.5 * d[k];
    for (const core::Obstacle& body : m_obstacles) {
      const core::SurfaceQuery q = body.surface(x[k], y[k]);
      if (q.distance >= r) continue;
      rebound(x[k], y[k], u[k], v[k], q, r, e_w);
      ++hits;
      break;
    }
  }
  m_hits += hits;
  return hits;
}

}  // namespace riser::particles
