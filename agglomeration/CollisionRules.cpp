#include "agglomeration/CollisionRules.hpp"

#include "agglomeration/InelasticRebound.hpp"

namespace riser::agglomeration {

const core::Registry<CollisionRule, const CohesionParams&, const ParticleMaterial&>& collisionRules() {
  static const core::Registry<CollisionRule, const CohesionParams&, const ParticleMaterial&> registry{
      {"none", &InelasticRebound::make},
  };
  return registry;
}

std::unique_ptr<CollisionRule> makeCollisionRule(const core::Node& section, const CohesionParams& cohesion,
                                                 const ParticleMaterial& material) {
  return collisionRules().create(section, "model", "none", cohesion, material);
}

}  // namespace riser::agglomeration
