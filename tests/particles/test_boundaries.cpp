// Walls (seed 000 Eq. 17), periodic sides, outlet, injection and the exact parcel balance;
// porosity (Eqs. 12-13); the particles: section.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "particles/ParticleBoundaries.hpp"
#include "particles/ParticleParams.hpp"
#include "particles/Porosity.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

particles::ParticleParams params(const std::string& yaml) {
  auto cfg = core::Config::fromString(yaml);
  return particles::ParticleParams::fromYaml(cfg.root());
}

core::Boundaries riserSides() {
  auto cfg = core::Config::fromString("bottom: {type: inlet, gas_velocity: 0.46}\n");
  return core::Boundaries::fromYaml(cfg.root());
}

// Eq. (17) on the normal component, tangential kept, overshoot mirrored and scaled by e_w.
TEST(ParticleBoundaries, WallReboundReversesOnlyTheNormalComponent) {
  const auto grid = core::Grid::uniform(4, 4, 1.0, 1.0, 1e-6);
  const auto pp = params("wall_restitution: 0.6\n");
  particles::ParticleBoundaries sides(grid, riserSides(), pp);
  particles::Parcels p;
  p.add({-0.01, 0.5, -2.0, 0.3, 0.1, 1e-6, 1600.0, 100.0});
  p.add({1.02, 0.5, 1.0, -0.4, 0.0, 1e-6, 1600.0, 100.0});
  sides.apply(p);
  EXPECT_NEAR(p.x()[0], 0.006, 1e-15);
  EXPECT_DOUBLE_EQ(p.u()[0], 1.2);
  EXPECT_DOUBLE_EQ(p.v()[0], 0.3);
  EXPECT_DOUBLE_EQ(p.w()[0], 0.1);
  EXPECT_NEAR(p.x()[1], 1.0 - 0.012, 1e-15);
  EXPECT_DOUBLE_EQ(p.u()[1], -0.6);
  EXPECT_DOUBLE_EQ(p.v()[1], -0.4);
}

TEST(ParticleBoundaries, PeriodicSidesWrap) {
  const auto grid = core::Grid::uniform(4, 4, 1.0, 2.0, 1e-6);
  particles::ParticleBoundaries sides(grid, core::Boundaries::periodicBox(), params("{}"));
  particles::Parcels p;
  p.add({-0.25, 2.5, 0.0, 0.0, 0.0, 1e-6, 1600.0, 1.0});
  sides.apply(p);
  EXPECT_NEAR(p.x()[0], 0.75, 1e-15);
  EXPECT_NEAR(p.y()[0], 0.5, 1e-15);
}

core::Boundaries facesOf(const std::string& type) {
  auto cfg = core::Config::fromString("bottom: {type: inlet, gas_velocity: 0.46}\nfront_back: {type: " + type + "}\n");
  return core::Boundaries::fromYaml(cfg.root());
}

