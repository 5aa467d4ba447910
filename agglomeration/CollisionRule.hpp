#pragma once
/// \file The one small interface between the DSMC (or DEM) collision loop and the physics of
/// what happens to a colliding pair (CONVENTIONS.md, pattern 3): the framework samples and
/// accepts pairs, a CollisionRule only says what one accepted pair does.

#include <Eigen/Core>

#include <string_view>

namespace riser::agglomeration {

/// One accepted collision, as the outcome rule sees it. Velocities are updated in place.
struct CollisionPair {
  Eigen::Vector3d v_i;     ///< velocity of particle i, m/s
  Eigen::Vector3d v_j;     ///< velocity of particle j, m/s
  Eigen::Vector3d normal;  ///< unit vector from the centre of i to the centre of j at contact
  double m_i = 0.0;        ///< mass of one real particle i, or of the rigid body it belongs to, kg
  double m_j = 0.0;        ///< mass of one real particle j, or of the rigid body it belongs to, kg
  double d_i = 0.0;        ///< diameter of i (the primary at the contact), m
  double d_j = 0.0;        ///< diameter of j (the primary at the contact), m
  /// Reduced mass of the two primaries in contact when i or j is part of a rigid body
  /// (dsmc/BodyTable.hpp), kg; 0 when both are single particles, i.e. reducedMass().
  double contact_reduced_mass = 0.0;

  /// Normal approach speed (v_i - v_j)·n, positive when the pair closes (seed 000 Eq. 15 LHS).
  double normalApproachSpeed() const { return (v_i - v_j).dot(normal); }
  double reducedMass() const { return m_i * m_j / (m_i + m_j); }
};

enum class Outcome { Rebound, Agglomerate };

/// What happens to a colliding pair. Implementations conserve momentum exactly.
class CollisionRule {
 public:
  virtual ~CollisionRule() = default;
  /// Updates the velocities of the pair; returns whether it agglomerated.
  virtual Outcome collide(CollisionPair& pair) const = 0;
  /// Registered name (as in YAML).
  virtual std::string_view name() const = 0;
};

}  // namespace riser::agglomeration
