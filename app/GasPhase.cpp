#include "app/GasPhase.hpp"

#include <algorithm>

namespace riser::app {
namespace {

class SolvedGas final : public GasPhase {
 public:
  SolvedGas(const core::Grid& grid, const core::Boundaries& b, const gas::GasParams& p) : m_solver(grid, b, p) {}
  gas::GasFieldView view() const override { return m_solver.view(); }
  void setPorosity(std::span<const double> eps) override { m_solver.setPorosity(eps); }
  void setInterphaseCoupling(std::span<const double> beta, std::span<const double> sx,
                             std::span<const double> sy) override {
    m_solver.setInterphaseCoupling(beta, sx, sy);
  }
  gas::StepReport advance(double dt) override { return m_solver.advance(dt); }
  void cellVelocity(std::span<double> ux, std::span<double> uy) const override {
    m_solver.cellVelocityX(ux);
    m_solver.cellVelocityY(uy);
  }
  gas::GasSolver* solver() override { return &m_solver; }

 private:
  gas::GasSolver m_solver;
};

/// Gas at rest: parcels feel drag towards zero velocity and no pressure gradient; the
/// drag they exchange is not fed back (there is no gas momentum to change).
class StillGas final : public GasPhase {
 public:
  StillGas(const core::Grid& grid, const core::Boundaries& b, const gas::GasParams& p)
      : m_gas(grid, p.density, p.viscosity, b.periodicX(), b.periodicY()) {}
  gas::GasFieldView view() const override { return m_gas.view(); }
  void setPorosity(std::span<const double> eps) override { m_gas.setPorosity(eps); }
  void setInterphaseCoupling(std::span<const double>, std::span<const double>, std::span<const double>) override {}
  gas::StepReport advance(double) override {
    gas::StepReport still;
    still.converged = true;
    return still;
  }
  void cellVelocity(std::span<double> ux, std::span<double> uy) const override {
    std::fill(ux.begin(), ux.end(), 0.0);
    std::fill(uy.begin(), uy.end(), 0.0);
  }

 private:
  gas::QuiescentGas m_gas;
};

}  // namespace

std::unique_ptr<GasPhase> makeGasPhase(const std::string& model, const core::Grid& grid,
                                       const core::Boundaries& boundaries, const gas::GasParams& params) {
  if (model == "none") return std::make_unique<StillGas>(grid, boundaries, params);
  return std::make_unique<SolvedGas>(grid, boundaries, params);
}

}  // namespace riser::app