// Front and back walls: a sphere touches a face when its centre is d/2 from it, so centres
// rebound at r and depth - r by Eq. (17) (normal component -e_w w, overshoot mirrored and
// scaled), and each rebound is counted; periodic faces wrap z into [0, depth).
TEST(ParticleBoundaries, FaceWallsReboundAtARadiusAndPeriodicFacesWrap) {
  const double d = 1e-6, depth = 7.5e-6, r = 0.5e-6;
  const auto grid = core::Grid::uniform(4, 4, 1.0, 1.0, depth);
  const auto pp = params("wall_restitution: 0.6\n");
  particles::ParticleBoundaries walls(grid, facesOf("wall"), pp);
  EXPECT_FALSE(walls.planar());
  particles::Parcels p;
  p.add({0.5, 0.5, 0.1, 0.2, -2.0, d, 1600.0, 100.0, r - 0.1e-6});
  p.add({0.5, 0.5, 0.1, 0.2, 1.0, d, 1600.0, 100.0, depth - r + 0.2e-6});
  p.add({0.5, 0.5, 0.1, 0.2, 1.0, d, 1600.0, 100.0, 3e-6});
  walls.apply(p);
  EXPECT_NEAR(p.z()[0], r + 0.06e-6, 1e-18);
  EXPECT_DOUBLE_EQ(p.w()[0], 1.2);
  EXPECT_DOUBLE_EQ(p.u()[0], 0.1);  // in-plane components kept (smooth wall)
  EXPECT_NEAR(p.z()[1], depth - r - 0.12e-6, 1e-18);
  EXPECT_DOUBLE_EQ(p.w()[1], -0.6);
  EXPECT_EQ(p.z()[2], 3e-6);
  EXPECT_EQ(walls.faceWallHits(), 2u);
  particles::ParticleBoundaries periodic(grid, facesOf("periodic"), pp);
  particles::Parcels q;
  q.add({0.5, 0.5, 0.0, 0.0, -1.0, d, 1600.0, 100.0, -1e-6});
  q.add({0.5, 0.5, 0.0, 0.0, 1.0, d, 1600.0, 100.0, depth + 2e-6});
  periodic.apply(q);
  EXPECT_NEAR(q.z()[0], depth - 1e-6, 1e-18);
  EXPECT_NEAR(q.z()[1], 2e-6, 1e-18);
  EXPECT_EQ(q.w()[0], -1.0);
  EXPECT_EQ(periodic.faceWallHits(), 0u);
}

// One layer (depth = d, seed 000's monolayer): every parcel placed or injected sits on the
// mid-plane z = d/2 exactly, and the faces leave z and w alone (w is the collisions').
// Deeper slabs draw z uniformly over the centres' range.
TEST(ParticleBoundaries, OneLayerHoldsEveryCentreOnTheMidPlane) {
  const double d = 1e-6;
  const auto pp = params("inlet: {mass_flux: 0.45 kg/m^2/s, velocity: 1 m/s}\n"
                         "initial: {solids_fraction: 0.001, granular_temperature: 1e-4}\n");
  for (const double depth : {d, 7.5 * d}) {
    const auto grid = core::Grid::uniform(4, 10, 0.01, 0.01, depth);
    particles::ParticleBoundaries sides(grid, facesOf("wall"), pp);
    EXPECT_EQ(sides.planar(), depth == d);
    EXPECT_EQ(particles::oneLayer(grid, d), depth == d);
    particles::Parcels p;
    sides.placeInitial(p, 3);
    for (int k = 0; k < 50; ++k) sides.inject(p, 1e-4, 3, static_cast<std::uint64_t>(k));
    ASSERT_GT(p.size(), 1000u);
    double z_min = 1.0, z_max = 0.0;
    for (const double z : p.z()) {
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
    if (depth == d) {
      EXPECT_EQ(z_min, 0.5 * d);
      EXPECT_EQ(z_max, 0.5 * d);
      const std::vector<double> w(p.w().begin(), p.w().end());
      sides.apply(p);
      for (std::size_t k = 0; k < p.size(); ++k) {
        ASSERT_EQ(p.z()[k], 0.5 * d);
        ASSERT_EQ(p.w()[k], w[p.id()[k]]);
      }
    } else {
      EXPECT_GE(z_min, 0.5 * d);
      EXPECT_LE(z_max, depth - 0.5 * d);
      EXPECT_LT(z_min, 0.6 * d);  // spread over the whole range
      EXPECT_GT(z_max, depth - 0.6 * d);
    }
  }
}

// The inlet's rate is the mass flux through width x depth: a slab 7.5 times deeper takes
// 7.5 times the parcels per second (the same G_s and concentration).
TEST(ParticleBoundaries, InletRateGrowsWithTheSlabDepth) {
  const auto pp = params("inlet: {mass_flux: 0.45 kg/m^2/s, velocity: 1 m/s}\n");
  const particles::ParticleBoundaries thin(core::Grid::uniform(4, 10, 0.05, 0.01, 1e-6), riserSides(), pp);
  const particles::ParticleBoundaries deep(core::Grid::uniform(4, 10, 0.05, 0.01, 7.5e-6), riserSides(), pp);
  EXPECT_NEAR(deep.parcelRate() / thin.parcelRate(), 7.5, 1e-12);
}

// The initial state: eps_s V / (V_p W) parcels (rounded), uniform in the domain, each of W
// real particles: 0.01 x (0.2 x 0.4 x 1e-6 m^3) / (pi/6 (100 um)^3 x 10) = 152.8 -> 153.
TEST(ParticleBoundaries, InitialStatePlacesTheSolidsFraction) {
  const auto grid = core::Grid::uniform(4, 8, 0.2, 0.4, 1e-6);
  const auto pp = params("diameter: 100 um\nreal_per_parcel: 10\ninitial: {solids_fraction: 0.01}\n");
  EXPECT_NEAR(pp.initialParcels(grid.volume()), 0.01 * 0.2 * 0.4 * 1e-6 / (core::PI / 6.0 * 1e-12 * 10.0),
              1e-9);
  particles::ParticleBoundaries sides(grid, riserSides(), pp);
  particles::Parcels p;
  sides.placeInitial(p, 7);
  ASSERT_EQ(p.size(), 153u);
  EXPECT_EQ(sides.balance().initial, 153u);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GE(p.x()[k], 0.0);
    EXPECT_LT(p.x()[k], 0.2);
    EXPECT_LT(p.y()[k], 0.4);
    EXPECT_EQ(p.weight()[k], 10.0);
  }
}

