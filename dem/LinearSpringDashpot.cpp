#include "dem/LinearSpringDashpot.hpp"

#include <cmath>

#include "core/Config.hpp"
#include "core/Constants.hpp"

namespace riser::dem {

LinearSpringDashpotParams LinearSpringDashpotParams::fromYaml(const core::Node& c) {
  LinearSpringDashpotParams p;
  p.normal_stiffness = c.quantity("normal_stiffness", "N/m", p.normal_stiffness, core::Range::positive(),
                                  "k_n of the normal spring (seed 001 Table 1)");
  p.restitution = c.number("restitution", p.restitution, core::Range::restitution(), "e_n particle-particle");
  p.wall_restitution = c.number("wall_restitution", p.wall_restitution, core::Range::restitution(), "e_w");
  p.tangential_restitution = c.number("tangential_restitution", p.tangential_restitution,
                                      core::Range::restitution(), "e_t of a stuck contact");
  p.friction = c.number("friction", p.friction, core::Range::nonNegative(), "Coulomb mu particle-particle");
  p.wall_friction = c.number("wall_friction", p.friction, core::Range::nonNegative(), "Coulomb mu at walls and obstacles (default: friction)");
  p.tangential_stiffness = c.quantity("tangential_stiffness", "N/m", 0.0, core::Range::nonNegative(),
                                      "k_t; 0 = half-period matched to the normal contact");
  return p;
}

LinearSpringDashpot::LinearSpringDashpot(const LinearSpringDashpotParams& params)
    : m_p(params),
      m_zeta_n(dampingRatio(params.restitution)),
      m_zeta_wall(dampingRatio(params.wall_restitution)),
      m_zeta_t(dampingRatio(params.tangential_restitution)) {}

double LinearSpringDashpot::normalForce(double overlap, double overlap_rate, const PairProperties& pair) const {
  // Linear oscillator m* x'' + c x' + k x = 0 with c = 2 zeta sqrt(m* k): e = exp(-zeta pi / sqrt(1 - zeta^2))
  // (seed 002 Eqs. 14-15 in their linear form; seed 001 Table 1 k_n).
  const double c = 2.0 * zetaNormal(pair.partner) * std::sqrt(pair.m_eff * m_p.normal_stiffness);
  return m_p.normal_stiffness * overlap + c * overlap_rate;
}

TangentialElement LinearSpringDashpot::tangential(double, const PairProperties& pair) const {
  // Stuck contact point: m_t x'' = -k_t x - c_t x' with 1/m_t = 1/m* + R_i^2/I_i + R_j^2/I_j = (7/2)/m*.
  const double m_t = 2.0 / 7.0 * pair.m_eff;
  double k_t = m_p.tangential_stiffness;
  if (k_t <= 0.0) {
    // Damped tangential frequency = damped normal frequency: k_t (1 - zeta_t^2)/m_t = omega_dn^2.
    const double zn = zetaNormal(pair.partner);
    const double omega_dn2 = m_p.normal_stiffness / pair.m_eff * (1.0 - zn * zn);
    k_t = m_t * omega_dn2 / (1.0 - m_zeta_t * m_zeta_t);
  }
  return {k_t, 2.0 * m_zeta_t * std::sqrt(m_t * k_t)};
}

double LinearSpringDashpot::friction(Partner partner) const {
  return partner == Partner::Wall ? m_p.wall_friction : m_p.friction;
}

double LinearSpringDashpot::contactDuration(double, const PairProperties& pair) const {
  // t_c = pi / sqrt(k/m* - (c/2m*)^2) = pi / (omega_0 sqrt(1 - zeta^2)), independent of speed.
  const double zeta = zetaNormal(pair.partner);
  return core::PI / (std::sqrt(m_p.normal_stiffness / pair.m_eff) * std::sqrt(1.0 - zeta * zeta));
}

std::unique_ptr<ContactLaw> LinearSpringDashpot::make(const core::Node& contact) {
  return std::make_unique<LinearSpringDashpot>(LinearSpringDashpotParams::fromYaml(contact));
}

}  // namespace riser::dem
