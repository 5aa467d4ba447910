#include "agglomeration/IwadateHorio.hpp"

#include <cmath>
#include <stdexcept>

#include "agglomeration/CohesionParams.hpp"
#include "core/Config.hpp"
#include "core/Constants.hpp"

namespace riser::agglomeration {

IwadateHorioParams IwadateHorioParams::from(const CohesionParams& cohesion,
                                            const ParticleMaterial& material) {
  IwadateHorioParams p;
  p.hamaker = cohesion.hamaker;
  p.restitution = material.restitution;
  p.contact_distance = cohesion.contact_distance;
  p.limiting_contact_pressure = cohesion.limiting_contact_pressure;
  p.density = material.density;
  return p;
}

IwadateHorioParams IwadateHorioParams::fromYaml(const core::Node& section, const CohesionParams& cohesion,
                                                const ParticleMaterial& material) {
  IwadateHorioParams p = from(cohesion, material);
  p.sticking = readSticking(section);
  return p;
}

double iwadateHorioCriticalVelocity(const IwadateHorioParams& p, double diameter) {
  const double e2 = p.restitution * p.restitution;
  // seed 000 Eq. (14)
  return std::sqrt(1.0 - e2) / e2 * p.hamaker /
         (core::PI * p.contact_distance * p.contact_distance * std::sqrt(9.0 * p.limiting_contact_pressure * p.density)) /
         diameter;
}

IwadateHorio::IwadateHorio(const IwadateHorioParams& params)
    : m_p(params), m_velocity_times_d(iwadateHorioCriticalVelocity(params, 1.0)) {
  if (!(params.restitution > 0.0 && params.restitution <= 1.0))
    throw std::invalid_argument("IwadateHorio: restitution must lie in (0, 1] (Eq. 14 diverges at e = 0)");
}

Outcome IwadateHorio::collide(CollisionPair& pair) const {
  const double g_n = pair.normalApproachSpeed();  // |v_i - v_j| cos(phi), seed 000 Eq. (15)
  if (g_n <= 0.0) return Outcome::Rebound;        // receding: not a collision
  const double d = 2.0 * pair.d_i * pair.d_j / (pair.d_i + pair.d_j);
  if (g_n <= criticalVelocity(d, pair)) {  // seed 000 Eq. (15)
    stickTogether(pair, m_p.sticking);  // seed 000 Eq. (16)
    return Outcome::Agglomerate;
  }
  reboundNormal(pair, m_p.restitution);
  return Outcome::Rebound;
}

double IwadateHorio::criticalVelocity(double diameter, const CollisionPair& pair) const {
  const double v_cr = criticalVelocity(diameter);
  if (pair.contact_reduced_mass <= 0.0) return v_cr;
  // Eq. (14) comes from an energy balance at the contact of two primaries (seed 000, before
  // Eq. 14): the normal kinetic energy mu g_n^2 / 2 is compared with what the contact can
  // dissipate, so v_cr^2 is proportional to 1/mu, as in seed 004 Eq. (2). When a rigid body
  // takes part, mu is the bodies' reduced mass, not that of the two primaries touching.
  return v_cr * std::sqrt(pair.contact_reduced_mass / pair.reducedMass());
}

std::unique_ptr<CollisionRule> IwadateHorio::make(const core::Node& section, const CohesionParams& cohesion,
                                                  const ParticleMaterial& material) {
  return std::make_unique<IwadateHorio>(IwadateHorioParams::fromYaml(section, cohesion, material));
}

}  // namespace riser::agglomeration