// Injection rate from the mass flux: G_s width depth / (m W) parcels per second, Poisson
// rounding per step; every parcel accounted for: initial + injected = resident + exited.
TEST(ParticleBoundaries, InjectionRateAndExactBalance) {
  const auto grid = core::Grid::uniform(4, 10, 0.05, 0.01, 1e-6);
  const auto pp = params("inlet: {mass_flux: 0.45 kg/m^2/s, velocity: 1 m/s}\n");
  particles::ParticleBoundaries sides(grid, riserSides(), pp);
  const double area = 0.05 * 1e-6, rate = 0.45 * area / (pp.mass() * 100.0);
  EXPECT_NEAR(sides.parcelRate(), rate, 1e-9 * rate);
  EXPECT_NEAR(pp.inlet.realRate(area, pp.mass()) * pp.mass() / area, 0.45, 1e-12);
  particles::Parcels p;
  const double dt = 1e-5;
  const int steps = 4000;
  for (int k = 0; k < steps; ++k) {
    // Free flight: v = 1 m/s up, a few parcels pushed downwards out through the inlet plane.
    for (std::size_t i = 0; i < p.size(); ++i) p.y()[i] += (i % 17 == 0 ? -1.0 : 1.0) * dt * p.v()[i];
    sides.apply(p);
    sides.inject(p, dt, 5, static_cast<std::uint64_t>(k));
    ASSERT_EQ(sides.balance().expectedResident(), p.size()) << "step " << k;
  }
  const auto& b = sides.balance();
  const double expected = rate * dt * steps;  // ~ 1.3e4 parcels
  EXPECT_NEAR(static_cast<double>(b.injected), expected, 4.0 * std::sqrt(expected));
  EXPECT_GT(b.exited_top, 0u);
  EXPECT_GT(b.exited_bottom, 0u);
  EXPECT_NEAR(b.mass_in, static_cast<double>(b.injected) * 100.0 * pp.mass(), 1e-9 * b.mass_in);
}

TEST(ParticleParams, NumberFluxIsConvertedAndBothFluxesAreAnError) {
  const auto pp = params("inlet: {number_flux: 1e6 1/s, velocity: 0.5 m/s}\n");
  EXPECT_FALSE(pp.inlet.by_mass);
  EXPECT_NEAR(pp.inlet.massFlux(0.05e-6, pp.mass()), 1e6 * pp.mass() / 0.05e-6, 1e-9);
  auto both = core::Config::fromString("inlet: {number_flux: 1e6, mass_flux: 0.2, velocity: 1}\n");
  EXPECT_THROW(particles::ParticleParams::fromYaml(both.root()), core::ConfigError);
  const auto def = params("{}");
  EXPECT_DOUBLE_EQ(def.diameter, 1e-6);
  EXPECT_DOUBLE_EQ(def.real_per_parcel, 100.0);
  EXPECT_DOUBLE_EQ(def.time_step, 1e-7);
}

