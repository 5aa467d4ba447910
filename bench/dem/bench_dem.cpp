// BM_DemCoolingCube: the 3D cube of issue #19 (46^3 = 97336 spheres, volume fraction 0.05).
// DEM particle-steps per second in the homogeneous cooling box (e = 0.9, areal solids
// fraction 0.05, linear spring-dashpot with t_c = t_free/100, 30 steps per contact), the
// set-up of tests/dem/test_cooling.cpp, at 1e4 and 1e5 particles, on 1 and 2 OpenMP threads
// (second argument).

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "core/RandomStreams.hpp"
#include "dem/DemStep.hpp"
#include "dem/LinearSpringDashpot.hpp"

using namespace riser;

namespace {

constexpr double D = 1.0e-3, RHO = 2500.0, THETA0 = 1.0e-2, PHI = 0.05;

std::unique_ptr<dem::DemStep> coolingBox(int n_side) {
  const double n_area = PHI / (core::PI * D * D / 4.0);
  const double side = std::sqrt(n_side * n_side / n_area);
  const double g0 = (1.0 - 7.0 * PHI / 16.0) / ((1.0 - PHI) * (1.0 - PHI));
  const double nu = 2.0 * D * n_area * g0 * std::sqrt(core::PI * THETA0);
  const double t_c = 0.01 / nu, m_eff = 0.5 * RHO * core::PI * D * D * D / 6.0;
  dem::LinearSpringDashpotParams p;
  p.restitution = 0.9;
  p.friction = 0.15;  // with friction and rotation: the full contact path
  const double zeta = dem::dampingRatio(p.restitution);
  p.normal_stiffness = m_eff * core::PI * core::PI / (t_c * t_c) / (1.0 - zeta * zeta);
  dem::DemStepSetup s;
  s.grid = core::Grid::uniform(8, 8, side, side, D);
  s.sides = core::Boundaries::periodicBox();
  s.dem.steps_per_contact = 30.0;
  s.contact = std::make_unique<dem::LinearSpringDashpot>(p);
  s.reference_diameter = D;
  s.reference_density = RHO;
  auto box = std::make_unique<dem::DemStep>(std::move(s));
  const double pitch = side / n_side, jitter = 0.45 * (pitch - D);
  for (int k = 0; k < n_side * n_side; ++k) {
    core::RandomStream rng(1, core::Stream::DemInitial, 0, static_cast<std::uint64_t>(k));
    const double x = (k % n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double y = (k / n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    box->add({{.x = x, .y = y, .u = std::sqrt(THETA0) * rng.normal(), .v = std::sqrt(THETA0) * rng.normal(),
               .diameter = D, .density = RHO}});
  }
  // Equilibrate the contact list (~0.3 collision times) before timing.
  for (int k = 0; k < 1000; ++k) box->step(box->timeStep());
  return box;
}

// The 3D cube of issue #19: n_side^3 spheres at volume fraction PHI (periodic in x, y, z),
// t_c = t_free/100 with the 3D Enskog frequency, the same contact law as above.
std::unique_ptr<dem::DemStep> coolingCube(int n_side) {
  const double v_p = core::PI * D * D * D / 6.0, n_vol = PHI / v_p;
  const double side = std::cbrt(static_cast<double>(n_side) * n_side * n_side / n_vol);
  const double g0 = (1.0 - 0.5 * PHI) / ((1.0 - PHI) * (1.0 - PHI) * (1.0 - PHI));  // Carnahan-Starling
  const double nu = 4.0 * D * D * n_vol * g0 * std::sqrt(core::PI * THETA0);
  const double t_c = 0.01 / nu, m_eff = 0.5 * RHO * v_p;
  dem::LinearSpringDashpotParams p;
  p.restitution = 0.9;
  p.friction = 0.15;
  const double zeta = dem::dampingRatio(p.restitution);
  p.normal_stiffness = m_eff * core::PI * core::PI / (t_c * t_c) / (1.0 - zeta * zeta);
  dem::DemStepSetup s;
  s.grid = core::Grid::uniform(8, 8, side, side, side);
  s.sides = core::Boundaries::periodicBox();
  s.dem.steps_per_contact = 30.0;
  s.contact = std::make_unique<dem::LinearSpringDashpot>(p);
  s.reference_diameter = D;
  s.reference_density = RHO;
  auto box = std::make_unique<dem::DemStep>(std::move(s));
  const double pitch = side / n_side, jitter = 0.45 * (pitch - D);
  for (long k = 0; k < static_cast<long>(n_side) * n_side * n_side; ++k) {
    core::RandomStream rng(1, core::Stream::DemInitial, 0, static_cast<std::uint64_t>(k));
    const double x = (k % n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double y = ((k / n_side) % n_side + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double z = (k / (n_side * n_side) + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double a = std::sqrt(THETA0);
    box->add({{.x = x, .y = y, .u = a * rng.normal(), .v = a * rng.normal(), .w = a * rng.normal(), .diameter = D,
               .density = RHO, .z = z}});
  }
  for (int k = 0; k < 1000; ++k) box->step(box->timeStep());  // contacts form (~0.3 collision times)
  return box;
}

void BM_DemCoolingCube(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto box = coolingCube(static_cast<int>(state.range(0)));
  const double n = static_cast<double>(box->parcels().size());
  const std::uint64_t builds = box->neighbours().builds();
  long steps = 0;
  for (auto _ : state) {
    box->step(box->timeStep());
    ++steps;
  }
  state.counters["particle_steps_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = static_cast<double>(box->touchingContacts());
  state.counters["steps_per_list_build"] =
      static_cast<double>(steps) / static_cast<double>(std::max<std::uint64_t>(box->neighbours().builds() - builds, 1));
}

void BM_DemCoolingBox(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto box = coolingBox(static_cast<int>(state.range(0)));
  const double n = static_cast<double>(box->parcels().size());
  for (auto _ : state) box->step(box->timeStep());
  state.counters["particle_steps_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = static_cast<double>(box->touchingContacts());
}

}  // namespace

BENCHMARK(BM_DemCoolingBox)->ArgsProduct({{100, 317}, {1, 2}})->ArgNames({"side", "threads"})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DemCoolingCube)->ArgsProduct({{46}, {1, 2}})->ArgNames({"side", "threads"})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
