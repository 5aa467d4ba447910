// Particle-step throughput at the seed 000 base-case density (40 x 150 cells, ~50 parcels
// per cell, 1 um, di_felice drag, NTC in 2 x 2 sub-cells, walls + periodic top/bottom so the
// population stays fixed; in quiescent gas, and as ntc_flowing with the gas rising at 1 m/s
// so that the sort has parcels to move), and collisions resolved per second in a cooling box
// (1e5 parcels, eps_s = 0.05, e = 0.9); ntc_slab3d and ntc_flowing_slab3d put the base case's
// parcels in a slab 7.5 d deep with sub-cells through it (issue #19). Threads: set OMP_NUM_THREADS; threadScaling measures
// the 2-thread speed-up itself, alternating 1 and 2 threads within one run.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agglomeration/InelasticRebound.hpp"
#include "core/Config.hpp"
#include "core/Random.hpp"
#include "dsmc/CollisionSchemes.hpp"
#include "dsmc/DsmcStep.hpp"
#include "dsmc/PeriodicBox.hpp"
#include "particles/drag/DragLaws.hpp"
#include "gas/GasField.hpp"

namespace {

using namespace riser;

struct BaseCase {
  core::Grid grid;
  agglomeration::InelasticRebound rule{0.6};
  std::unique_ptr<gas::QuiescentGas> gas;
  std::unique_ptr<dsmc::DsmcStep> phase;

  std::vector<double> gas_v;  ///< uniform upward gas velocity on the y-faces (riser-like)
  gas::GasFieldView view;

