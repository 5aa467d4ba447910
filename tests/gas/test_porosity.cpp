// Porosity weighting, interphase coupling and gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "GasTestUtil.hpp"
#include "core/Constants.hpp"

namespace riser::gas {
namespace {

using namespace test;

core::Boundaries channel(double U) {
  core::Boundaries bc;
  bc.left = wall();
  bc.right = wall();
  bc.bottom = inlet(U);
  bc.top = outlet(0.0);
  return bc;
}

// A smooth prescribed porosity field between 0.45 and 0.95.
std::vector<double> porosityField(const core::Grid& g) {
  std::vector<double> eps(g.cells());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      eps[g.index(i, j)] = 0.7 + 0.25 * std::sin(core::PI * g.xCentre(i) / g.width) *
                                     std::cos(2.0 * core::PI * g.yCentre(j) / g.height);
  return eps;
}

// Requirement 5: Σ_faces ε u·n A over every cell vanishes to 1e-10 of the inlet flux of one
// cell, U Δx·depth. After each SIMPLEC correction the imbalance equals the residual of the
// pressure-correction solve (PCG to 1e-13 relative, or a direct solve), so round-off —
// ~1e-15 of the largest face flux times the condition of the sums — is what remains.
void checkContinuity(const std::string& solver) {
  const core::Grid grid = core::Grid::uniform(16, 48, 0.01, 0.03, 0.001);
  const double U = 0.05;
  GasParams p = laminar(1.2, 1.5e-5, 2e-3);
  p.solver.pressure_solver = solver;
  p.solver.pressure_tolerance = 1e-13;
  GasSolver gas(grid, channel(U), p);
  gas.setPorosity(porosityField(grid));
  const double flux = U * grid.dx * grid.depth;
  double overall = 0.0;
  for (int s = 0; s < 40; ++s) {
    gas.advance();
    double worst = 0.0;
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) worst = std::max(worst, std::abs(gas.volumeOutflow(i, j)));
    ASSERT_LE(worst / flux, 1e-10) << solver << " step " << s;
    overall = std::max(overall, worst / flux);
  }
  std::printf("%s: max over cells and 40 steps of |sum eps u.n A| / (U dx depth) = %.2e\n", solver.c_str(), overall);
  // superficial inlet velocity: ε v = U at every inlet face
  for (int i = 0; i < grid.nx; ++i) EXPECT_NEAR(gas.view().porosity[i] * gas.v()[i], U, 1e-15);
}

TEST(GasPorosity, VariablePorosityConservesGasVolumeInEveryCellFft) { checkContinuity("fft"); }
TEST(GasPorosity, VariablePorosityConservesGasVolumeInEveryCellEigen) { checkContinuity("eigen"); }

// Uniform porosity ε in a channel: the interstitial mean velocity is U/ε and, with −ε∇p and
// ∇·(ε τ), the developed gradient is that of Poiseuille flow at U/ε (same discrete factor
// 1/(1 + 2(Δx/W)²) as in the clear channel test).
TEST(GasPorosity, UniformPorosityChannelUsesInterstitialVelocity) {
  const int nx = 12, ny = 60;
  const double W = 0.01, L = 0.06, rho = 1.2, mu = 1.5e-5, eps = 0.5;
  const double U = 5.0 * (mu / rho) / W;
  const core::Grid grid = core::Grid::uniform(nx, ny, W, L, 0.001);
  GasParams p = laminar(rho, mu, 0.2 * W * W / (mu / rho) / nx);
  p.solver.momentum_sweeps = 10;
  GasSolver gas(grid, channel(U), p);
  gas.setPorosity(std::vector<double>(grid.cells(), eps));
  ASSERT_LT(runToSteady(gas, U / eps, 1e-10, 4000), 4000);
  const double dxw = grid.dx / W;
  const double expected = 12.0 * mu * (U / eps) / (W * W) / (1.0 + 2.0 * dxw * dxw);
  double p0 = 0.0, p1 = 0.0;
  for (int i = 0; i < nx; ++i) {
    p0 += gas.pressure()[grid.index(i, 30)];
    p1 += gas.pressure()[grid.index(i, 45)];
  }
  const double g = -(p1 - p0) / nx / (15 * grid.dy);
  EXPECT_NEAR(g / expected, 1.0, 1e-4);
}

core::Grid box() { return core::Grid::uniform(8, 6, 0.008, 0.006, 0.001); }

// With β = 0 the gas gains exactly Σ s V Δt of momentum in a periodic box (the face
// averages of s sum to the cell sum, convection and pressure are conservative). "Exactly"
// means to round-off of the sum: 1e-12 of Σ |s| V Δt (48 terms of ~1e-16 relative error each),
// once the SIMPLEC iterations are converged to round-off too (otherwise the momentum
// residual, ≤ tolerance × u_ref per face, is what is not conserved).
TEST(GasCoupling, ExplicitSourceIsDepositedExactly) {
  const core::Grid grid = box();
  GasParams p = laminar(1.2, 1.5e-5, 1e-4);
  p.solver.tolerance = 1e-13;
  p.solver.max_iterations = 100;
  GasSolver gas(grid, core::Boundaries::periodicBox(), p);
  std::vector<double> beta(grid.cells(), 0.0), sx(grid.cells()), sy(grid.cells());
  Eigen::Vector2d total(0.0, 0.0);
  double scale = 0.0;
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    sx[c] = 3.0 * std::sin(0.7 * c) + 1.0;
    sy[c] = -2.0 * std::cos(1.3 * c);
    total += Eigen::Vector2d(sx[c], sy[c]) * grid.cellVolume();
    scale += (std::abs(sx[c]) + std::abs(sy[c])) * grid.cellVolume() * p.time_step;
  }
  gas.setInterphaseCoupling(beta, sx, sy);
  Eigen::Vector2d m0 = gas.totalMomentum();
  for (int s = 0; s < 5; ++s) {
    gas.advance();
    const Eigen::Vector2d dm = gas.totalMomentum() - m0;
    EXPECT_NEAR(dm.x(), total.x() * p.time_step, 1e-12 * scale) << s;
    EXPECT_NEAR(dm.y(), total.y() * p.time_step, 1e-12 * scale) << s;
    m0 = gas.totalMomentum();
  }
}

