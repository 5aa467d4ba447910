// 6. Gas + parcels in a closed periodic box (gas::GasSolver, no gravity): the drag
// exchange is conservative to round-off. The gas receives s = -sum W J / (V dt) (beta = 0),
// so d(P_gas + P_parcels) = the pressure-gradient impulse on the parcels alone, which the
// test accumulates and subtracts. The gas porosity is held at 1 (the dilute limit; the box
// has eps_s = 3e-4): then the gas's -eps grad p sums to zero over a periodic domain
// (telescoping face differences) and only the parcels' -V_p grad p, evaluated at p^n
// while the gas step uses p^(n+1), does not telescope (see docs/dsmc.md).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agglomeration/InelasticRebound.hpp"
#include "core/Config.hpp"
#include "core/Random.hpp"
#include "dsmc/ParticlePhase.hpp"
#include "gas/GasParams.hpp"
#include "gas/GasSolver.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

TEST(Coupling, GasPlusParcelMomentumIsConservedToRoundOff) {
  auto cfg = core::Config::fromString(
      "gas: {gravity: 0, time_step: 1e-5 s}\n"
      "particles: {time_step: 1e-6 s, restitution: 0.9, drag: {model: di_felice}}\n"
      "collision: {scheme: ntc, subcells: [2, 2]}\n");
  const auto grid = core::Grid::uniform(8, 8, 8e-3, 8e-3, 1e-6);
  const auto sides = core::Boundaries::periodicBox();
  const auto gas_params = gas::GasParams::fromYaml(cfg.root().child("gas"));
  gas::GasSolver gas(grid, sides, gas_params);
  agglomeration::InelasticRebound rule(0.9);
  auto setup = dsmc::ParticlePhaseSetup::fromYaml(cfg.root(), grid, sides, rule, 3);
  setup.gravity = {0.0, 0.0};
  dsmc::ParticlePhase phase(std::move(setup));
  // 20 parcels per cell moving at 0.2 m/s (+x) with 1 cm/s fluctuations through gas at rest.
  core::RandomStream rng(3, core::Stream::Test, 0, 0);
  for (int k = 0; k < 20 * 64; ++k)
    phase.parcels().add({rng.uniform(0.0, grid.width), rng.uniform(0.0, grid.height), 0.2 + 0.01 * rng.normal(),
                         0.01 * rng.normal(), 0.01 * rng.normal(), 1e-6, 1600.0, 100.0});
  const std::size_t nc = grid.cells();
  std::vector<double> beta(nc), sx(nc), sy(nc), ones(nc, 1.0);
  gas.setPorosity(ones);
  auto total = [&]() -> Eigen::Vector2d {  // explicit type: no dangling Eigen expression
    const Eigen::Vector3d pp = phase.momentum();
    return Eigen::Vector2d{pp.x(), pp.y()} + gas.totalMomentum();
  };
  const Eigen::Vector2d p0 = total();
  const double scale = phase.momentum().norm();
  Eigen::Vector2d pressure_impulse{0.0, 0.0}, drag_impulse{0.0, 0.0}, gas_residual{0.0, 0.0};
  for (int step = 0; step < 1000; ++step) {
    phase.advance(gas.view(), gas_params.time_step);  // 10 particle sub-steps in the frozen gas
    phase.interphaseCoupling(beta, sx, sy, false);
    gas.setInterphaseCoupling(beta, sx, sy);
    const Eigen::Vector2d gas_before = gas.totalMomentum();
    gas.advance();
    // What the gas gained beyond the source it was given (its own discretisation).
    gas_residual += gas.totalMomentum() - gas_before + phase.exchange().total();
    pressure_impulse += phase.exchange().totalPressure();
    drag_impulse += phase.exchange().total();
  }
  const Eigen::Vector2d drift = total() - p0 - pressure_impulse;
  const Eigen::Vector2d ours = drift - gas_residual;  // the parcels' side of the books
  std::printf("parcel momentum %.6e, drag impulse exchanged %.6e, pressure impulse %.3e, total drift %.3e "
              "(relative %.2e), of which the gas solver's own %.3e; exchange residual %.3e (relative %.2e)\n",
              scale, drag_impulse.norm(), pressure_impulse.norm(), drift.norm(), drift.norm() / scale,
              gas_residual.norm(), ours.norm(), ours.norm() / scale);
  EXPECT_GT(drag_impulse.norm(), 0.1 * scale);  // the coupling did real work
  // The parcel phase and the exchange are exact to round-off: 1000 steps x ~10 operations of
  // relative size eps = 1e-16 on impulses ~ the parcel momentum give ~1e-13.
  EXPECT_LT(ours.norm(), 1e-12 * scale);
}

}  // namespace
