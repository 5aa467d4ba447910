#pragma once
/// \file The `none` subgrid model: laminar viscosity only.

#include "gas/SubgridModel.hpp"

namespace riser::gas {

/// Adds nothing: μ_eff = μ_lam.
class NoSubgrid final : public SubgridModel {
 public:
  std::string name() const override { return "none"; }
  void addEddyViscosity(std::span<const double>, double, double, std::span<double>) const override {}
};

}  // namespace riser::gas
