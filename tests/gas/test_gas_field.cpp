// GasFieldView interpolation, QuiescentGas, and the solver's divergence guard.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "GasTestUtil.hpp"
#include "gas/GasField.hpp"

namespace riser::gas {
namespace {

using namespace test;

// Bilinear interpolation reproduces any field linear in x and y exactly (to round-off)
// inside the band of stored values, and pressureGradientAt the gradient of a linear p.
TEST(GasFieldView, BilinearIsExactForLinearFields) {
  const core::Grid grid = core::Grid::uniform(7, 9, 0.007, 0.018, 0.001);
  const int nx = grid.nx, ny = grid.ny;
  std::vector<double> u((nx + 1) * ny), v(nx * (ny + 1)), p(nx * ny), eps(nx * ny, 1.0);
  const auto fu = [](double x, double y) { return 0.3 + 20.0 * x - 7.0 * y; };
  const auto fv = [](double x, double y) { return -0.1 + 5.0 * x + 11.0 * y; };
  const auto fp = [](double x, double y) { return 100.0 + 300.0 * x - 2000.0 * y; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) u[i + (nx + 1) * j] = fu(i * grid.dx, grid.yCentre(j));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) v[i + nx * j] = fv(grid.xCentre(i), j * grid.dy);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p[i + nx * j] = fp(grid.xCentre(i), grid.yCentre(j));
  GasFieldView view;
  view.grid = &grid;
  view.u = u;
  view.v = v;
  view.pressure = p;
  view.porosity = eps;
  for (double x : {0.0011, 0.0033, 0.0052, 0.0064}) {
    for (double y : {0.0021, 0.0077, 0.0123, 0.0155}) {
      const Eigen::Vector2d w = view.velocityAt(x, y);
      EXPECT_NEAR(w.x(), fu(x, y), 1e-13);
      EXPECT_NEAR(w.y(), fv(x, y), 1e-13);
      const Eigen::Vector2d g = view.pressureGradientAt(x, y);
      EXPECT_NEAR(g.x(), 300.0, 1e-9);
      EXPECT_NEAR(g.y(), -2000.0, 1e-9);
    }
  }
}

TEST(GasFieldView, PeriodicWrapIsContinuous) {
  const core::Grid grid = core::Grid::uniform(8, 8, 1.0, 1.0, 1.0);
  QuiescentGas gas(grid, 1.2, 1.5e-5, true, true);
  const GasFieldView view = gas.view();
  EXPECT_EQ(view.velocityAt(0.999, 0.001), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(view.pressureGradientAt(0.0, 0.5), Eigen::Vector2d(0.0, 0.0));
  EXPECT_DOUBLE_EQ(view.density, 1.2);
  EXPECT_EQ(view.u.size(), 9u * 8u);
  EXPECT_EQ(view.v.size(), 8u * 9u);
}

TEST(GasSolver, ViewMatchesStateAndNaNIsReportedWithCellAndStep) {
  const core::Grid grid = core::Grid::uniform(5, 4, 0.005, 0.004, 0.001);
  GasSolver gas(grid, core::Boundaries::periodicBox(), laminar(1.2, 1.5e-5, 1e-4));
  EXPECT_EQ(gas.view().u.data(), gas.u().data());
  std::vector<double> u(gas.u().begin(), gas.u().end()), v(gas.v().begin(), gas.v().end()), p(grid.cells(), 0.0);
  u[2 + 6 * 3] = std::numeric_limits<double>::quiet_NaN();
  gas.setState(u, v, p);
  try {
    gas.advance();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step 1"), std::string::npos) << what;
    EXPECT_NE(what.find("cell"), std::string::npos) << what;
  }
}

TEST(GasSolver, RejectsUnsupportedBoundaryLayouts) {
  const core::Grid grid = core::Grid::uniform(5, 4, 0.005, 0.004, 0.001);
  const GasParams p = laminar(1.2, 1.5e-5, 1e-4);
  core::Boundaries half_periodic;
  half_periodic.left = periodic();
  EXPECT_THROW(GasSolver(grid, half_periodic, p), std::invalid_argument);
  core::Boundaries side_inlet;
  side_inlet.left = inlet(0.1);
  EXPECT_THROW(GasSolver(grid, side_inlet, p), std::invalid_argument);
}

}  // namespace
}  // namespace riser::gas
