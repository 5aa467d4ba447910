#include "app/ParticleSolver.hpp"

#include "app/Case.hpp"
#include "app/DemParticles.hpp"
#include "app/DsmcParticles.hpp"

namespace riser::app {

std::unique_ptr<ParticleSolver> makeParticleSolver(Case& c) {
  if (c.collision_model == "dem") return std::make_unique<DemParticles>(c);
  return std::make_unique<DsmcParticles>(c);  // dsmc | none (NoCollisions scheme)
}

}  // namespace riser::app
