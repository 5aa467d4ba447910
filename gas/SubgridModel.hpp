#pragma once
/// \file Interface of the subgrid (eddy) viscosity models. The solver computes the
/// strain-rate magnitude per cell; a model only turns it into an eddy viscosity
/// (CONVENTIONS.md, pattern 3: the framework owns the loop, the model owns the formula).

#include <span>
#include <string>

namespace riser::gas {

/// Adds an eddy viscosity to the laminar one, cell by cell.
class SubgridModel {
 public:
  virtual ~SubgridModel() = default;
  /// Registry name ("deardorff", "none").
  virtual std::string name() const = 0;
  /// mu_eff[c] += μ_t(ρ, Δ, |S|[c]) for every cell; |S| = √(2 S:S) in 1/s, Δ in m, ρ in kg/m^3.
  /// Called once per outer iteration over all cells (one virtual call, no allocation).
  virtual void addEddyViscosity(std::span<const double> strain_rate, double density, double filter_width,
                                std::span<double> mu_eff) const = 0;
};

}  // namespace riser::gas
