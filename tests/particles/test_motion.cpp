// Equation of motion (seed 000 Eq. 6): exact exponential step, drag exchange, buoyancy, and
// the padded gas sampler against gas::GasFieldView.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "particles/GasSampler.hpp"
#include "particles/ParticleMotion.hpp"
#include "particles/drag/NoDrag.hpp"
#include "particles/drag/Stokes.hpp"
#include "particles/owned_gas.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;
using riser::test::OwnedGas;

TEST(PhiFunctions, MatchSeriesAndClosedFormEverywhere) {
  for (const double z : {0.0, 1e-8, 5e-4, 1e-3, 2e-3, 0.1, 1.0, 10.0, 1e3}) {
    const long double zl = z;
    const long double f1 = z == 0.0 ? 1.0L : -std::expm1(-zl) / zl;
    const long double f2 = z == 0.0 ? 0.5L : (zl + std::expm1(-zl)) / (zl * zl);
    EXPECT_NEAR(particles::phi1(z), static_cast<double>(f1), 1e-12) << z;
    EXPECT_NEAR(particles::phi2(z), static_cast<double>(f2), 1e-12) << z;
  }
}

// Stokes drag is constant, so the exponential step is exact for any dt: one step of 3 tau
// and 1000 steps of 0.003 tau give the analytic v(t) = u_g + (v0 - u_g) e^(-t/tau) and
// x(t) = x0 + u_g t + (v0 - u_g) tau (1 - e^(-t/tau)), to round-off.
TEST(ParticleMotion, ExactRelaxationInUniformFlowForAnyStep) {
  OwnedGas g(core::Grid::uniform(4, 4, 1.0, 1.0, 1e-6), true, true);
  std::fill(g.u.begin(), g.u.end(), 0.3);
  std::fill(g.v.begin(), g.v.end(), -0.2);
  const double d = 1e-6, rho = 1600.0, m = rho * core::PI * d * d * d / 6.0;
  const double tau = m / (3.0 * core::PI * g.view.viscosity * d);
  for (const int steps : {1, 1000}) {
    particles::ParticleMotion motion(std::make_unique<particles::Stokes>(), {0.0, 0.0});
    particles::Parcels p;
    p.add({0.5, 0.5, -1.0, 2.0, 0.5, d, rho, 100.0});
    particles::DragExchange ex;
    ex.resize(g.grid.cells());
    const double t = 3.0 * tau;  // one step of 3 relaxation times, or 1000 steps of 0.003 tau
    for (int k = 0; k < steps; ++k) {
      p.sortByBin({&g.grid, 1, 1});
      motion.advance(p, g.view, t / steps, ex);
    }
    const double e = std::exp(-t / tau);
    EXPECT_NEAR(p.u()[0], 0.3 + (-1.0 - 0.3) * e, 1e-13) << steps;
    EXPECT_NEAR(p.v()[0], -0.2 + (2.0 + 0.2) * e, 1e-13) << steps;
    EXPECT_NEAR(p.w()[0], 0.5 * e, 1e-13) << "w relaxes towards the gas's zero w";
    EXPECT_NEAR(p.x()[0], 0.5 + 0.3 * t + (-1.0 - 0.3) * tau * (1.0 - e), 1e-15) << steps;
    // Drag impulse received = W m (v - v0) exactly (no other force).
    EXPECT_NEAR(ex.total().x(), 100.0 * m * (p.u()[0] + 1.0), 1e-12 * 100.0 * m);
    EXPECT_NEAR(ex.total().y(), 100.0 * m * (p.v()[0] - 2.0), 1e-12 * 100.0 * m);
  }
}