// In a slab of any depth the solids fraction is the real solid volume over dx dy depth; with
// depth = d it equals Eq. (13) applied to Eq. (12)'s areal fraction.
TEST(Porosity, UsesTheSlabVolume) {
  const double d = 1e-6;
  const auto grid = core::Grid::uniform(3, 3, 3e-4, 3e-4, 7.5 * d);
  particles::Parcels p;
  for (int k = 0; k < 7; ++k) p.add({1.5e-4, 1.5e-4, 0.0, 0.0, 0.0, d, 1600.0, 100.0, 3e-6});
  std::vector<double> eps(grid.cells());
  particles::computePorosity(p, grid, eps);
  EXPECT_NEAR(1.0 - eps[grid.index(1, 1)], 700.0 * core::PI * d * d * d / 6.0 / (1e-4 * 1e-4 * 7.5 * d), 1e-14);
}

// With depth = d the volume fraction equals Eq. (13) applied to Eq. (12)'s areal fraction.
TEST(Porosity, EqualsPseudo3DConversionOfTheArealFraction) {
  const double d = 1e-6;
  const auto grid = core::Grid::uniform(3, 3, 3e-4, 3e-4, d);
  particles::Parcels p;
  for (int k = 0; k < 7; ++k) p.add({1.5e-4, 1.5e-4, 0.0, 0.0, 0.0, d, 1600.0, 100.0});
  std::vector<double> eps(grid.cells());
  particles::computePorosity(p, grid, eps);
  const double expected = particles::porosityPseudo3D(particles::porosity2D(700.0, d, grid.cellArea()));
  EXPECT_NEAR(eps[grid.index(1, 1)], expected, 1e-14);
  EXPECT_NEAR(1.0 - eps[grid.index(1, 1)], 700.0 * core::PI * d * d * d / 6.0 / grid.cellVolume(), 1e-14);
  EXPECT_DOUBLE_EQ(eps[0], 1.0);
}

// The threaded porosity (each thread sums its own cell range) equals the serial sum over
// parcels in storage order bit for bit, whatever the thread count, also for parcels out of
// cell order, of mixed sizes, and outside the grid (clamped to the edge cells).
TEST(Porosity, BitIdenticalToTheSerialSumForAnyThreadCount) {
  const auto grid = core::Grid::uniform(7, 11, 7e-3, 1.1e-2, 1e-6);
  particles::Parcels p;
  std::uint64_t state = 12345;
  const auto next = [&] {  // a small LCG: positions in [-0.1, 1.1) of the domain, any order
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 5000; ++k) {
    const double x = (1.2 * next() - 0.1) * grid.width, y = (1.2 * next() - 0.1) * grid.height;
    p.add({x, y, 0.0, 0.0, 0.0, 1e-6 * (0.5 + next()), 1600.0, 100.0 * (1.0 + next())});
  }
  std::vector<double> serial(grid.cells(), 0.0);  // the loop computePorosity replaced
  for (std::size_t k = 0; k < p.size(); ++k)
    serial[grid.index(grid.column(p.x()[k]), grid.row(p.y()[k]))] += core::sphereVolume(p.diameter()[k], p.weight()[k]);
  for (double& e : serial) e = std::max(0.3, 1.0 - e * (1.0 / grid.cellVolume()));
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    std::vector<double> eps(grid.cells(), -1.0);
    particles::computePorosity(p, grid, eps);
    for (std::size_t c = 0; c < eps.size(); ++c) ASSERT_EQ(eps[c], serial[c]) << "cell " << c << ", " << threads << " threads";
  }
  omp_set_num_threads(threads_before);
}

}  // namespace
