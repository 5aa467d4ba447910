#pragma once
/// \file Hard-sphere rebound of parcels off the solid bodies of `geometry.obstacles` (the DSMC
/// path and any parcel path without resolved contacts).
///
/// The model is the side walls' (ParticleBoundaries, seed 000 Eq. 17) with the surface normal
/// of the body: a parcel whose sphere reaches into a body (centre closer than d/2 to its
/// surface, core::Obstacle::surface) gets its normal velocity v_n = v . n reversed and scaled,
/// v_n -> -e_w v_n with the same e_w (`particles.wall_restitution`), its tangential velocity
/// kept (the side walls are smooth, frictionless), and its overshoot past the contact distance
/// mirrored and scaled by e_w, as at a side. The bodies extend through the full depth, so z
/// and w are untouched. A parcel may cross at most the body's half thickness in one step (it
/// is otherwise pushed out through the far side); the run's time step keeps it to a small
/// fraction of a cell, and the bodies are at least two cells across (core::readObstacles).

#include <cstdint>
#include <vector>

#include "core/Obstacle.hpp"
#include "particles/Parcels.hpp"

namespace riser::particles {

class ObstacleContacts {
 public:
  /// `obstacles` (copied), `wall_restitution` e_w of the side walls.
  ObstacleContacts(std::vector<core::Obstacle> obstacles, double wall_restitution);

  /// Rebounds every parcel that reaches into a body; returns how many did in this call.
  /// Reads and writes x, y, u, v of the parcels only; allocates nothing.
  std::uint64_t apply(Parcels& parcels);
  /// Rebounds since construction or the last restoreHits() (saved in the checkpoint by the path).
  std::uint64_t hits() const { return m_hits; }
  void restoreHits(std::uint64_t hits) { m_hits = hits; }
  bool empty() const { return m_obstacles.empty(); }

 private:
  std::vector<core::Obstacle> m_obstacles;
  double m_e_w = 1.0;
  std::uint64_t m_hits = 0;
};

}  // namespace riser::particles
