// ms per gas time step on the seed 000 Table 1 riser grid: 40 x 150 cells, 50 mm x 1000 mm,
// inlet 0.46 m/s, ε_g ≈ 1, Δt = 1e-5 s, all SIMPLEC iterations included, one core.
#include <benchmark/benchmark.h>

#include "gas/GasSolver.hpp"

namespace {

using namespace riser;

void runSteps(benchmark::State& state, const std::string& solver_name, bool variable) {
  const core::Grid grid = core::Grid::uniform(40, 150, 0.05, 1.0, 1e-6);
  core::Boundaries bc;
  bc.bottom.kind = core::BoundaryKind::Inlet;
  bc.bottom.gas_velocity = 0.46;
  bc.top.kind = core::BoundaryKind::Outlet;
  gas::GasParams p;
  p.solver.pressure_solver = solver_name;
  p.initial.from_inlet = true;
  gas::GasSolver solver(grid, bc, p);
  std::vector<double> eps(grid.cells(), 1.0);
  if (variable) {
    for (std::size_t c = 0; c < eps.size(); ++c) eps[c] = 0.99 + 0.01 * std::sin(0.37 * c);
  }
  solver.setPorosity(eps);
  for (int s = 0; s < 200; ++s) solver.advance();  // past the start-up transient
  double iterations = 0.0, share = 0.0, pressure_iterations = 0.0;
  long steps = 0;
  for (auto _ : state) {
    if (variable) solver.setPorosity(eps);  // coefficients change every step in a coupled run
    const gas::StepReport r = solver.advance();
    iterations += r.iterations;
    share += r.pressure_time_share;
    pressure_iterations += r.pressure_iterations;
    ++steps;
  }
  state.counters["outer_iterations"] = iterations / steps;
  state.counters["pressure_share"] = share / steps;
  state.counters["pressure_iterations"] = pressure_iterations / steps;
}

void BM_RiserStepFft(benchmark::State& s) { runSteps(s, "fft", false); }
void BM_RiserStepFftVariablePorosity(benchmark::State& s) { runSteps(s, "fft", true); }
void BM_RiserStepEigen(benchmark::State& s) { runSteps(s, "eigen", false); }
void BM_RiserStepEigenVariablePorosity(benchmark::State& s) { runSteps(s, "eigen", true); }

BENCHMARK(BM_RiserStepFft)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiserStepFftVariablePorosity)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiserStepEigen)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiserStepEigenVariablePorosity)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
