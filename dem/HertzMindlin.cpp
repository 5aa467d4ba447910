#include "dem/HertzMindlin.hpp"

#include <algorithm>
#include <cmath>

#include "core/Config.hpp"
#include "core/Constants.hpp"

namespace riser::dem {

HertzMindlinParams HertzMindlinParams::fromYaml(const core::Node& c) {
  HertzMindlinParams p;
  p.young_modulus = c.quantity("young_modulus", "Pa", p.young_modulus, core::Range::positive(), "E");
  p.poisson_ratio = c.number("poisson_ratio", p.poisson_ratio, core::Range::closed(0.0, 0.5), "nu");
  p.restitution = c.number("restitution", p.restitution, core::Range::restitution(), "e_n particle-particle");
  p.wall_restitution = c.number("wall_restitution", p.wall_restitution, core::Range::restitution(), "e_w");
  p.friction = c.number("friction", p.friction, core::Range::nonNegative(), "Coulomb mu particle-particle");
  p.wall_friction = c.number("wall_friction", p.friction, core::Range::nonNegative(), "Coulomb mu at walls and obstacles (default: friction)");
  p.exact_damping = c.choice("damping", {"exact", "seed002"}, "exact",
                             "exact: alpha solved for e; seed002: alpha = sqrt(5) beta (Eq. 14)") == "exact";
  p.surface_energy = c.quantity("surface_energy", "J/m^2", 0.0, core::Range::nonNegative(),
                                "JKR surface energy gamma (seed 002 Eqs. 8-9); 0 = Hertz");
  return p;
}

namespace {
struct HertzState {
  double x, v;
};
HertzState hertzRate(const HertzState& s, double alpha) {
  const double x = s.x > 0.0 ? s.x : 0.0;
  return {s.v, -x * std::sqrt(x) - alpha * std::sqrt(std::sqrt(x)) * s.v};
}
}  // namespace

double hertzRestitution(double alpha) {
  // Dimensionless: delta = delta_s X, t = (delta_s / v) T with K delta_s^{5/2} = m v^2;
  // RK4 with h = 2e-4 (duration ~3.2): error ~ h^4 far below 1e-9.
  const double h = 2.0e-4;
  HertzState s{0.0, 1.0};
  for (int n = 0; n < 1000000; ++n) {
    const HertzState k1 = hertzRate(s, alpha);
    const HertzState k2 = hertzRate({s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v}, alpha);
    const HertzState k3 = hertzRate({s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v}, alpha);
    const HertzState k4 = hertzRate({s.x + h * k3.x, s.v + h * k3.v}, alpha);
    const HertzState next{s.x + h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
                          s.v + h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v)};
    if (n > 0 && next.x <= 0.0) {
      // Linear interpolation of the exit speed to X = 0 (the speed varies by O(h) there).
      const double f = s.x / (s.x - next.x);
      return -(s.v + f * (next.v - s.v));
    }
    s = next;
  }
  return 0.0;  // overdamped: never leaves (alpha beyond any physical e)
}

double hertzDampingForRestitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (hertzRestitution(hi) > restitution) hi *= 2.0;
  while (hi - lo > 1e-12 * hi) {
    const double mid = 0.5 * (lo + hi);
    (hertzRestitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double hertzContactDuration(double m_eff, double r_eff, double e_eff, double speed) {
  // Energy: m v^2 / 2 = (2/5) K delta_max^{5/2}; t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^{5/2}).
  const double k = 4.0 / 3.0 * e_eff * std::sqrt(r_eff);
  const double delta_max = std::pow(1.25 * m_eff * speed * speed / k, 0.4);
  const double integral = std::sqrt(core::PI) * std::tgamma(1.4) / std::tgamma(0.9);
  return 2.0 * delta_max / speed * integral;
}

HertzMindlin::HertzMindlin(const HertzMindlinParams& params) : m_p(params) {
  const double nu = params.poisson_ratio, e = params.young_modulus;
  m_e_eff = e / (2.0 * (1.0 - nu * nu));            // seed 002 Eq. (12), sign corrected (errata)
  const double g = e / (2.0 * (1.0 + nu));
  m_g_eff = g / (2.0 * (2.0 - nu));                 // Mindlin: 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j
  m_beta = dampingRatio(params.restitution);        // seed 002 Eq. (15)
  m_beta_wall = dampingRatio(params.wall_restitution);
  // seed 002 Eq. (14): c = 2 sqrt(5/6) beta sqrt(S_n m*), S_n = (3/2) K delta^{1/2} -> alpha = sqrt(5) beta.
  m_alpha = params.exact_damping ? hertzDampingForRestitution(params.restitution) : std::sqrt(5.0) * m_beta;
  m_alpha_wall = params.exact_damping ? hertzDampingForRestitution(params.wall_restitution)
                                      : std::sqrt(5.0) * m_beta_wall;
}

double HertzMindlin::normalForce(double overlap, double overlap_rate, const PairProperties& pair) const {
  const double k = 4.0 / 3.0 * m_e_eff * std::sqrt(pair.r_eff);  // Hertz, seed 002 Eq. (8) with gamma = 0
  const double compressed = std::max(overlap, 0.0);
  const double root4 = std::sqrt(std::sqrt(compressed));
  const double damping = alpha(pair.partner) * std::sqrt(pair.m_eff * k) * root4 * overlap_rate;
  if (m_p.surface_energy <= 0.0) return k * compressed * root4 * root4 + damping;
  // seed 002 Eq. (8): F = 4 E* a^3/(3 R*) - 4 sqrt(pi gamma E* a^3), a from Eq. (9).
  const double a = contactRadius(overlap, pair);
  const double a3 = a * a * a;
  return 4.0 * m_e_eff * a3 / (3.0 * pair.r_eff) - 4.0 * std::sqrt(core::PI * m_p.surface_energy * m_e_eff * a3) +
         damping;
}

double HertzMindlin::breakOverlap(const PairProperties& pair) const {
  if (m_p.surface_energy <= 0.0) return 0.0;
  const double a_c = std::cbrt(core::PI * m_p.surface_energy * pair.r_eff * pair.r_eff / (4.0 * m_e_eff));
  return a_c * a_c / pair.r_eff - std::sqrt(4.0 * core::PI * m_p.surface_energy * a_c / m_e_eff);  // Eq. (9)
}

double HertzMindlin::contactRadius(double overlap, const PairProperties& pair) const {
  // delta(a) = a^2/R* - sqrt(4 pi gamma a / E*) (Eq. 9) is increasing and convex for a > a_c,
  // so Newton from a point above the root converges monotonically.
  const double c = 4.0 * core::PI * m_p.surface_energy / m_e_eff;
  const double r = pair.r_eff;
  const double a_c = std::cbrt(core::PI * m_p.surface_energy * r * r / (4.0 * m_e_eff));
  auto delta = [&](double a) { return a * a / r - std::sqrt(c * a); };
  double a = 2.0 * a_c + std::sqrt(r * std::max(overlap, 0.0));
  while (delta(a) < overlap) a *= 2.0;
  for (int it = 0; it < 60; ++it) {
    const double f = delta(a) - overlap;
    const double step = f / (2.0 * a / r - 0.5 * std::sqrt(c / a));
    a -= step;
    if (std::abs(step) <= 1e-14 * a) break;
  }
  return std::max(a, a_c);
}

TangentialElement HertzMindlin::tangential(double overlap, const PairProperties& pair) const {
  const double s_t = 8.0 * m_g_eff * std::sqrt(pair.r_eff * std::max(overlap, 0.0));  // seed 002 Eq. (18)
  const double c_t = 2.0 * std::sqrt(5.0 / 6.0) * beta(pair.partner) * std::sqrt(s_t * pair.m_eff);  // Eq. (19)
  return {s_t, c_t};
}

double HertzMindlin::friction(Partner partner) const {
  return partner == Partner::Wall ? m_p.wall_friction : m_p.friction;
}

double HertzMindlin::contactDuration(double speed, const PairProperties& pair) const {
  return hertzContactDuration(pair.m_eff, pair.r_eff, m_e_eff, speed);
}

double HertzMindlin::rayleighTimeStep(double radius, double density) const {
  // seed 002 Eq. (20) with the Poisson ratio in the denominator (errata: the paper prints U_re).
  const double g = m_p.young_modulus / (2.0 * (1.0 + m_p.poisson_ratio));
  return core::PI * radius * std::sqrt(density / g) / (0.1631 * m_p.poisson_ratio + 0.8766);
}

std::unique_ptr<ContactLaw> HertzMindlin::make(const core::Node& contact) {
  return std::make_unique<HertzMindlin>(HertzMindlinParams::fromYaml(contact));
}

}  // namespace riser::dem