// Across the depth there is no gas velocity and no force but drag: with Stokes drag the
// exact step gives w = w0 e^(-t/tau) and z = z0 + w0 tau (1 - e^(-t/tau)) for any step
// (DepthMotion::Free); with DepthMotion::Pinned (one layer) z never moves and w relaxes alike.
TEST(ParticleMotion, DepthMotionIsExactRelaxationOrPinned) {
  OwnedGas g(core::Grid::uniform(4, 4, 1.0, 1.0, 1.0), true, true);
  const double d = 1e-6, rho = 1600.0, m = rho * core::PI * d * d * d / 6.0;
  const double tau = m / (3.0 * core::PI * g.view.viscosity * d), t = 2.0 * tau;
  for (const auto depth : {particles::DepthMotion::Free, particles::DepthMotion::Pinned}) {
    for (const int steps : {1, 100}) {
      particles::ParticleMotion motion(std::make_unique<particles::Stokes>(), {0.0, 0.0}, depth);
      particles::Parcels p;
      p.add({0.5, 0.5, 0.0, 0.0, 0.3, d, rho, 100.0, 0.4});
      particles::DragExchange ex;
      ex.resize(g.grid.cells());
      for (int k = 0; k < steps; ++k) {
        p.sortByBin({&g.grid, 1, 1, 2});
        motion.advance(p, g.view, t / steps, ex);
      }
      const double e = std::exp(-t / tau);
      EXPECT_NEAR(p.w()[0], 0.3 * e, 1e-13) << steps;
      if (depth == particles::DepthMotion::Free)
        EXPECT_NEAR(p.z()[0], 0.4 + 0.3 * tau * (1.0 - e), 1e-15) << steps;
      else
        EXPECT_EQ(p.z()[0], 0.4) << "one layer: z stays on its plane";
      EXPECT_EQ(ex.total().norm(), 0.0) << "w gives the depth-averaged gas nothing";
    }
  }
  // Free flight (no drag, uniform pressure: the ballistic path) moves z by w dt.
  particles::ParticleMotion free(std::make_unique<particles::NoDrag>(), {0.0, 0.0}, particles::DepthMotion::Free);
  particles::Parcels p;
  p.add({0.5, 0.5, 0.0, 0.0, -0.5, d, rho, 1.0, 0.6});
  particles::DragExchange ex;
  ex.resize(g.grid.cells());
  p.sortByBin({&g.grid, 1, 1});
  free.advance(p, g.view, 0.2, ex);
  EXPECT_NEAR(p.z()[0], 0.5, 1e-15);
  EXPECT_EQ(p.w()[0], -0.5);
}

// Free flight (drag none) under gravity: x = x0 + v0 t + g t^2/2 exactly (phi2(0) = 1/2).
TEST(ParticleMotion, BallisticWithoutDrag) {
  OwnedGas g(core::Grid::uniform(3, 3, 10.0, 10.0, 1e-6), true, true);
  particles::ParticleMotion motion(std::make_unique<particles::NoDrag>(), {0.0, -core::STANDARD_GRAVITY});
  particles::Parcels p;
  p.add({5.0, 5.0, 1.0, 2.0, 0.0, 1e-6, 1600.0, 1.0});
  particles::DragExchange ex;
  ex.resize(g.grid.cells());
  p.sortByBin({&g.grid, 1, 1});
  motion.advance(p, g.view, 0.1, ex);
  EXPECT_NEAR(p.x()[0], 5.1, 1e-14);
  EXPECT_NEAR(p.y()[0], 5.0 + 0.2 - 0.5 * core::STANDARD_GRAVITY * 0.01, 1e-14);
  EXPECT_NEAR(p.v()[0], 2.0 - core::STANDARD_GRAVITY * 0.1, 1e-14);
  // No drag and a uniform pressure: nothing is exchanged (the free-flight path adds nothing).
  EXPECT_EQ(ex.total().norm(), 0.0);
  EXPECT_EQ(ex.totalPressure().norm(), 0.0);
  EXPECT_EQ(ex.time, 0.1);
}

// -V_p grad p: a particle as dense as the gas in hydrostatic gas (dp/dy = -rho_g g) is
// neutrally buoyant and stays at rest, whatever the drag, none included (so the free-flight
// path must not be taken when the pressure varies).
TEST(ParticleMotion, HydrostaticPressureGradientMakesNeutralBuoyancy) {
  OwnedGas g(core::Grid::uniform(3, 5, 1.0, 1.0, 1e-6), false, false);
  const double rho_g = g.view.density, grav = core::STANDARD_GRAVITY;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 3; ++i) g.p[g.grid.index(i, j)] = -rho_g * grav * g.grid.yCentre(j);
  for (const bool with_drag : {true, false}) {
    std::unique_ptr<particles::DragLaw> law = std::make_unique<particles::NoDrag>();
    if (with_drag) law = std::make_unique<particles::Stokes>();
    particles::ParticleMotion motion(std::move(law), {0.0, -grav});
    particles::Parcels p;
    p.add({0.5, 0.5, 0.0, 0.0, 0.0, 1e-6, rho_g, 1.0});
    particles::DragExchange ex;
    ex.resize(g.grid.cells());
    for (int k = 0; k < 10; ++k) {
      p.sortByBin({&g.grid, 1, 1});
      motion.advance(p, g.view, 1e-4, ex);
    }
    EXPECT_NEAR(p.v()[0], 0.0, 1e-12) << (with_drag ? "stokes" : "none");
    EXPECT_NEAR(p.y()[0], 0.5, 1e-14) << (with_drag ? "stokes" : "none");
  }
}

