// Not a test: runs the cylinder wake (Wake.hpp) for the convergence and domain studies of
// docs/gas.md sec. 8.7 and writes the fields for scripts/gas_wake_plots.py.
//   gas_wake_tool RE CELLS_PER_D [WIDTH_D UPSTREAM_D DOWNSTREAM_D [SOLVER [FIELDS.csv]]]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "Wake.hpp"

using namespace riser::gas;
using namespace riser::gas::test;

namespace {

// Cell-centre velocity, vorticity and the obstacle mask, one row per cell.
void writeFields(const GasSolver& gas, const char* file) {
  const auto& g = gas.grid();
  std::vector<double> ux(g.cells()), uy(g.cells()), w(g.cells());
  gas.cellVelocityX(ux);
  gas.cellVelocityY(uy);
  gas.cellVorticity(w);
  std::ofstream out(file);
  out << "x,y,ux,uy,vorticity,inside\n";
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      const double x = g.xCentre(i), y = g.yCentre(j);
      out << x << ',' << y << ',' << ux[c] << ',' << uy[c] << ',' << w[c] << ','
          << (riser::core::obstacleDistance(g.obstacles, x, y) < 0.0 ? 1 : 0) << '\n';
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RE CELLS_PER_D [WIDTH_D UPSTREAM_D DOWNSTREAM_D [SOLVER [FIELDS.csv]]]\n", argv[0]);
    return 2;
  }
  WakeCase c;
  c.re = std::atof(argv[1]);
  c.cells_per_diameter = std::atoi(argv[2]);
  if (argc > 5) {
    c.width = std::atof(argv[3]);
    c.upstream = std::atof(argv[4]);
    c.downstream = std::atof(argv[5]);
  }
  if (argc > 6) c.pressure_solver = argv[6];
  if (const char* s = std::getenv("WAKE_CFL")) c.cfl = std::atof(s);
  if (const char* s = std::getenv("WAKE_STEADY")) c.steady = std::atof(s);
  if (const char* s = std::getenv("WAKE_FULL")) c.half = std::atoi(s) == 0;
  GasSolver gas(wakeGrid(c), wakeBoundaries(), wakeParams(c));
  const auto t0 = std::chrono::steady_clock::now();
  const double dt = gas.params().time_step;
  std::vector<double> u(gas.u().begin(), gas.u().end()), v(gas.v().begin(), gas.v().end());
  int n = 0;
  for (n = 1; n <= c.max_steps; ++n) {
    const StepReport rep = gas.advance();
    const double du = std::max(maxChange(u, gas.u()), maxChange(v, gas.v()));
    if (n % 100 == 0) {
      const WakeResult r = wakeResult(gas, c);
      std::printf("step %d t=%.2f du/dt=%.3e CD=%.5f CL=%.2e L=%.4f it=%d p_it=%d res=%.2e\n", n, n * dt, du / dt,
                  r.drag, r.lift, r.recirculation, rep.iterations, rep.pressure_iterations, rep.residual);
      std::fflush(stdout);
    }
    if (du < c.steady * dt) break;
    u.assign(gas.u().begin(), gas.u().end());
    v.assign(gas.v().begin(), gas.v().end());
  }
  const WakeResult r = wakeResult(gas, c);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("RESULT re=%g n=%d width=%g up=%g down=%g nx=%d ny=%d steps=%d CD=%.5f CL=%.3e L=%.5f seconds=%.1f\n",
              c.re, c.cells_per_diameter, c.width, c.upstream, c.downstream, gas.grid().nx, gas.grid().ny, n, r.drag,
              r.lift, r.recirculation, s);
  if (argc > 7) writeFields(gas, argv[7]);
  return 0;
}
