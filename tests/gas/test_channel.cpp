// Channel flows: plane Poiseuille (periodic, body force) and developing inlet→outlet flow.
#include <gtest/gtest.h>

#include <cmath>

#include "GasTestUtil.hpp"

namespace riser::gas {
namespace {

using namespace test;

// Plane Poiseuille between walls at y = 0 and y = H, periodic in x, driven by b_x:
// u(y) = b y (H − y) / (2 μ). On the MAC grid with ghost-cell walls the interior three-point
// stencil is exact for a quadratic; the wall ghost u_g = −u_0 misses the quadratic by
// b Δy²/(4μ), and the discrete solution is exactly the analytic one shifted by
// C = b Δy²/(8μ) (substitute u = u_exact + C into the wall-row equation). With 40 cells the
// relative error is (Δy/H)² = 6.25e-4 of the centreline value bH²/(8μ); the requirement is
// 0.5 %, and we check the predicted shift itself to 1e-6 of the centreline value (the
// steady-state criterion leaves < 1e-8).
TEST(GasChannel, PlanePoiseuilleMatchesAnalyticProfile) {
  const int ny = 40;
  const double H = 0.01, mu = 1.8e-5, rho = 1.2, b = 0.5;
  const core::Grid grid = core::Grid::uniform(4, ny, 0.004, H, 0.001);
  core::Boundaries bc;
  bc.left = bc.right = periodic();
  bc.bottom = wall();
  bc.top = wall();
  GasParams p = laminar(rho, mu, 0.0);
  p.time_step = 20.0 * rho * grid.dy * grid.dy / mu;  // viscous number 20: fast to steady state
  p.body_force_x = b;
  p.solver.momentum_sweeps = 20;
  GasSolver gas(grid, bc, p);
  const double u_c = b * H * H / (8.0 * mu);
  const int steps = runToSteady(gas, u_c, 1e-11, 5000);
  ASSERT_LT(steps, 5000);
  const double shift = b * grid.dy * grid.dy / (8.0 * mu);
  double max_err = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double y = grid.yCentre(j);
    const double exact = b * y * (H - y) / (2.0 * mu);
    for (int i = 0; i < grid.nx; ++i) {
      const double u = gas.u()[i + (grid.nx + 1) * j];
      max_err = std::max(max_err, std::abs(u - exact));
      EXPECT_NEAR(u - exact, shift, 1e-6 * u_c) << "row " << j;
    }
  }
  EXPECT_LE(max_err, 0.005 * u_c);
  RecordProperty("max_error_over_centreline", std::to_string(max_err / u_c));
  std::printf("Poiseuille: max error / u_c = %.3e (predicted %.3e), steps %d\n", max_err / u_c, shift / u_c, steps);
}

}  // namespace
}  // namespace riser::gas

namespace riser::gas {
namespace {

using namespace test;

// Mean pressure gradient −dp/dy over rows [j0, j1) of cell centres, averaged across the width.
double meanGradient(const GasSolver& gas, int j0, int j1) {
  const auto& g = gas.grid();
  double p0 = 0.0, p1 = 0.0;
  for (int i = 0; i < g.nx; ++i) {
    p0 += gas.pressure()[g.index(i, j0)];
    p1 += gas.pressure()[g.index(i, j1)];
  }
  return -(p1 - p0) / g.nx / ((j1 - j0) * g.dy);
}

// Developing flow between walls at x = 0 and x = W: uniform inlet U at the bottom, fixed
// pressure at the top. Downstream of the entrance length (≈ 0.05 Re W, here 0.5 W at Re = 10)
// the profile is parabolic and −dp/dy = 12 μ U / W². On the MAC grid the developed discrete
// profile is the parabola shifted by G Δx²/(8μ) (see the Poiseuille test), and its
// midpoint-rule mean gives U = G W²/(12μ) (1 + 2 (Δx/W)²) exactly, so the discrete gradient
// is 12μU/W² / (1 + 2(Δx/W)²): 0.5 % below the analytic value at 20 cells. The requirement
// is 1 % against 12μU/W²; the discrete prediction is checked to 1e-4 (what remains is the
// steady-state tolerance and the exponentially small development residue at 4 W).
TEST(GasChannel, DevelopingChannelReachesPoiseuillePressureGradient) {
  const int nx = 20, ny = 100;
  const double W = 0.01, L = 0.1, rho = 1.2, mu = 1.5e-5;
  const double U = 10.0 * (mu / rho) / W;  // Re = 10
  const core::Grid grid = core::Grid::uniform(nx, ny, W, L, 0.001);
  core::Boundaries bc;
  bc.left = wall();
  bc.right = wall();
  bc.bottom = inlet(U);
  bc.top = outlet(0.0);
  GasParams p = laminar(rho, mu, 0.2 * W * W / (mu / rho) / nx);
  p.solver.momentum_sweeps = 10;
  GasSolver gas(grid, bc, p);
  const int steps = runToSteady(gas, U, 1e-10, 4000);
  ASSERT_LT(steps, 4000);
  const double analytic = 12.0 * mu * U / (W * W);
  const double dxw = grid.dx / W;
  const double discrete = analytic / (1.0 + 2.0 * dxw * dxw);
  const double g = meanGradient(gas, 40, 70);  // 4 W .. 7 W from the inlet, well developed
  std::printf("developing channel: -dp/dy = %.6e, 12muU/W^2 = %.6e (rel %.3e), discrete prediction rel %.3e, steps %d\n",
              g, analytic, g / analytic - 1.0, g / discrete - 1.0, steps);
  EXPECT_NEAR(g / analytic, 1.0, 0.01);
  EXPECT_NEAR(g / discrete, 1.0, 1e-4);
  // Mass: what enters leaves.
  double out = 0.0;
  for (int i = 0; i < nx; ++i) out += gas.v()[i + nx * ny] * grid.dx;
  EXPECT_NEAR(out / (U * W), 1.0, 1e-10);
}

}  // namespace
}  // namespace riser::gas
