#pragma once
/// \file The `none` collision-outcome rule: inelastic hard spheres that never agglomerate.

#include "agglomeration/CollisionRule.hpp"
#include "agglomeration/ParticleMaterial.hpp"

#include <memory>

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

struct CohesionParams;

/// Smooth inelastic hard spheres: J = (1 + e) mu (g·n) n when approaching, else nothing.
class InelasticRebound final : public CollisionRule {
 public:
  /// \param restitution normal restitution coefficient e in [0, 1]
  explicit InelasticRebound(double restitution);
  Outcome collide(CollisionPair& pair) const override;
  std::string_view name() const override { return "none"; }

  /// Registry factory: reads nothing, e comes from the particle material.
  static std::unique_ptr<CollisionRule> make(const core::Node& section, const CohesionParams& cohesion,
                                             const ParticleMaterial& material);

 private:
  double m_restitution;
};

}  // namespace riser::agglomeration