  /// gas_speed: uniform upward gas velocity, m/s; the parcels start at it. rows: cell rows
  /// of the 40-cell-wide, 5 cm x (rows / 150) m riser (150: the base case). layers > 0: a
  /// slab 7.5 d deep between front and back walls with that many sub-cells through it (the
  /// same parcels per cell, spread over z), instead of the one-layer slab.
  explicit BaseCase(const std::string& scheme, double gas_speed = 0.0, int rows = 150, int layers = 0)
      : grid(core::Grid::uniform(40, rows, 0.05, rows / 150.0, layers > 0 ? 7.5e-6 : 1e-6)) {
    const std::string subcells = layers > 0 ? ", subcells: [2, 2, " + std::to_string(layers) + "]" : "";
    auto cfg = core::Config::fromString("particles: {drag: {model: di_felice}}\ncollision: {scheme: " + scheme +
                                        subcells + "}\n");
    core::Boundaries sides = core::Boundaries::periodicBox();
    sides.left.kind = sides.right.kind = core::BoundaryKind::Wall;
    if (layers > 0) sides.front_back.kind = core::BoundaryKind::Wall;
    auto setup = dsmc::DsmcStepSetup::fromYaml(cfg.root(), grid, sides, rule, 1);
    gas = std::make_unique<gas::QuiescentGas>(grid, 1.2, 1.5e-5, false, true);
    phase = std::make_unique<dsmc::DsmcStep>(std::move(setup));
    core::RandomStream rng(1, core::Stream::Test, 0, 0);
    const std::size_t n = 50 * grid.cells();
    phase->parcels().reserve(n);
    // Granular temperature 1e-4 m^2/s^2 (cm/s fluctuations, as in seed 000 Fig. 9).
    for (std::size_t k = 0; k < n; ++k) {
      phase->parcels().add({rng.uniform(0.0, grid.width), rng.uniform(0.0, grid.height), 0.01 * rng.normal(),
                            gas_speed + 0.01 * rng.normal(), 0.01 * rng.normal(), 1e-6, 1600.0, 100.0,
                            0.5 * grid.depth});
      if (layers > 0) phase->parcels().z()[k] = rng.uniform(0.5e-6, grid.depth - 0.5e-6);
    }
    // The parcels' own porosity (eps_g ~ 0.9997), as a coupled run has: the drag law then
    // pays its voidage power eps^(2 - delta) as it does in the riser.
    std::vector<double> eps(grid.cells());
    phase->porosity(eps);
    gas->setPorosity(eps);
    view = gas->view();
    gas_v.assign(static_cast<std::size_t>(grid.nx) * (grid.ny + 1), gas_speed);
    view.v = gas_v;
  }
};

void particleStep(benchmark::State& state, const std::string& scheme, double gas_speed, int layers = 0) {
  BaseCase base(scheme, gas_speed, 150, layers);
  const auto& view = base.view;
  for (int k = 0; k < 5; ++k) base.phase->step(view, 1e-7);  // warm-up: buffers reach size
  base.phase->resetStageTimes();
  for (auto _ : state) base.phase->step(view, 1e-7);
  // Wall time of each stage per step, ms (DsmcStep::StageTimes): where a change's cost goes.
  for (const auto& [name, seconds] : base.phase->stageTimes().named())
    state.counters[std::string(name) + "_ms"] = 1e3 * seconds / static_cast<double>(state.iterations());
  state.counters["parcel_steps_per_s"] = benchmark::Counter(
      static_cast<double>(base.phase->parcels().size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["threads"] = omp_get_max_threads();
}
BENCHMARK_CAPTURE(particleStep, ntc, std::string("ntc"), 0.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(particleStep, probability, std::string("probability"), 0.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Gas rising at 1 m/s carrying the parcels (riser-like): ~0.1 um per step, so some parcels
// change sub-cell every step and the sort must permute (no identity shortcut).
BENCHMARK_CAPTURE(particleStep, ntc_flowing, std::string("ntc"), 1.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Issue #19: the same parcels in a slab 7.5 d deep with front and back walls, z moving, and
// sub-cells [2, 2, 3] through the depth (3D cells).
BENCHMARK_CAPTURE(particleStep, ntc_slab3d, std::string("ntc"), 0.0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
// The same slab with one and two layers of sub-cells (12.5 and 6 parcels per sub-cell).
BENCHMARK_CAPTURE(particleStep, ntc_slab3d_1layer, std::string("ntc"), 0.0, 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(particleStep, ntc_slab3d_2layers, std::string("ntc"), 0.0, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(particleStep, ntc_flowing_slab3d, std::string("ntc"), 1.0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// 2-thread speed-up measured in one run: each iteration times a block of steps on 1 thread
// and the same number on 2, so that both see the same host load (this machine's neighbours
// come and go within seconds). Reported: the median over iterations of the ratio, for the
// whole step and for each stage (DsmcStep::StageTimes).
void threadScaling(benchmark::State& state) {
  BaseCase base("ntc", static_cast<double>(state.range(1)), static_cast<int>(state.range(0)));
  const auto& view = base.view;
  const int max_threads = omp_get_max_threads();
  // Steps per block: ~0.1 s of work on 1 thread, so that waking the idle thread is amortised.
  const int BLOCK = state.range(0) >= 100 ? 20 : 200;
  using Times = dsmc::DsmcStep::StageTimes;
  const auto block = [&](int threads) {
    omp_set_num_threads(threads);
    base.phase->resetStageTimes();
    for (int k = 0; k < BLOCK; ++k) base.phase->step(view, 1e-7);
    return base.phase->stageTimes();
  };
  block(1), block(2);  // warm-up: buffers reach size for both thread counts
  std::vector<Times> one, two;
  for (auto _ : state) {
    one.push_back(block(1));
    two.push_back(block(2));
  }
  omp_set_num_threads(max_threads);
  // Median over the iterations of time(1 thread) / time(2 threads) of a stage, or of the step.
  const auto median_ratio = [&](auto seconds) {
    std::vector<double> r;
    for (std::size_t i = 0; i < one.size(); ++i)
      r.push_back(std::invoke(seconds, one[i]) / std::invoke(seconds, two[i]));
    std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
    return r[r.size() / 2];
  };
  state.counters["speedup"] = median_ratio([](const Times& t) { return t.total(); });
  state.counters["sort"] = median_ratio(&Times::sort);
  state.counters["collide"] = median_ratio(&Times::collide);
  state.counters["push"] = median_ratio(&Times::push);
  state.counters["walls"] = median_ratio(&Times::walls);
  double t1 = 0.0;
  for (const auto& t : one) t1 += t.total();
  state.counters["ms_1thread"] = 1e3 * t1 / static_cast<double>(one.size() * BLOCK);
}
// Args: cell rows, gas speed in m/s. 150 rows is the base case (36 MB of parcel arrays,
// streamed from memory in each stage); 15 fits in cache and shows the scaling without the
// memory system's share; 1 m/s makes the sort move parcels every step.
BENCHMARK(threadScaling)
    ->Args({150, 0})
    ->Args({150, 1})
    ->Args({15, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void sortOnly(benchmark::State& state) {
  BaseCase base("ntc");
  const auto binning = base.phase->collisions().binning();
  for (auto _ : state) {
    base.phase->parcels().sortByBin(binning);
  }
  state.counters["parcels_per_s"] = benchmark::Counter(
      static_cast<double>(base.phase->parcels().size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(sortOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The cooling box of the issue: 1e5 parcels, solids fraction 0.05, e = 0.9.
core::Config coolingBoxConfig() {
  return core::Config::fromString(
      "particles: {restitution: 0.9, drag: {model: none}}\n"
      "collision: {scheme: ntc, subcells: [2, 2]}\n"
      "box: {parcels: 100000, solids_fraction: 0.05, cells: [10, 10], collision_time_fraction: 0.05}\n");
}

void coolingBox(benchmark::State& state) {
  auto cfg = coolingBoxConfig();
  agglomeration::InelasticRebound rule(0.9);
  dsmc::PeriodicBox box(cfg.root(), rule);
  for (auto _ : state) box.step();
  state.counters["collisions_per_s"] = benchmark::Counter(
      static_cast<double>(box.phase().collisions().counters().total_collisions), benchmark::Counter::kIsRate);
}
BENCHMARK(coolingBox)->Unit(benchmark::kMillisecond)->UseRealTime();

// The collision kernel alone on the cooling box (sorted once; velocities keep cooling).
void coolingBoxCollideOnly(benchmark::State& state) {
  auto cfg = coolingBoxConfig();
  agglomeration::InelasticRebound rule(0.9);
  dsmc::PeriodicBox box(cfg.root(), rule);
  auto& phase = box.phase();
  phase.parcels().sortByBin(phase.collisions().binning());
  const double dt = box.nextTimeStep();
  std::uint64_t step = 0;
  for (auto _ : state) phase.collisions().collide(phase.parcels(), dt, 1, step++);
  state.counters["collisions_per_s"] = benchmark::Counter(
      static_cast<double>(phase.collisions().counters().total_collisions), benchmark::Counter::kIsRate);
}
BENCHMARK(coolingBoxCollideOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
