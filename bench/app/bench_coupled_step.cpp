// The coupled step of `riser run` (issue #23): what one gas step of the base case costs end to
// end, measured through the same app::Simulation::runStep() that Simulation::run() loops over
// (particle sub-steps with collisions, bonds and walls; porosity and drag handed to the gas;
// the gas step with the porosity changing every step; the samples of run.h5 at the case's
// intervals, flushed as the run flushes them; the runaway check).
//
// The state is built here, as the user's run builds it: inputs/base_case.yaml started filled
//   --set particles.initial.solids_fraction=3.3e-4 --set 'particles.initial.velocity=[0, 0.46]'
//   --set gas.initial.from_inlet=true                       (3.2e5 parcels)
// then RISER_BENCH_WARMUP gas steps (default 100) are run untimed, and each benchmark
// iteration is one gas step. With RISER_BENCH_RESTART=RUN_DIR the state is instead that run's
// checkpoint (RUN_DIR/config.yaml and RUN_DIR/checkpoint.h5: a developed case with bonds).
//
//   bench_coupled_step                       # 1 and 2 threads, 400 steps each
//   bench_coupled_step --benchmark_repetitions=3
//
// Counters, in ms per gas step: the run.log parts (particles, coupling, gas, output) and the
// particle stages (sort, collide, bonds, cohesion, push, walls, inject), so that the figure
// can be held against run.log's "wall time by part" of the same riser run divided by its
// step count. The base case's parcel snapshots (every 1000 steps) and checkpoints (every
// 5000) do not fall in a 400-step window: one checkpoint is timed after the loop and its
// share per step reported as checkpoint_per_step. cpu_all and cpu_main: CPU ms per step of
// the process and of the main thread (figures that a loaded machine does not inflate).

#include <benchmark/benchmark.h>
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/Case.hpp"
#include "app/Simulation.hpp"
#include "core/RunOutput.hpp"

namespace {
namespace fs = std::filesystem;
using riser::app::Case;
using riser::app::Simulation;

long envLong(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v ? std::atol(v) : fallback;
}

/// A case, its simulation and its output directory, in that order of construction
/// (Simulation keeps a reference to the case).
struct CoupledRun {
  std::unique_ptr<Case> c;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<riser::core::RunOutput> out;
  fs::path dir;
  std::string checkpoint;
};

double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

CoupledRun build(long measured_steps) {
  CoupledRun r;
  r.dir = fs::temp_directory_path() / ("riser_bench_coupled_" + std::to_string(::getpid()));
  fs::remove_all(r.dir);
  riser::core::prepareOutputDirectory(r.dir);
  r.checkpoint = (r.dir / "checkpoint.h5").string();
  const char* restart = std::getenv("RISER_BENCH_RESTART");
  const long warmup = restart ? 0 : envLong("RISER_BENCH_WARMUP", 100);
  if (restart) {
    r.c = std::make_unique<Case>(Case::load((fs::path(restart) / "config.yaml").string(), {}));
  } else {
    r.c = std::make_unique<Case>(Case::load(std::string(RISER_SOURCE_DIR) + "/inputs/base_case.yaml",
                                            {"particles.initial.solids_fraction=3.3e-4",
                                             "particles.initial.velocity=[0, 0.46]", "gas.initial.from_inlet=true"}));
  }
  r.sim = std::make_unique<Simulation>(*r.c);
  if (restart) r.sim->loadCheckpoint((fs::path(restart) / "checkpoint.h5").string());
  // The schedule's end (parcel snapshots are planned up to it) is where the benchmark stops.
  r.c->run.end_time = r.sim->time() + static_cast<double>(warmup + measured_steps + 1) * r.c->gas.time_step;
  r.out = std::make_unique<riser::core::RunOutput>(r.dir, r.c->grid, true);
  r.sim->beginRun(*r.out, r.checkpoint);
  for (long k = 0; k < warmup; ++k) r.sim->runStep(*r.out);
  return r;
}

void coupledStep(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const long steps = static_cast<long>(state.max_iterations);
  CoupledRun r = build(steps);
  const riser::app::WallTimes parts0 = r.sim->wallTimes();
  std::map<std::string, double> stages0;
  for (const auto& [name, s] : r.sim->particles().stageTimes()) stages0[name] = s;
  const double parcels0 = static_cast<double>(r.sim->parcels().size());
  const double process0 = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID), main0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  for (auto _ : state) r.sim->runStep(*r.out);
  const double process_cpu = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - process0,
               main_cpu = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - main0;
  const double n = static_cast<double>(state.iterations());
  const riser::app::WallTimes& parts = r.sim->wallTimes();
  const auto perStep = [&](double seconds) { return benchmark::Counter(1e3 * seconds / n); };
  state.counters["particles"] = perStep(parts.particles - parts0.particles);
  state.counters["coupling"] = perStep(parts.coupling - parts0.coupling);
  state.counters["gas"] = perStep(parts.gas - parts0.gas);
  state.counters["output"] = perStep(parts.output - parts0.output);
  for (const auto& [name, s] : r.sim->particles().stageTimes()) state.counters["p_" + name] = perStep(s - stages0[name]);
  // On a loaded machine wall time per step says little; CPU time does: the process's is the
  // work of all threads, the main thread's is the step's critical path when every other thread
  // is awake when needed (it runs every serial part and its share of every parallel one).
  state.counters["cpu_all"] = perStep(process_cpu);
  state.counters["cpu_main"] = perStep(main_cpu);
  state.counters["parcels"] = 0.5 * (parcels0 + static_cast<double>(r.sim->parcels().size()));
  // Parcel-steps per second of wall time, one particle sub-step per gas step in the base case.
  state.counters["parcel_steps_per_s"] =
      benchmark::Counter(state.counters["parcels"] * n, benchmark::Counter::kIsRate);
  const auto t0 = std::chrono::steady_clock::now();
  r.sim->saveCheckpoint(r.checkpoint, r.out->written());
  const double checkpoint_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double checkpoint_every = r.c->run.checkpoint_interval / r.c->gas.time_step;
  state.counters["checkpoint_per_step"] = checkpoint_every > 0 ? 1e3 * checkpoint_s / checkpoint_every : 0.0;
  r.out.reset();
  fs::remove_all(r.dir);
}

// 1 thread then 2, so that the ratio of the two is measured in one run of the program.
BENCHMARK(coupledStep)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(400)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
