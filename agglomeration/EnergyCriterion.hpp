#pragma once
/// \file `energy`: agglomeration when the normal approach speed is below the energy-based
/// critical velocity v_crit = sqrt(2W(1 - e^2)/(m e^2)) of seed 004 Eq. (2), with W the
/// integral of the configured cohesive force law (seed 004 Eq. 1).

#include <memory>

#include "agglomeration/CollisionRule.hpp"
#include "agglomeration/PairKinematics.hpp"
#include "agglomeration/ParticleMaterial.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

struct CohesionParams;

/// Inputs of the energy rule.
struct EnergyCriterionParams {
  double cohesive_energy = 0.0;       ///< W, J (seed 004 Eq. 1)
  double restitution = 0.6;           ///< e, -
  Sticking sticking = Sticking::Full;  ///< what an agglomerating pair loses
  bool cohesive_rebound = true;       ///< rebound speed e*sqrt(g^2 - v_crit^2) (seed 004 KE_f) vs e*g
  /// W from cohesion.force_law at two equal spheres of material.diameter; reads
  /// `sticking` and `cohesive_rebound`.
  static EnergyCriterionParams fromYaml(const core::Node& section, const CohesionParams& cohesion,
                                        const ParticleMaterial& material);
};

/// v_crit^2 = 2 W (1 - e^2)/(m e^2) with m the reduced mass (seed 004 Eq. 2), m^2/s^2.
double energyCriticalVelocitySquared(double cohesive_energy, double restitution, double reduced_mass);

/// Hard-sphere energy balance: stick when 0 < g_n <= v_crit, else rebound. The separating
/// pair has climbed out of the cohesive well twice, so its normal speed is
/// v_f = sqrt(e^2 (g_n^2 + 2W/m) - 2W/m) = e sqrt(g_n^2 - v_crit^2) (seed 004, KE_f before Eq. 2).
class EnergyCriterion final : public CollisionRule {
 public:
  explicit EnergyCriterion(const EnergyCriterionParams& params);
  Outcome collide(CollisionPair& pair) const override;
  std::string_view name() const override { return "energy"; }
  /// v_crit for a pair of reduced mass m, m/s.
  double criticalVelocity(double reduced_mass) const;
  /// Registry factory.
  static std::unique_ptr<CollisionRule> make(const core::Node& section, const CohesionParams& cohesion,
                                             const ParticleMaterial& material);

 private:
  EnergyCriterionParams m_p;
  double m_vcrit2_times_mass;  ///< v_crit^2 * m = 2W(1 - e^2)/e^2, J, precomputed
};

}  // namespace riser::agglomeration
