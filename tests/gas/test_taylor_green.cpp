// Spatial order of accuracy on the decaying Taylor–Green vortex (periodic box).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "GasTestUtil.hpp"
#include "core/Constants.hpp"

namespace riser::gas {
namespace {

using namespace test;

// Exact solution (Taylor & Green 1937), k = 2π/L:
//   u = −U cos kx sin ky F,  v = U sin kx cos ky F,  p = −ρU²/4 (cos 2kx + cos 2ky) F²,
//   F = exp(−2νk²t).
struct TaylorGreen {
  double U = 1.0, k = 2.0 * core::PI, nu = 0.01, rho = 1.0;
  double F(double t) const { return std::exp(-2.0 * nu * k * k * t); }
  double u(double x, double y, double t) const { return -U * std::cos(k * x) * std::sin(k * y) * F(t); }
  double v(double x, double y, double t) const { return U * std::sin(k * x) * std::cos(k * y) * F(t); }
  double p(double x, double y, double t) const {
    return -0.25 * rho * U * U * (std::cos(2 * k * x) + std::cos(2 * k * y)) * F(t) * F(t);
  }
};

struct TgError {
  double dx, l2_u, l2_v, max_u;
};

TgError runTaylorGreen(int n, Convection scheme) {
  const TaylorGreen tg;
  const core::Grid grid = core::Grid::uniform(n, n, 1.0, 1.0, 1.0);
  const core::Boundaries bc = core::Boundaries::periodicBox();
  // Δt ∝ Δx²: the first-order time error then shrinks like the second-order space error,
  // and at N = 16 it is already below it (λΔt = 2νk²Δt = 0.012).
  const double end = 0.25, dt = end / (16.0 * (n / 16.0) * (n / 16.0));
  GasParams p = laminar(tg.rho, tg.nu * tg.rho, dt);
  p.solver.convection = scheme;
  p.solver.tolerance = 1e-11;
  p.solver.max_iterations = 50;
  GasSolver gas(grid, bc, p);
  std::vector<double> u((n + 1) * n), v(n * (n + 1)), pr(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i) u[i + (n + 1) * j] = tg.u(i * grid.dx, grid.yCentre(j), 0.0);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i) v[i + n * j] = tg.v(grid.xCentre(i), j * grid.dy, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) pr[i + n * j] = tg.p(grid.xCentre(i), grid.yCentre(j), 0.0);
  gas.setState(u, v, pr);
  const int steps = static_cast<int>(std::lround(end / dt));
  for (int s = 0; s < steps; ++s) gas.advance();
  double su = 0.0, sv = 0.0, mu = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double eu = gas.u()[i + (n + 1) * j] - tg.u(i * grid.dx, grid.yCentre(j), end);
      const double ev = gas.v()[i + n * j] - tg.v(grid.xCentre(i), j * grid.dy, end);
      su += eu * eu;
      sv += ev * ev;
      mu = std::max(mu, std::abs(eu));
    }
  }
  return {grid.dx, std::sqrt(su / (n * n)), std::sqrt(sv / (n * n)), mu};
}

// Requirement: measured order ≥ 1.8 on three grids. With central deferred correction the
// scheme is formally second order (central diffusion and convection, MAC pressure
// coupling), so the measured L2 order must lie in [1.8, 2.2]. With the van Leer limiter
// (the default) the limiter's clipping at the vortex extrema adds an error that falls
// faster than Δx² on these grids (pre-asymptotic: measured 3.0 and 3.4), so only the
// lower bound 1.8 applies.
void checkOrder(Convection scheme, const char* name, double max_order, std::vector<TgError>& e) {
  for (int n : {16, 32, 64}) e.push_back(runTaylorGreen(n, scheme));
  std::ofstream csv;
  if (const char* dir = std::getenv("RISER_GAS_CSV_DIR")) csv.open(std::string(dir) + "/gas_convergence_" + name + ".csv");
  if (csv) csv << "dx,l2_u,l2_v,max_u\n";
  for (const auto& x : e) {
    std::printf("Taylor-Green %s dx = %.5f: L2(u) = %.3e, L2(v) = %.3e, max(u) = %.3e\n", name, x.dx, x.l2_u, x.l2_v,
                x.max_u);
    if (csv) csv << x.dx << ',' << x.l2_u << ',' << x.l2_v << ',' << x.max_u << '\n';
  }
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    const double order_u = std::log2(e[k].l2_u / e[k + 1].l2_u), order_v = std::log2(e[k].l2_v / e[k + 1].l2_v);
    std::printf("  %s order (L2) grid %zu->%zu: u %.3f, v %.3f\n", name, k, k + 1, order_u, order_v);
    EXPECT_GE(order_u, 1.8);
    EXPECT_GE(order_v, 1.8);
    EXPECT_LE(order_u, max_order);
  }
}

TEST(GasTaylorGreen, CentralIsSecondOrderInSpace) {
  std::vector<TgError> e;
  checkOrder(Convection::Central, "central", 2.2, e);
}

TEST(GasTaylorGreen, VanLeerIsAtLeastSecondOrderInSpace) {
  std::vector<TgError> e;
  checkOrder(Convection::VanLeer, "van_leer", 1e9, e);
}

}  // namespace
}  // namespace riser::gas
