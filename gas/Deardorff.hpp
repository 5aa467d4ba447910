#pragma once
/// \file Deardorff (1970) subgrid viscosity, seed 000 Eq. (5): μ_t = ρ_g (C_t Δ)² |S|,
/// Δ = (Δx Δy)^½, |S| = √(2 S:S) (see docs/gas.md, "Seed errata", for the choice of |S|).

#include "core/Config.hpp"
#include "gas/SubgridModel.hpp"

namespace riser::gas {

/// Parameters of the Deardorff model (`gas.subgrid`).
struct DeardorffParams {
  double c_t = 0.1;  ///< seed 000 sec. 2.1: Deardorff suggests 0.1–0.2; the seed uses 0.1
  static DeardorffParams fromYaml(const core::Node& subgrid);
};

/// μ_t = ρ (C_t Δ)² |S|.
class Deardorff final : public SubgridModel {
 public:
  explicit Deardorff(DeardorffParams params) : m_params(params) {}
  std::string name() const override { return "deardorff"; }
  void addEddyViscosity(std::span<const double> strain_rate, double density, double filter_width,
                        std::span<double> mu_eff) const override;

 private:
  DeardorffParams m_params;
};

}  // namespace riser::gas
