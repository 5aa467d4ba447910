// The fast paths of the particle step against their reference forms: the vectorisable
// exp/log (particles/FastMath.hpp) against the C library, batch drag against the scalar law,
// di_felice against a hand evaluation with std::exp/std::log, the per-cell gas stencil
// against GasSampler, and the sort's shortcut for parcels that are already in bin order.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "particles/FastMath.hpp"
#include "particles/GasSampler.hpp"
#include "particles/Parcels.hpp"
#include "particles/drag/DragLaws.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

// One ulp of a double is 2.2e-16 relative; a Horner polynomial with range reduction is
// within a few ulp (measured maximum 2.2e-16 for exp, 4.2e-16 for log), so 1e-15 (4.5 ulp)
// fails on any wrong coefficient or reduction constant, which costs > 1e-10.
constexpr double FAST_MATH_TOLERANCE = 1e-15;

TEST(FastMath, ExpMatchesTheLibraryToAFewUlp) {
  core::RandomStream rng(11, core::Stream::Test, 0, 0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double x = k % 2 ? rng.uniform(-708.0, 709.0) : rng.uniform(-1.0, 1.0);
    worst = std::max(worst, std::abs(particles::fastExp(x) / std::exp(x) - 1.0));
  }
  EXPECT_LT(worst, FAST_MATH_TOLERANCE);
  EXPECT_EQ(particles::fastExp(0.0), 1.0);  // exact, so eps^x = 1 at eps = 1
  EXPECT_GT(particles::fastExp(-1e4), 0.0);  // clamped, no underflow to a subnormal
  EXPECT_TRUE(std::isfinite(particles::fastExp(1e4)));
}

TEST(FastMath, LogMatchesTheLibraryToAFewUlp) {
  core::RandomStream rng(12, core::Stream::Test, 0, 0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    double x = std::exp(rng.uniform(-700.0, 700.0));
    if (k % 3 == 1) x = 1.0 + rng.uniform(-0.3, 0.3);
    if (k % 3 == 2) x = 1.0 + std::ldexp(rng.uniform(-1.0, 1.0), -(k % 50));  // close to 1
    const double ref = std::log(x);
    if (ref != 0.0) worst = std::max(worst, std::abs((particles::fastLog(x) - ref) / ref));
  }
  EXPECT_LT(worst, FAST_MATH_TOLERANCE);
  EXPECT_EQ(particles::fastLog(1.0), 0.0);
  EXPECT_NEAR(particles::fastLog(std::numeric_limits<double>::min()), std::log(std::numeric_limits<double>::min()),
              1e-12);
}

std::unique_ptr<particles::DragLaw> law(const std::string& name) {
  auto cfg = core::Config::fromString("model: " + name);
  return particles::makeDragLaw(cfg.root());
}

// Contract: for every registered law, one batch call gives exactly coefficient() per parcel
// (the step uses the batch, the tests of each law use coefficient()).
TEST(DragLaws, BatchMatchesScalar) {
  core::RandomStream rng(13, core::Stream::Test, 0, 0);
  for (const auto& name : particles::dragLaws().names()) {
    const auto drag = law(name);
    for (const double eps : {1.0, 0.9997, 0.9, 0.5}) {
      std::vector<double> d(37), slip(37), out(37);
      for (std::size_t k = 0; k < d.size(); ++k) {
        d[k] = 1e-6 * (0.5 + rng.uniform());
        slip[k] = k == 0 ? 0.0 : std::pow(10.0, rng.uniform(-6.0, 1.5));  // Re from 0 to ~10
      }
      particles::DragBatch batch;
      batch.gas_density = 1.2;
      batch.gas_viscosity = 1.5e-5;
      batch.porosity = eps;
      batch.log_porosity = std::log(eps);
      batch.diameter = d;
      batch.slip = slip;
      drag->coefficients(batch, out);
      for (std::size_t k = 0; k < d.size(); ++k) EXPECT_EQ(out[k], drag->coefficient(batch.at(k))) << name << k;
    }
  }
}