// Uniform β with s = β u_p: implicit Euler gives u^{n+1} − u_p = (u^n − u_p) / (1 + β Δt/(ρ ε)) exactly.
TEST(GasCoupling, ImplicitDragRelaxesExactlyLikeImplicitEuler) {
  const core::Grid grid = box();
  GasParams p = laminar(1.2, 1.5e-5, 1e-4);
  p.solver.tolerance = 1e-14;
  p.solver.max_iterations = 100;
  p.initial.velocity_x = 0.3;
  p.initial.velocity_y = -0.1;
  GasSolver gas(grid, core::Boundaries::periodicBox(), p);
  const double eps = 0.8, beta = 5e3, up = 0.05, vp = 0.02;
  gas.setPorosity(std::vector<double>(grid.cells(), eps));
  gas.setInterphaseCoupling(std::vector<double>(grid.cells(), beta), std::vector<double>(grid.cells(), beta * up),
                            std::vector<double>(grid.cells(), beta * vp));
  double u = 0.3, v = -0.1;
  const double factor = 1.0 / (1.0 + beta * p.time_step / (p.density * eps));
  for (int s = 0; s < 10; ++s) {
    gas.advance();
    u = up + (u - up) * factor;
    v = vp + (v - vp) * factor;
    for (double x : gas.u()) ASSERT_NEAR(x, u, 1e-13);
    for (double x : gas.v()) ASSERT_NEAR(x, v, 1e-13);
  }
}

