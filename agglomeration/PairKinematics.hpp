#pragma once
/// \file The two velocity updates every outcome rule is built from: an inelastic normal
/// rebound and sticking to a common velocity. Both apply equal and opposite impulses, so
/// they conserve momentum exactly (up to round-off), and neither adds kinetic energy.

#include "agglomeration/CollisionRule.hpp"

namespace riser::agglomeration {

/// Inelastic hard-sphere rebound with restitution e in [0, 1]: impulse
/// J = (1 + e) mu (g·n) n applied only when the pair approaches (g·n > 0), g = v_i - v_j.
/// Tangential relative velocity is kept (smooth spheres). Returns the normal approach speed.
inline double reboundNormal(CollisionPair& pair, double restitution) {
  const double g_n = pair.normalApproachSpeed();
  if (g_n <= 0.0) return g_n;  // receding: no contact force acts
  const double impulse = (1.0 + restitution) * pair.reducedMass() * g_n;
  pair.v_i -= (impulse / pair.m_i) * pair.normal;
  pair.v_j += (impulse / pair.m_j) * pair.normal;
  return g_n;
}

/// How much of the relative velocity an agglomerating pair loses.
enum class Sticking {
  Full,   ///< seed 000 Eq. (16): v_i,1 = v_j,1, the whole relative velocity vanishes
  Normal  ///< only the normal part vanishes (perfectly plastic, tangential slip kept)
};

/// Sticks the pair: both take the momentum-conserving common velocity
/// V = (m_i v_i + m_j v_j)/(m_i + m_j), which for equal masses is seed 000 Eq. (16)
/// v_i,1 = v_i,0 - v_ij/2, v_j,1 = v_j,0 + v_ij/2; or (Sticking::Normal) only the normal
/// relative velocity is removed, by the impulse mu (g·n) n.
inline void stickTogether(CollisionPair& pair, Sticking mode) {
  if (mode == Sticking::Full) {
    const Eigen::Vector3d common = (pair.m_i * pair.v_i + pair.m_j * pair.v_j) / (pair.m_i + pair.m_j);
    pair.v_i = common;
    pair.v_j = common;
    return;
  }
  reboundNormal(pair, 0.0);
}

}  // namespace riser::agglomeration

namespace riser::core {
class Node;
}

namespace riser::agglomeration {
/// Reads `sticking: full | normal` (default full, seed 000 Eq. 16) from a rule's section.
Sticking readSticking(const core::Node& section);
}  // namespace riser::agglomeration
