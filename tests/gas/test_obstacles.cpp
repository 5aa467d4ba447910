// Obstacles in the gas solver (docs/gas.md sec. 4a), fast checks: solid faces at rest, the
// no-slip condition at the true surface, mass conservation around the body, the automatic
// pressure-solver choice, and the force on a body in a fluid at rest (Archimedes, exact).
#include <gtest/gtest.h>

#include <cmath>

#include "GasTestUtil.hpp"
#include "Wake.hpp"

namespace riser::gas::test {
namespace {

// A coarse cylinder wake at Re = 20, D/Δx = 8, in a 9 D x 12 D channel, 60 steps of CFL 2
// (t = 15 D/U: the recirculation has formed).
WakeCase smallWake(const std::string& solver) {
  WakeCase c;
  c.re = 20.0;
  c.cells_per_diameter = 8;
  c.width = 9.0;
  c.upstream = 4.0;
  c.downstream = 8.0;
  c.pressure_solver = solver;
  c.half = false;  // the body inside the channel, as an input has it
  return c;
}

void march(GasSolver& gas, int steps) {
  for (int n = 0; n < steps; ++n) gas.advance();
}

// The surface velocity at every cut face, extrapolated linearly along each cut grid line from
// the face and the one behind it (away from the surface) to the surface point θ spacings
// ahead; max and rms over the cut lines, in U.
std::pair<double, double> surfaceSlip(const GasSolver& gas) {
  const ImmersedBoundary& ib = gas.immersedBoundary();
  double worst = 0.0, sum2 = 0.0;
  int lines = 0;
  const auto check = [&](const ImmersedFaces& faces, std::span<const double> phi, std::ptrdiff_t row) {
    const std::ptrdiff_t step[4] = {1, -1, row, -row};
    for (const CutFace& cut : faces.cut) {
      for (int d = 0; d < 4; ++d) {
        if (cut.theta[d] == 1.0) continue;
        const double here = phi[cut.face], behind = phi[cut.face - step[d]];
        const double slip = std::abs(here + cut.theta[d] * (here - behind));
        worst = std::max(worst, slip);
        sum2 += slip * slip;
        ++lines;
      }
    }
  };
  check(ib.u(), gas.u(), gas.grid().nx + 1);
  check(ib.v(), gas.v(), gas.grid().nx);
  return {worst, std::sqrt(sum2 / lines)};
}

// Solid faces stay exactly at rest; the slip extrapolated to the surface is the curvature of
// the profile over two faces, O(Δx²) once the boundary layer (δ ≈ D/√Re = 0.22 D) spans
// several cells. Here it spans 1.8 and 3.6: the rms falls by 2.6 from D/Δx = 8 to 16
// (0.104 U to 0.039 U; max 0.27 U to 0.14 U, at the separation points).
TEST(Obstacles, SolidFacesStayAtRestAndTheSurfaceIsNoSlip) {
  std::pair<double, double> slip[2];
  for (int k = 0; k < 2; ++k) {
    WakeCase c = smallWake("auto");
    c.cells_per_diameter = 8 << k;
    c.cfl = 2.0 * (1 << k);  // the same 60 steps to t = 15 D/U
    GasSolver gas(wakeGrid(c), wakeBoundaries(), wakeParams(c));
    march(gas, 60);
    const ImmersedBoundary& ib = gas.immersedBoundary();
    ASSERT_FALSE(ib.u().solid.empty());
    for (const std::size_t f : ib.u().solid) EXPECT_EQ(gas.u()[f], 0.0);
    for (const std::size_t f : ib.v().solid) EXPECT_EQ(gas.v()[f], 0.0);
    slip[k] = surfaceSlip(gas);
    std::printf("D/dx = %d: surface slip max %.4f U, rms %.4f U\n", c.cells_per_diameter, slip[k].first, slip[k].second);
  }
  EXPECT_GT(slip[0].second / slip[1].second, 2.0);  // first order would give 2 at best
  EXPECT_LT(slip[1].second, 0.05);
}

TEST(Obstacles, MassIsConservedInEveryCellAroundTheBody) {
  const WakeCase c = smallWake("auto");
  GasSolver gas(wakeGrid(c), wakeBoundaries(), wakeParams(c));
  const core::Grid& g = gas.grid();
  double worst = 0.0, outflow = 0.0;
  for (int n = 0; n < 30; ++n) {
    gas.advance();
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) worst = std::max(worst, std::abs(gas.volumeOutflow(i, j)));
  }
  for (int i = 0; i < g.nx; ++i) outflow += gas.v()[i + static_cast<std::size_t>(g.nx) * g.ny] * g.dx * g.depth;
  const double scale = 1.0 * g.dx * g.depth;  // U Δx depth
  std::printf("max cell volume imbalance %.2e U dx depth; outflow/inflow - 1 = %.2e\n", worst / scale,
              outflow / (g.width * g.depth) - 1.0);
  EXPECT_LT(worst / scale, 1e-10);
  EXPECT_NEAR(outflow / (g.width * g.depth), 1.0, 1e-10);
}

// `auto` uses LDLT with obstacles; `fft` falls back to PCG preconditioned by the transform
// solve, and both give the same flow.
TEST(Obstacles, PressureSolverFallsBackAndAgrees) {
  const WakeCase a = smallWake("auto"), f = smallWake("fft");
  GasSolver ga(wakeGrid(a), wakeBoundaries(), wakeParams(a)), gf(wakeGrid(f), wakeBoundaries(), wakeParams(f));
  EXPECT_EQ(ga.pressureSolverName(), "eigen");
  EXPECT_EQ(gf.pressureSolverName(), "fft");
  StepReport rf;
  for (int n = 0; n < 20; ++n) {
    ga.advance();
    rf = gf.advance();
  }
  EXPECT_GT(rf.pressure_iterations, rf.iterations);  // PCG: more than one iteration per solve
  double du = 0.0;
  for (std::size_t k = 0; k < ga.v().size(); ++k) du = std::max(du, std::abs(ga.v()[k] - gf.v()[k]));
  EXPECT_LT(du, 1e-8);
  EXPECT_NEAR(ga.obstacleForces()[0].y(), gf.obstacleForces()[0].y(), 1e-8 * std::abs(ga.obstacleForces()[0].y()));
}

// Gas at rest in a closed box under a uniform body force b (N/m³) along y: the pressure is
// hydrostatic, and the force on a body is the pressure's, −b times the volume its solid
// v-faces stand for (Archimedes on the discrete body), exactly; nothing along x.
TEST(Obstacles, ForceOnABodyInGasAtRestIsArchimedes) {
  core::Grid grid = core::Grid::uniform(24, 32, 1.2, 1.6, 0.1);
  grid.obstacles.push_back(core::Obstacle::circle(0.6, 0.7, 0.5));
  grid.obstacles.push_back(core::Obstacle::rectangle(0.6, 1.25, 0.4, 0.2));
  core::Boundaries bc;
  bc.left = bc.right = bc.bottom = bc.top = wall();
  GasParams p = laminar(1.0, 0.01, 0.05);
  p.body_force_y = 3.0;
  GasSolver gas(grid, bc, p);
  march(gas, 20);
  const ImmersedBoundary& ib = gas.immersedBoundary();
  for (std::size_t k = 0; k < 2; ++k) {
    std::size_t solid = 0;
    for (const int o : ib.v().solid_obstacle) solid += o == static_cast<int>(k) ? 1 : 0;
    const double archimedes = -3.0 * static_cast<double>(solid) * grid.cellVolume();
    EXPECT_NEAR(gas.obstacleForces()[k].y(), archimedes, 1e-10 * std::abs(archimedes)) << k;
    EXPECT_NEAR(gas.obstacleForces()[k].x(), 0.0, 1e-10 * std::abs(archimedes)) << k;
  }
  double v_max = 0.0;
  for (const double v : gas.v()) v_max = std::max(v_max, std::abs(v));
  EXPECT_LT(v_max, 1e-9);  // at rest to the SIMPLEC tolerance (1e-6 of b Δt/ρ = 0.15 m/s)
}

}  // namespace
}  // namespace riser::gas::test
