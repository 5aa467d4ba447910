#include "agglomeration/EnergyCriterion.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "agglomeration/CohesionParams.hpp"
#include "core/Config.hpp"

namespace riser::agglomeration {

EnergyCriterionParams EnergyCriterionParams::fromYaml(const core::Node& section, const CohesionParams& cohesion,
                                                      const ParticleMaterial& material) {
  EnergyCriterionParams p;
  p.cohesive_energy = cohesiveEnergy(*cohesion.force_law, PairGeometry::equalSpheres(material.diameter));
  p.restitution = material.restitution;
  p.sticking = readSticking(section);
  p.cohesive_rebound = section.flag("cohesive_rebound", true,
                                    "rebound with e*sqrt(g^2 - v_crit^2) (energy lost in the cohesive well, "
                                    "seed 004) instead of e*g");
  return p;
}

double energyCriticalVelocitySquared(double w, double e, double reduced_mass) {
  if (e <= 0.0) return std::numeric_limits<double>::infinity();  // perfectly plastic: always sticks
  return 2.0 * w * (1.0 - e * e) / (reduced_mass * e * e);       // seed 004 Eq. (2)
}

EnergyCriterion::EnergyCriterion(const EnergyCriterionParams& params)
    : m_p(params), m_vcrit2_times_mass(energyCriticalVelocitySquared(params.cohesive_energy, params.restitution, 1.0)) {
  if (!(params.restitution >= 0.0 && params.restitution <= 1.0))
    throw std::invalid_argument("EnergyCriterion: restitution must lie in [0, 1]");
  if (params.cohesive_energy < 0.0) throw std::invalid_argument("EnergyCriterion: W must be >= 0");
}

double EnergyCriterion::criticalVelocity(double reduced_mass) const {
  return std::sqrt(m_vcrit2_times_mass / reduced_mass);
}

Outcome EnergyCriterion::collide(CollisionPair& pair) const {
  const double g_n = pair.normalApproachSpeed();
  if (g_n <= 0.0) return Outcome::Rebound;
  // seed 004 Eq. (2) with m the pair's reduced mass: the two bodies' when a rigid body takes
  // part (W is still that of the two primaries in contact).
  const double vcrit2 = m_vcrit2_times_mass / pair.reducedMass();
  if (g_n * g_n <= vcrit2) {
    stickTogether(pair, m_p.sticking);
    return Outcome::Agglomerate;
  }
  // Effective restitution e_eff = v_f / g_n = e sqrt(1 - v_crit^2/g_n^2), continuous at v_crit.
  const double e_eff = m_p.cohesive_rebound ? m_p.restitution * std::sqrt(1.0 - vcrit2 / (g_n * g_n)) : m_p.restitution;
  reboundNormal(pair, e_eff);
  return Outcome::Rebound;
}

std::unique_ptr<CollisionRule> EnergyCriterion::make(const core::Node& section, const CohesionParams& cohesion,
                                                     const ParticleMaterial& material) {
  return std::make_unique<EnergyCriterion>(EnergyCriterionParams::fromYaml(section, cohesion, material));
}

}  // namespace riser::agglomeration
