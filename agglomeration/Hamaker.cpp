#include "agglomeration/Hamaker.hpp"

#include <cmath>

#include "core/Config.hpp"
#include "core/Constants.hpp"

namespace riser::agglomeration {

LifshitzParams LifshitzParams::fromYaml(const core::Node& s) {
  LifshitzParams p;
  const auto at_least_one = core::Range::atLeast(1.0);
  p.dielectric = s.number("dielectric", at_least_one, "static dielectric constant of the particles");
  p.refractive_index = s.number("refractive_index", at_least_one, "refractive index of the particles");
  p.absorption_frequency = s.quantity("absorption_frequency", "1/s", p.absorption_frequency,
                                      core::Range::positive(), "main UV absorption frequency nu_e");
  p.temperature = s.quantity("temperature", "K", p.temperature, core::Range::positive(), "temperature");
  p.medium_dielectric = s.number("medium_dielectric", p.medium_dielectric, at_least_one,
                                 "dielectric constant of the medium (1 = vacuum/air)");
  p.medium_refractive_index = s.number("medium_refractive_index", p.medium_refractive_index, at_least_one,
                                       "refractive index of the medium (1 = vacuum/air)");
  return p;
}

double lifshitzZeroFrequencyTerm(const LifshitzParams& p) {
  const double ratio = (p.dielectric - p.medium_dielectric) / (p.dielectric + p.medium_dielectric);
  return 0.75 * core::BOLTZMANN * p.temperature * ratio * ratio;  // seed 000 Eq. (22), first term
}

double lifshitzDispersionTerm(const LifshitzParams& p) {
  const double na2 = p.refractive_index * p.refractive_index;
  const double nb2 = p.medium_refractive_index * p.medium_refractive_index;
  // seed 000 Eq. (22), second term, with h (Israelachvili Eq. 13.16); nu_e is in Hz.
  return 3.0 * core::PLANCK * p.absorption_frequency / (16.0 * std::sqrt(2.0)) * (na2 - nb2) * (na2 - nb2) /
         std::pow(na2 + nb2, 1.5);
}

double lifshitzHamaker(const LifshitzParams& p) {
  return lifshitzZeroFrequencyTerm(p) + lifshitzDispersionTerm(p);  // seed 000 Eq. (22)
}

}  // namespace riser::agglomeration