// Closed box under gravity: the gas stays at rest and p(y) is hydrostatic, Δp = −ρ g Δy
// between cell centres, exactly (no round-off amplification: one direct solve).
TEST(GasGravity, ClosedBoxIsHydrostatic) {
  const core::Grid grid = box();
  core::Boundaries bc;
  bc.left = bc.right = bc.bottom = bc.top = wall();
  GasParams p = laminar(1.2, 1.5e-5, 1e-3);
  p.gravity = core::STANDARD_GRAVITY;
  p.solver.tolerance = 1e-13;
  p.solver.max_iterations = 100;
  GasSolver gas(grid, bc, p);
  for (int s = 0; s < 3; ++s) gas.advance();
  for (int j = 0; j + 1 < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const double dp = gas.pressure()[grid.index(i, j + 1)] - gas.pressure()[grid.index(i, j)];
      EXPECT_NEAR(dp, -p.density * p.gravity * grid.dy, 1e-12);
    }
  }
  for (double x : gas.v()) EXPECT_NEAR(x, 0.0, 1e-14);
}

// A riser column with an outlet: p at the top face equals the outlet pressure, so the
// top cell centre sits ρ g Δy/2 above it, and the pressure increases downward by ρ g per m.
TEST(GasGravity, OutletFixesPressureLevel) {
  const core::Grid grid = core::Grid::uniform(5, 20, 0.005, 0.02, 0.001);
  GasParams p = laminar(1.2, 1.5e-5, 1e-3);
  p.gravity = core::STANDARD_GRAVITY;
  GasSolver gas(grid, channel(0.0), p);
  for (int s = 0; s < 3; ++s) gas.advance();
  const double p_out = 0.0;
  for (int j = 0; j < grid.ny; ++j) {
    const double expected = p_out + p.density * p.gravity * (grid.height - grid.yCentre(j));
    EXPECT_NEAR(gas.pressure()[grid.index(2, j)], expected, 1e-10);
  }
}

}  // namespace
}  // namespace riser::gas

namespace riser::gas {
namespace {

using namespace test;

// Time-varying porosity (particles filling a closed-bottom column): continuity with the
// ∂ε/∂t term, seed 000 Eq. (1). Per cell ρV(ε − ε_old)/Δt + Σ ρ ε_f u_f·n A = 0 to round-off,
// and the gas leaving through the outlet per step equals the volume the particles took.
TEST(GasPorosity, ChangingPorosityDisplacesGasThroughTheOutlet) {
  const core::Grid grid = core::Grid::uniform(6, 20, 0.006, 0.02, 0.001);
  core::Boundaries bc;
  bc.left = bc.right = bc.bottom = wall();
  bc.top = outlet(0.0);
  GasParams p = laminar(1.2, 1.5e-5, 1e-4);
  p.solver.tolerance = 1e-12;
  p.solver.max_iterations = 100;
  GasSolver gas(grid, bc, p);
  gas.advance();  // one step at ε = 1: a setPorosity before the first step sets the initial field
  std::vector<double> eps_old(grid.cells(), 1.0), eps(grid.cells());
  for (int s = 1; s <= 10; ++s) {
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i)  // a dense band growing from below, non-uniform across
        eps[grid.index(i, j)] = 1.0 - 0.002 * s * (1.0 + 0.5 * std::cos(3.0 * i)) * std::exp(-grid.yCentre(j) / 0.005);
    gas.setPorosity(eps);
    gas.advance();
    double taken = 0.0, worst = 0.0, scale = 0.0;
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t c = grid.index(i, j);
        const double dv = grid.cellVolume() * (eps_old[c] - eps[c]) / p.time_step;  // m^3/s taken by particles
        taken += dv;
        scale = std::max(scale, std::abs(dv));
        worst = std::max(worst, std::abs(gas.volumeOutflow(i, j) - dv));
      }
    }
    EXPECT_LE(worst, 1e-10 * scale) << "step " << s;
    double out = 0.0;
    for (int i = 0; i < grid.nx; ++i) out += gas.view().porosity[grid.index(i, grid.ny - 1)] * gas.v()[i + grid.nx * grid.ny] * grid.dx * grid.depth;
    EXPECT_NEAR(out, taken, 1e-10 * taken) << "step " << s;
    eps_old = eps;
  }
}

}  // namespace
}  // namespace riser::gas
