#pragma once
/// \file The gas slot of a run, one small interface so that the run loop has no `if (gas)`
/// branches (CONVENTIONS.md, pattern 2): the K-FIX-style solver (KfixGasPhase.hpp) or a
/// quiescent gas (QuiescentGasPhase.hpp), registered in GasPhases.cpp. Each saves and
/// restores its own state in a checkpoint group.

#include <hdf5.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "gas/ConvergenceMonitor.hpp"
#include "gas/GasField.hpp"
#include "gas/GasParams.hpp"
#include "gas/GasSolver.hpp"

namespace riser::gas {

class GasPhase {
 public:
  explicit GasPhase(const SolverParams& solver) : m_convergence(solver) {}
  virtual ~GasPhase() = default;
  virtual GasFieldView view() const = 0;
  virtual void setPorosity(std::span<const double> eps_g) = 0;
  /// Force per unit volume on the gas f = s − β u_g per cell (see GasSolver).
  virtual void setInterphaseCoupling(std::span<const double> beta, std::span<const double> sx,
                                     std::span<const double> sy) = 0;
  /// One gas step; its report is also recorded in convergence(), whose stop rule may throw
  /// std::runtime_error (gas.solver.max_nonconverged_fraction).
  virtual StepReport advance(double dt) = 0;
  /// SIMPLEC convergence of the steps so far (a quiescent gas has no iterations to record).
  ConvergenceMonitor& convergence() { return m_convergence; }
  const ConvergenceMonitor& convergence() const { return m_convergence; }
  virtual void cellVelocity(std::span<double> ux, std::span<double> uy) const = 0;
  /// Vorticity ∂v/∂x − ∂u/∂y per cell, 1/s.
  virtual void cellVorticity(std::span<double> out) const = 0;
  /// Force of the gas on each obstacle of the grid (core::Grid::obstacles order), N.
  virtual std::vector<Eigen::Vector2d> obstacleForces() const = 0;
  /// Choices the phase made from the case that the run log should show (empty: none).
  virtual std::string setupNote() const { return {}; }
  /// Checkpoint: everything needed to continue bit-identically, into `group`.
  virtual void save(hid_t group) const = 0;
  /// Restores what save() wrote; the porosity must already be set (the boundary values and
  /// fluxes the solver derives depend on it). `time` and `steps` set the solver's clock.
  virtual void restore(hid_t group, double time, long steps) = 0;

 protected:
  ConvergenceMonitor m_convergence;  ///< SolvedGas records every step; QuiescentGasPhase none
};

/// The gas phase registered as `model` (gasPhases(), GasPhases.hpp); ConfigError if none is.
std::unique_ptr<GasPhase> makeGasPhase(const std::string& model, const core::Grid& grid,
                                       const core::Boundaries& boundaries, const GasParams& params);

}  // namespace riser::gas
