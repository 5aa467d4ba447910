#pragma once
/// \file `gas.model: kfix`: the porosity-weighted SIMPLEC solver of seed 000 sec. 2.1
/// (GasSolver) as the run's gas phase.

#include <memory>

#include "gas/GasPhase.hpp"
#include "gas/GasSolver.hpp"

namespace riser::gas {

/// The solved gas: advance() runs the SIMPLEC step; the checkpoint holds u, v and p.
class KfixGasPhase final : public GasPhase {
 public:
  KfixGasPhase(const core::Grid& grid, const core::Boundaries& b, const GasParams& p)
      : GasPhase(p.solver), m_solver(grid, b, p) {}
  GasFieldView view() const override { return m_solver.view(); }
  void setPorosity(std::span<const double> eps) override { m_solver.setPorosity(eps); }
  void setInterphaseCoupling(std::span<const double> beta, std::span<const double> sx,
                             std::span<const double> sy) override {
    m_solver.setInterphaseCoupling(beta, sx, sy);
  }
  StepReport advance(double dt) override {
    const StepReport report = m_solver.advance(dt);
    m_convergence.record(report, static_cast<std::uint64_t>(m_solver.step()), m_solver.time());
    return report;
  }
  void cellVelocity(std::span<double> ux, std::span<double> uy) const override;
  void cellVorticity(std::span<double> out) const override { m_solver.cellVorticity(out); }
  std::vector<Eigen::Vector2d> obstacleForces() const override {
    return {m_solver.obstacleForces().begin(), m_solver.obstacleForces().end()};
  }
  std::string setupNote() const override;
  void save(hid_t group) const override;
  void restore(hid_t group, double time, long steps) override;
  static std::unique_ptr<GasPhase> make(const core::Grid& grid, const core::Boundaries& b,
                                        const GasParams& p);

 private:
  GasSolver m_solver;
};

}  // namespace riser::gas
