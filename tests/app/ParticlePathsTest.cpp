// Contract over every registered particle path (collision.model): each builds from one
// minimal configuration through the case, takes gas steps in a quiescent gas, keeps its
// parcel balance, and hands the gas exactly minus the drag impulse its particles received.
#include <gtest/gtest.h>

#include <omp.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "app/Case.hpp"
#include "app/ParticlePhases.hpp"
#include "core/Constants.hpp"
#include "gas/GasPhase.hpp"

using namespace riser;

namespace {

/// Glass beads fed at 1 m/s into a quiescent gas between periodic sides, without gravity:
/// the only force on the particles besides momentum-conserving collisions or contacts is the
/// drag (seed 001's beads, so that a DEM path resolves them at weight 1 in seconds; DEM keeps
/// them on the mid-plane of the 6 mm slab, DSMC spreads them through it).
core::Config minimalConfig(const std::string& path) {
  return core::Config::fromString(
      "run: {end_time: 10 ms, seed: 2, series_interval: 1 ms, sample_interval: 1 ms}\n"
      "geometry: {width: 20 mm, height: 100 mm, depth: 6 mm, nx: 8, ny: 40}\n"
      "boundaries:\n  left: {type: periodic}\n  right: {type: periodic}\n"
      "  bottom: {type: inlet, gas_velocity: 1 m/s}\n  top: {type: outlet}\n"
      "gas: {model: none, gravity: 0, time_step: 5e-5 s, density: 1.18 kg/m^3, viscosity: 1.8e-5 Pa s}\n"
      "particles:\n  diameter: 0.85 mm\n  density: 2500 kg/m^3\n  real_per_parcel: 1\n  time_step: 5e-5 s\n"
      "  drag: {model: beetstra}\n  inlet: {mass_flux: 32 kg/m^2/s, velocity: 1 m/s}\n"
      "cohesion: {hamaker: 1e-19 J}\n"
      // The slab is 7 beads deep: DSMC parcels move in 3D there, where bonds cannot break yet.
      "agglomeration: {tracking: {break_separation: 0}}\n"
      "collision: {model: " +
      path + "}\n");
}

Eigen::Vector2d momentum(const particles::Parcels& p) {
  Eigen::Vector2d sum{0.0, 0.0};
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = p.diameter()[k];
    const double m = p.weight()[k] * p.density()[k] * core::PI * d * d * d / 6.0;
    sum += m * Eigen::Vector2d{p.u()[k], p.v()[k]};
  }
  return sum;
}

}  // namespace

// Per gas step dP = J + (mass injected) v_in, and the explicit source times V dt sums to -J,
// both to round-off: ~sqrt(200 steps) 1e-16 |P|, so 1e-12 |P| is far above it and far below
// |J| ~ |P| dt / tau_p ~ 1e-5 |P|, which a path that loses or double-counts drag would miss by.
TEST(ParticlePaths, EveryPathBuildsStepsAndHandsTheGasMinusItsDrag) {
  // The balance holds for any thread count; one thread keeps the DEM steps fast on a busy machine.
  omp_set_num_threads(1);
  for (const std::string& name : app::particlePaths().names()) {
    app::Case c = app::Case::fromConfig(minimalConfig(name), "<minimal " + name + ">");
    EXPECT_EQ(c.collision_model, name);
    auto gas = gas::makeGasPhase(c.gas_model, c.grid, c.boundaries, c.gas);
    const auto phase = app::makeParticlePhase(c);
    const double dt = c.gas.time_step, v_in = c.particles.inlet.velocity, volume = c.grid.cellVolume();
    const std::size_t cells = c.grid.cells();
    std::vector<double> beta(cells), sx(cells), sy(cells), eps(cells);
    double braking = 0.0;  // total drag impulse on the rising particles, -y
    for (int step = 0; step < 200; ++step) {
      const Eigen::Vector2d before = momentum(phase->parcels());
      const double mass_in = phase->balance().mass_in;
      phase->advance(gas->view(), dt);
      phase->interphaseCoupling(beta, sx, sy);
      Eigen::Vector2d to_gas{0.0, 0.0};
      for (std::size_t k = 0; k < cells; ++k) to_gas += Eigen::Vector2d{sx[k], sy[k]} * volume * dt;
      const Eigen::Vector2d after = momentum(phase->parcels());
      const Eigen::Vector2d inflow{0.0, (phase->balance().mass_in - mass_in) * v_in};
      const double tol = 1e-12 * after.norm();
      ASSERT_NEAR(after.x() - before.x(), -to_gas.x(), tol) << name << " step " << step;
      ASSERT_NEAR(after.y() - before.y() - inflow.y(), -to_gas.y(), tol) << name << " step " << step;
      braking += to_gas.y();
    }
    EXPECT_GT(braking, 1e-6 * momentum(phase->parcels()).norm()) << name << ": the still gas brakes them";
    const particles::ParcelBalance& b = phase->balance();
    EXPECT_GT(b.injected, 20u) << name;
    EXPECT_EQ(b.exited_top + b.exited_bottom, 0u) << name;
    EXPECT_EQ(phase->parcels().size(), b.expectedResident()) << name;
    EXPECT_GT(phase->stepIndex(), 0u) << name;
    phase->porosity(eps);
    for (double e : eps) EXPECT_TRUE(e > 0.0 && e <= 1.0) << name;
    EXPECT_GT(phase->kineticEnergy(), 0.0) << name;
  }
}
