#include "agglomeration/VanDerWaals.hpp"

#include <algorithm>

#include "core/Config.hpp"

namespace riser::agglomeration {

VanDerWaalsParams VanDerWaalsParams::fromYaml(const core::Node& section, double hamaker) {
  VanDerWaalsParams p;
  p.hamaker = hamaker;
  p.cutoff_distance = section.quantity("cutoff_distance", "m", p.cutoff_distance, core::Range::positive(),
                                       "s_cut: separation below which the vdW force is held constant "
                                       "(seed 000 Eq. 11: 4e-10 m)");
  p.max_separation = section.quantity("max_separation", "m", p.max_separation, core::Range::positive(),
                                      "x_max: upper limit of the cohesive-energy integral (seed 004: 400 nm)");
  if (p.max_separation <= p.cutoff_distance)
    section.fail("max_separation", "must exceed cutoff_distance");
  return p;
}

VanDerWaals::VanDerWaals(const VanDerWaalsParams& params) : m_p(params) {}

double VanDerWaals::force(double x, const PairGeometry& pair) const {
  const double s = std::max(x, m_p.cutoff_distance);
  // seed 000 Eq. (11): F = A d / (24 s^2) for equal spheres, i.e. A R* / (6 s^2).
  return m_p.hamaker * pair.effectiveRadius() / (6.0 * s * s);
}

std::unique_ptr<CohesionForceLaw> VanDerWaals::make(const core::Node& section, double hamaker) {
  return std::make_unique<VanDerWaals>(VanDerWaalsParams::fromYaml(section, hamaker));
}

}  // namespace riser::agglomeration
