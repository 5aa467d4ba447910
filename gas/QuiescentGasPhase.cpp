#include "gas/QuiescentGasPhase.hpp"

#include <algorithm>

namespace riser::gas {

StepReport QuiescentGasPhase::advance(double) {
  StepReport still;
  still.converged = true;
  return still;
}

void QuiescentGasPhase::cellVelocity(std::span<double> ux, std::span<double> uy) const {
  std::fill(ux.begin(), ux.end(), 0.0);
  std::fill(uy.begin(), uy.end(), 0.0);
}

void QuiescentGasPhase::cellVorticity(std::span<double> out) const { std::fill(out.begin(), out.end(), 0.0); }

std::unique_ptr<GasPhase> QuiescentGasPhase::make(const core::Grid& grid, const core::Boundaries& b,
                                                  const GasParams& p) {
  return std::make_unique<QuiescentGasPhase>(grid, b, p);
}

}  // namespace riser::gas
