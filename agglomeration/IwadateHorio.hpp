#pragma once
/// \file `iwadate_horio`: agglomeration when the normal approach speed is below the van der
/// Waals critical velocity of Iwadate & Horio (seed 000 Eqs. 14-16).

#include <memory>

#include "agglomeration/CollisionRule.hpp"
#include "agglomeration/PairKinematics.hpp"
#include "agglomeration/ParticleMaterial.hpp"

namespace riser::core {
class Node;
}

namespace riser::agglomeration {

struct CohesionParams;

/// Inputs of seed 000 Eq. (14).
struct IwadateHorioParams {
  double hamaker = 1.0e-19;                  ///< A, J
  double restitution = 0.6;                  ///< e, -
  double contact_distance = 4.0e-10;         ///< z0, m
  double limiting_contact_pressure = 5.0e9;  ///< P_p, Pa
  double density = 1600.0;                   ///< rho_s, kg/m^3
  Sticking sticking = Sticking::Full;        ///< what Eq. (16) zeroes
  /// A, z0, P_p from `cohesion`, e and rho_s from `material` (sticking: full).
  static IwadateHorioParams from(const CohesionParams& cohesion, const ParticleMaterial& material);
  /// from() and `sticking: full|normal` read from `section`.
  static IwadateHorioParams fromYaml(const core::Node& section, const CohesionParams& cohesion,
                                     const ParticleMaterial& material);
};

/// v_cr = (1/d) (1 - e^2)^{1/2} / e^2 * A / (pi z0^2 sqrt(9 P_p rho_s)), m/s (seed 000 Eq. 14).
double iwadateHorioCriticalVelocity(const IwadateHorioParams& params, double diameter);

/// Sticks (common velocity, Eq. 16) when 0 < (v_i - v_j)·n <= v_cr (Eq. 15), else rebounds with e.
/// With a rigid body in the pair v_cr is scaled to the bodies' reduced mass (criticalVelocity).
class IwadateHorio final : public CollisionRule {
 public:
  explicit IwadateHorio(const IwadateHorioParams& params);
  /// Uses the pair's d = 2 d_i d_j/(d_i + d_j) (= d for equal spheres) in Eq. (14).
  Outcome collide(CollisionPair& pair) const override;
  std::string_view name() const override { return "iwadate_horio"; }
  /// v_cr for two spheres of diameter d, m/s.
  double criticalVelocity(double diameter) const { return m_velocity_times_d / diameter; }
  /// v_cr of the pair: criticalVelocity(d), times sqrt(mu_contact / mu) when a rigid body takes
  /// part (CollisionPair::contact_reduced_mass), since Eq. (14) is an energy balance.
  double criticalVelocity(double diameter, const CollisionPair& pair) const;
  /// Registry factory.
  static std::unique_ptr<CollisionRule> make(const core::Node& section, const CohesionParams& cohesion,
                                             const ParticleMaterial& material);

 private:
  IwadateHorioParams m_p;
  double m_velocity_times_d;  ///< v_cr * d, m^2/s, precomputed once
};

}  // namespace riser::agglomeration
