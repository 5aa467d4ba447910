#include "gas/Deardorff.hpp"

namespace riser::gas {

DeardorffParams DeardorffParams::fromYaml(const core::Node& subgrid) {
  DeardorffParams p;
  p.c_t = subgrid.number("c_t", p.c_t, core::Range::nonNegative(), "Deardorff constant C_t (seed 000 Eq. 5); 0 = off");
  return p;
}

// Reads |S| per cell, adds to mu_eff per cell.
void Deardorff::addEddyViscosity(std::span<const double> strain_rate, double density, double filter_width,
                                 std::span<double> mu_eff) const {
  const double length = m_params.c_t * filter_width;
  const double k = density * length * length;  // seed 000 Eq. (5)
  for (std::size_t c = 0; c < mu_eff.size(); ++c) mu_eff[c] += k * strain_rate[c];
}

}  // namespace riser::gas