// di_felice with the fast exp/log against seed 000 Eqs. (7)-(10) evaluated with std::pow:
// the difference is the few-ulp error of fastExp/fastLog carried through (x ln eps with
// |ln eps| < 1 and Re's log), below 1e-13 relative, far below the law's own uncertainty.
TEST(DiFelice, FastEvaluationMatchesLibraryMath) {
  const auto drag = law("di_felice");
  const double rho = 1.2, mu = 1.5e-5, d = 2e-6;
  for (const double eps : {1.0, 0.9997, 0.95, 0.6, 0.4})
    for (double re_i = -7.0; re_i <= 3.0; re_i += 0.25) {
      const double slip = std::pow(10.0, re_i) * mu / (rho * d * eps);  // superficial Re = 10^re_i
      const double re = eps * rho * d * slip / mu;
      const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2.0);
      const double delta = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2.0) / 2.0);
      const double ref = core::PI / 8.0 * cd * rho * d * d * eps * eps * slip * std::pow(eps, -delta);
      const double got = drag->coefficient(particles::makeDragInput(rho, mu, d, eps, slip));
      EXPECT_NEAR(got / ref, 1.0, 1e-13) << "eps " << eps << " Re " << re;
    }
}

// The per-cell stencil reproduces GasSampler's bilinear samples anywhere in the cell,
// edges included (same weights and formula; only x * (1/dx) - i vs the floor differ, exact).
TEST(GasCellStencil, MatchesTheSamplerInsideEveryCell) {
  const core::Grid grid = core::Grid::uniform(5, 4, 0.5, 0.8, 1e-6);
  std::vector<double> u(static_cast<std::size_t>(grid.nx + 1) * grid.ny), v(static_cast<std::size_t>(grid.nx) * (grid.ny + 1)),
      p(grid.cells()), eps(grid.cells(), 1.0);
  core::RandomStream rng(14, core::Stream::Test, 0, 0);
  for (auto* f : {&u, &v, &p}) for (double& x : *f) x = rng.normal();
  for (const bool periodic : {false, true}) {
    gas::GasFieldView view;
    view.grid = &grid;
    view.u = u;
    view.v = v;
    view.pressure = p;
    view.porosity = eps;
    view.periodic_x = periodic;
    view.periodic_y = !periodic;
    particles::GasSampler sampler;
    sampler.bind(view);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const particles::GasCellStencil st = sampler.stencil(i, j);
        for (int k = 0; k < 60; ++k) {
          // Corners and edges of the cell first, then random interior points.
          const double fx = k < 9 ? 0.5 * (k % 3) : rng.uniform(), fy = k < 9 ? 0.5 * (k / 3) : rng.uniform();
          const double x = (i + fx) * grid.dx, y = (j + fy) * grid.dy;
          double ux, uy, gx, gy;
          st.sample(x, y, ux, uy, gx, gy);
          const Eigen::Vector2d vel = sampler.velocityAt(x, y), grad = sampler.pressureGradientAt(x, y);
          EXPECT_NEAR(ux, vel.x(), 1e-13);  // values O(1): round-off of a few ulp
          EXPECT_NEAR(uy, vel.y(), 1e-13);
          EXPECT_NEAR(gx, grad.x(), 1e-11);  // differences of O(1) over dx = 0.1: O(10)
          EXPECT_NEAR(gy, grad.y(), 1e-11);
        }
      }
  }
}

// Sorting parcels that are already in bin order moves nothing (the identity shortcut), and
// after a few parcels change bins the full sort gives the order a fresh sort gives.
TEST(Parcels, ResortIsTheIdentityUntilParcelsChangeBins) {
  const auto grid = core::Grid::uniform(6, 8, 0.6, 0.8, 1e-6);
  const particles::Binning bins{&grid, 2, 2};
  particles::Parcels p;
  core::RandomStream rng(15, core::Stream::Test, 0, 0);
  for (int k = 0; k < 4000; ++k)
    p.add({rng.uniform(0.0, grid.width), rng.uniform(0.0, grid.height), rng.normal(), 0.0, 0.0, 1e-6, 1600.0, 1.0});
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    p.sortByBin(bins);
    const std::vector<std::uint64_t> ids(p.id().begin(), p.id().end());
    const std::vector<double> x(p.x().begin(), p.x().end());
    p.sortByBin(bins);
    EXPECT_TRUE(std::equal(ids.begin(), ids.end(), p.id().begin()));
    EXPECT_TRUE(std::equal(x.begin(), x.end(), p.x().begin()));
    // Move every 97th parcel to the far corner: the sort must now permute.
    for (std::size_t k = 0; k < p.size(); k += 97) p.x()[k] = p.y()[k] = 0.0;
    // Reference: std::stable_sort of the current order by bin.
    std::vector<std::size_t> order(p.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return bins.binOf(p.x()[a], p.y()[a], p.z()[a]) < bins.binOf(p.x()[b], p.y()[b], p.z()[b]);
    });
    std::vector<std::uint64_t> expected(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) expected[k] = p.id()[order[k]];
    p.sortByBin(bins);
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), p.id().begin())) << threads << " threads";
  }
  omp_set_num_threads(1);
}

}  // namespace
