#pragma once
/// \file The gas slot of a run: the K-FIX-style solver (`gas.model: kfix`) or a quiescent
/// gas (`none`, for verification boxes), behind one small interface so that the run loop
/// has no `if (gas)` branches (CONVENTIONS.md, pattern 2).

#include <memory>
#include <span>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "gas/GasField.hpp"
#include "gas/GasParams.hpp"
#include "gas/GasSolver.hpp"

namespace riser::app {

class GasPhase {
 public:
  virtual ~GasPhase() = default;
  virtual gas::GasFieldView view() const = 0;
  virtual void setPorosity(std::span<const double> eps_g) = 0;
  /// Force per unit volume on the gas f = s − β u_g per cell (see gas::GasSolver).
  virtual void setInterphaseCoupling(std::span<const double> beta, std::span<const double> sx,
                                     std::span<const double> sy) = 0;
  virtual gas::StepReport advance(double dt) = 0;
  virtual void cellVelocity(std::span<double> ux, std::span<double> uy) const = 0;
  /// The solver, for checkpoints (nullptr for a quiescent gas).
  virtual gas::GasSolver* solver() { return nullptr; }
};

/// `gas.model` kfix or none.
std::unique_ptr<GasPhase> makeGasPhase(const std::string& model, const core::Grid& grid,
                                       const core::Boundaries& boundaries, const gas::GasParams& params);

}  // namespace riser::app
