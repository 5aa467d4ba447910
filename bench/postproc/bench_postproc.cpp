// Throughput of the post-processing kernels on the seed 000 base-case grid (40 x 150).

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/Random.hpp"
#include "postproc/Agglomerates.hpp"
#include "postproc/Clusters.hpp"
#include "postproc/Spectra.hpp"

namespace {
using namespace riser;

const core::Grid GRID = core::Grid::uniform(40, 150, 0.05, 1.0, 1e-6);

std::vector<double> frameOf(std::uint64_t k) {
  core::RandomStream rng(1, core::Stream::Test, k, 0);
  std::vector<double> eps(GRID.cells());
  for (double& e : eps) e = 1e-3 * std::exp(rng.normal());
  return eps;
}

// One frame of the agglomerate detector's second pass over every cell.
void crossingPass(benchmark::State& state) {
  std::vector<postproc::CrossingDetector> d(GRID.cells(), postproc::CrossingDetector(2e-3, false));
  const std::vector<double> a = frameOf(1), b = frameOf(2);
  double t = 0.0;
  for (auto _ : state) {
    const std::vector<double>& eps = (static_cast<long>(t) % 2) ? a : b;
    for (std::size_t c = 0; c < eps.size(); ++c) d[c].add(t, eps[c]);
    t += 1.0;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(GRID.cells()));
}
BENCHMARK(crossingPass);

// Labelling clusters on one frame (lognormal field, threshold at the 90th percentile).
void clusterFrame(benchmark::State& state) {
  postproc::ClusterFinder finder(GRID, 1600.0);
  const std::vector<double> eps = frameOf(3);
  postproc::ClusterCriterion k;
  k.threshold = 1e-3 * std::exp(1.2816);
  std::size_t found = 0;
  for (auto _ : state) {
    found = finder.find(eps, k).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["clusters"] = static_cast<double>(found);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(GRID.cells()));
}
BENCHMARK(clusterFrame);

// Welch PSD of one 6000-sample probe signal (seed 000: 6 s at 1 ms), segment 512.
void welchSignal(benchmark::State& state) {
  postproc::WelchEstimator welch(512, 0.5);
  core::RandomStream rng(2, core::Stream::Test, 0, 0);
  std::vector<double> x(6000);
  for (double& v : x) v = rng.normal();
  for (auto _ : state) benchmark::DoNotOptimize(welch.estimate(x, 1e-3).psd.data());
  state.SetItemsProcessed(state.iterations() * 6000);
}
BENCHMARK(welchSignal);

}  // namespace

BENCHMARK_MAIN();
