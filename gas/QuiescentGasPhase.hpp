#pragma once
/// \file `gas.model: none`: a gas at rest (verification boxes, tests of the particle paths).

#include <memory>

#include "gas/GasField.hpp"
#include "gas/GasPhase.hpp"

namespace riser::gas {

/// Gas at rest: parcels feel drag towards zero velocity and no pressure gradient; the
/// drag they exchange is not fed back (there is no gas momentum to change).
class QuiescentGasPhase final : public GasPhase {
 public:
  QuiescentGasPhase(const core::Grid& grid, const core::Boundaries& b, const GasParams& p)
      : GasPhase(p.solver),
        m_gas(grid, p.density, p.viscosity, b.periodicX(), b.periodicY()),
        m_obstacles(grid.obstacles.size()) {}
  GasFieldView view() const override { return m_gas.view(); }
  void setPorosity(std::span<const double> eps) override { m_gas.setPorosity(eps); }
  void setInterphaseCoupling(std::span<const double>, std::span<const double>,
                             std::span<const double>) override {}
  StepReport advance(double dt) override;
  void cellVelocity(std::span<double> ux, std::span<double> uy) const override;
  void cellVorticity(std::span<double> out) const override;
  /// At rest and at uniform pressure: no force on any obstacle.
  std::vector<Eigen::Vector2d> obstacleForces() const override {
    return std::vector<Eigen::Vector2d>(m_obstacles, Eigen::Vector2d::Zero());
  }
  void save(hid_t) const override {}  // at rest: no state beyond the porosity
  void restore(hid_t, double, long) override {}
  static std::unique_ptr<GasPhase> make(const core::Grid& grid, const core::Boundaries& b,
                                        const GasParams& p);

 private:
  QuiescentGas m_gas;
  std::size_t m_obstacles = 0;
};

}  // namespace riser::gas