// The padded sampler reproduces GasFieldView's interpolation (same stencil and formula; the
// only difference is x * (1/dx) for x / dx, i.e. round-off).
class SamplerMatchesView : public ::testing::TestWithParam<std::pair<bool, bool>> {};
TEST_P(SamplerMatchesView, VelocityAndPressureGradient) {
  const auto [px, py] = GetParam();
  OwnedGas g(core::Grid::uniform(5, 4, 0.5, 0.8, 1e-6), px, py);
  // One side of each kind of tangential condition (used only where the direction is not
  // periodic), sampled both ways (particles.gas_near_sides: first_value, side_conditions).
  g.view.left = {true, 0.3};    // moving no-slip wall
  g.view.right = {false, 0.0};  // free-slip
  g.view.bottom = {true, 0.0};  // inlet or resting wall
  g.view.top = {false, 0.0};    // outlet
  core::RandomStream rng(2, core::Stream::Test, 0, 0);
  for (auto* f : {&g.u, &g.v, &g.p}) for (double& x : *f) x = rng.normal();
  for (const bool sides : {false, true}) {
    g.view.sample_side_conditions = sides;
    particles::GasSampler s;
    s.bind(g.view);
    for (int k = 0; k < 2000; ++k) {
      const double x = rng.uniform(0.0, g.grid.width), y = rng.uniform(0.0, g.grid.height);
      EXPECT_NEAR((s.velocityAt(x, y) - g.view.velocityAt(x, y)).norm(), 0.0, 1e-12) << sides;
      EXPECT_NEAR((s.pressureGradientAt(x, y) - g.view.pressureGradientAt(x, y)).norm(), 0.0, 1e-10);
    }
    // The edges exactly (x = width, y = height are reachable after a wall rebound).
    for (const double x : {0.0, g.grid.width})
      for (const double y : {0.0, g.grid.height}) {
        EXPECT_NEAR((s.velocityAt(x, y) - g.view.velocityAt(x, y)).norm(), 0.0, 1e-12) << sides;
        EXPECT_NEAR((s.pressureGradientAt(x, y) - g.view.pressureGradientAt(x, y)).norm(), 0.0, 1e-10);
      }
  }
}
INSTANTIATE_TEST_SUITE_P(Edges, SamplerMatchesView,
                         ::testing::Values(std::pair{false, false}, std::pair{true, false}, std::pair{false, true},
                                           std::pair{true, true}));

}  // namespace

#include "agglomeration/VanDerWaals.hpp"
#include "dsmc/CohesiveForce.hpp"

namespace {

// F_v of seed 000 Eq. (11): two parcels of one sub-cell at surface gap s attract with
// A d / (24 s^2) along the line of centres, held at the cut-off below s_cut, zero beyond
// x_max; parcels in different sub-cells do not interact.
TEST(CohesiveForce, PairForceIsEquation11WithCutOff) {
  agglomeration::VanDerWaalsParams vp;  // A = 1e-19 J, s_cut = 0.4 nm, x_max = 400 nm
  const agglomeration::VanDerWaals law(vp);
  const dsmc::CohesiveForce cohesive(law);
  const auto grid = core::Grid::uniform(3, 3, 3e-4, 3e-4, 1e-6);
  const particles::Binning bins{&grid, 2, 2};
  const double d = 1e-6;
  for (const double gap : {1e-10, 1e-8, 2e-7, 1e-6}) {
    particles::Parcels p;
    p.add({1.2e-4, 1.2e-4, 0, 0, 0, d, 1600.0, 100.0});
    p.add({1.2e-4 + (d + gap) * 0.6, 1.2e-4 + (d + gap) * 0.8, 0, 0, 0, d, 1600.0, 100.0});
    p.add({2.9e-4, 2.9e-4, 0, 0, 0, d, 1600.0, 100.0});  // another cell: no force
    p.sortByBin(bins);
    std::vector<double> f;
    cohesive.compute(p, bins, f);
    const double s = std::max(gap, 4e-10);
    const double expected = gap > 4e-7 ? 0.0 : 1e-19 * d / (24.0 * s * s);
    // Parcel of id 0 is pulled towards id 1, along (0.6, 0.8).
    const std::size_t k0 = p.id()[0] == 0 ? 0 : 1;
    EXPECT_NEAR(f[2 * k0], 0.6 * expected, 1e-12 * expected + 1e-30) << gap;
    EXPECT_NEAR(f[2 * k0 + 1], 0.8 * expected, 1e-12 * expected + 1e-30) << gap;
    EXPECT_NEAR(f[2 * (1 - k0)] + f[2 * k0], 0.0, 1e-12 * expected + 1e-30) << "equal and opposite";
    EXPECT_EQ(f[4], 0.0);
  }
}

}  // namespace
