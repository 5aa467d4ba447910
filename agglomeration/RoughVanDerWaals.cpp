#include "agglomeration/RoughVanDerWaals.hpp"

#include <algorithm>

#include "core/Config.hpp"

namespace riser::agglomeration {

RoughVanDerWaalsParams RoughVanDerWaalsParams::fromYaml(const core::Node& s, double hamaker) {
  RoughVanDerWaalsParams p;
  p.hamaker = hamaker;
  const auto pos = core::Range::positive();
  const auto nonneg = core::Range::nonNegative();
  p.small_radius = s.quantity("small_asperity_radius", "m", pos, "r_s (seed 004 Eq. 5)");
  p.small_height = s.quantity("small_asperity_height", "m", nonneg, "h_s (seed 004 Eq. 5)");
  p.large_radius = s.quantity("large_asperity_radius", "m", pos, "r_l (seed 004 Eq. 5)");
  p.large_height = s.quantity("large_asperity_height", "m", nonneg, "h_l (seed 004 Eq. 5)");
  p.min_separation = s.quantity("min_separation", "m", p.min_separation, pos,
                                "x_min: intermolecular cut-off (seed 004: 0.3 nm)");
  p.max_separation = s.quantity("max_separation", "m", p.max_separation, pos,
                                "x_max: upper limit of the energy integral (seed 004: 400 nm)");
  if (p.max_separation <= p.min_separation) s.fail("max_separation", "must exceed min_separation");
  return p;
}

double RoughVanDerWaals::force(double x_in, const PairGeometry& pair) const {
  const double x = std::max(x_in, m_p.min_separation);
  const double big_r = 2.0 * pair.effectiveRadius();  // R of two equal spheres with the same R*
  const double rl = m_p.large_radius, rs = m_p.small_radius, hl = m_p.large_height, hs = m_p.small_height;
  auto sq = [](double v) { return v * v; };
  // seed 004 Eq. (5): sphere-sphere, sphere-large asperity, sphere-small asperity,
  // large-large, large-small and small-small asperity interactions.
  const double sum = big_r / (2.0 * sq(x + 2.0 * hl + 2.0 * hs)) +
                     2.0 * big_r * rl / ((big_r + rl) * sq(x + hl + 2.0 * hs)) +
                     2.0 * big_r * rs / ((big_r + rs) * sq(x + hl + hs)) + rl / (2.0 * sq(x + 2.0 * hs)) +
                     2.0 * rl * rs / ((rl + rs) * sq(x + hs)) + rs / (2.0 * sq(x));
  return m_p.hamaker / 6.0 * sum;
}

std::unique_ptr<CohesionForceLaw> RoughVanDerWaals::make(const core::Node& section, double hamaker) {
  return std::make_unique<RoughVanDerWaals>(RoughVanDerWaalsParams::fromYaml(section, hamaker));
}

}  // namespace riser::agglomeration
