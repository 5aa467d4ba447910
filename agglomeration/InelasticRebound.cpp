#include "agglomeration/InelasticRebound.hpp"

#include <stdexcept>

#include "agglomeration/PairKinematics.hpp"

namespace riser::agglomeration {

InelasticRebound::InelasticRebound(double restitution) : m_restitution(restitution) {
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw std::invalid_argument("InelasticRebound: restitution must lie in [0, 1]");
}

Outcome InelasticRebound::collide(CollisionPair& pair) const {
  reboundNormal(pair, m_restitution);
  return Outcome::Rebound;
}

std::unique_ptr<CollisionRule> InelasticRebound::make(const core::Node& /*section*/,
                                                      const CohesionParams& /*cohesion*/,
                                                      const ParticleMaterial& material) {
  return std::make_unique<InelasticRebound>(material.restitution);
}

}  // namespace riser::agglomeration
