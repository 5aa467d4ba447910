// Simple shear of the DSMC box (issue #19): Lees-Edwards geometry, momentum across the shear
// boundary, the kinetic theory of uniform shear flow, the steady temperature, the mean profile,
// and that shear_rate = 0 is today's box bit for bit. Tolerances are stated per test.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "agglomeration/InelasticRebound.hpp"
#include "core/Config.hpp"
#include "core/Hdf5.hpp"
#include "dsmc/PeriodicBox.hpp"
#include "dsmc/ShearTheory.hpp"
#include "dsmc/Verification.hpp"
#include "particles/LeesEdwards.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

/// FNV-1a over the bytes of the parcels' positions and velocities.
std::uint64_t digest(const particles::Parcels& p) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto a : {p.x(), p.y(), p.z(), p.u(), p.v(), p.w()}) {
    for (const double d : a) {
      std::uint64_t b = 0;
      std::memcpy(&b, &d, 8);
      for (int i = 0; i < 8; ++i) {
        h ^= (b >> (8 * i)) & 0xff;
        h *= 1099511628211ULL;
      }
    }
  }
  return h;
}

// A small sheared cube: 4000 parcels, phi = 0.05, e = 0.8, theta ~ 1e-4 m^2/s^2.
const char* SHEARED_CUBE =
    "particles: {restitution: 0.8, real_per_parcel: 1, drag: {model: none}}\n"
    "collision: {scheme: ntc, subcells: [1, 1, 3], enskog: true}\n"
    "box: {shape: cube, parcels: 4000, solids_fraction: 0.05, cells: [3, 3], collision_time_fraction: 0.05,\n"
    "      shear_rate: 3000 1/s}\n"
    "run: {seed: 5}\n";

// --- geometry ---------------------------------------------------------------------------

// A crossing maps a parcel onto the image that enters through the other face: y -/+ L_y,
// x -/+ delta mod L_x, u -/+ gamma L_y; the peculiar velocity u - gamma (y - L_y/2) is the same
// before and after (to round-off of the 1e1 m/s-scale terms).
TEST(LeesEdwards, CrossingKeepsThePeculiarVelocityAndShiftsTheImage) {
  particles::LeesEdwards le(2.0, 3.0, 4.0);  // gamma L_y = 8 m/s
  le.advance(0.2);                           // delta = 1.6 m
  EXPECT_DOUBLE_EQ(le.offset(), 1.6);
  std::vector<double> x{0.5, 2.9, 1.0}, y{4.1, -0.3, 2.0}, u{1.0, -2.0, 0.5};
  const std::vector<double> c_before{u[0] - le.meanVelocity(y[0]), u[1] - le.meanVelocity(y[1]),
                                     u[2] - le.meanVelocity(y[2])};
  const auto crossed = le.wrap(x, y, u);
  EXPECT_EQ(crossed.up, 1u);
  EXPECT_EQ(crossed.down, 1u);
  EXPECT_NEAR(y[0], 0.1, 1e-15);
  EXPECT_NEAR(x[0], 0.5 - 1.6 + 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(u[0], 1.0 - 8.0);
  EXPECT_NEAR(y[1], 3.7, 1e-15);
  EXPECT_NEAR(x[1], 2.9 + 1.6 - 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(u[1], -2.0 + 8.0);
  EXPECT_EQ(x[2], 1.0);  // inside: untouched
  EXPECT_EQ(u[2], 0.5);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(u[k] - le.meanVelocity(y[k]), c_before[k], 1e-14) << k;
  le.advance(0.1);  // 1.6 + 0.8 = 2.4 < 3
  EXPECT_NEAR(le.offset(), 2.4, 1e-15);
  le.advance(0.1);  // 3.2 mod 3
  EXPECT_NEAR(le.offset(), 0.2, 1e-15);
}

// The partner across the shear boundary is seen at its shifted image: a point near the top and
// one near the bottom are neighbours through the image above, displaced by +delta and moving
// at +gamma L_y; in-box pairs need nothing.
TEST(LeesEdwards, NearestImageAcrossTheShearBoundary) {
  particles::LeesEdwards le(2.0, 3.0, 4.0);
  le.advance(0.2);
  const auto above = le.nearestImage(3.9, 0.1);
  EXPECT_DOUBLE_EQ(above.dx, 1.6);
  EXPECT_DOUBLE_EQ(above.dy, 4.0);
  EXPECT_DOUBLE_EQ(above.du, 8.0);
  const auto below = le.nearestImage(0.1, 3.9);
  EXPECT_DOUBLE_EQ(below.dx, -1.6);
  EXPECT_DOUBLE_EQ(below.du, -8.0);
  const auto inside = le.nearestImage(2.0, 1.0);
  EXPECT_EQ(inside.dx, 0.0);
  EXPECT_EQ(inside.du, 0.0);
  // The image's streaming velocity continues the profile: u_x(y_b) + du = u_x(y_b + dy).
  EXPECT_DOUBLE_EQ(le.meanVelocity(0.1) + above.du, le.meanVelocity(0.1 + above.dy));
}

// --- momentum -----------------------------------------------------------------------------

// Collisions conserve momentum and the images conserve the peculiar one: sum m (v - u_x(y) e_x)
// is invariant (streaming changes c_x by -gamma v dt, which sums to -gamma dt sum v = 0; a
// crossing leaves c unchanged), while the lab x-momentum changes only at crossings, by exactly
// -m gamma L_y per parcel leaving at the top and +m gamma L_y at the bottom. Checked after 400
// steps (4e4 collisions, 10 per parcel, and some 1e3 crossings), to 1e-12 of sum m |c|.
TEST(LeesEdwardsBox, ImagesConserveMomentumAtCollisionsAndCrossings) {
  auto cfg = core::Config::fromString(SHEARED_CUBE);
  agglomeration::InelasticRebound rule(0.8);
  dsmc::PeriodicBox box(cfg.root(), rule);
  const auto& p = box.phase().parcels();
  const double mw = box.phase().particles().mass() * box.phase().particles().real_per_parcel;
  const auto peculiar = [&] {
    Eigen::Vector3d s{0.0, 0.0, 0.0};
    double scale = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Eigen::Vector3d c{p.u()[k] - box.meanVelocity(p.y()[k]), p.v()[k], p.w()[k]};
      s += mw * c;
      scale += mw * c.norm();
    }
    return std::pair{s, scale};
  };
  const auto [c0, scale] = peculiar();
  const Eigen::Vector3d p0 = box.phase().momentum();
  for (int k = 0; k < 400; ++k) box.step();
  const auto [c1, unused] = peculiar();
  const auto crossed = box.phase().shearCrossings();
  const double image = mw * box.params().shear_rate * box.phase().grid().height;
  const Eigen::Vector3d p1 = box.phase().momentum();
  EXPECT_GT(box.phase().collisions().counters().total_collisions, 30000u);
  EXPECT_GT(crossed.up + crossed.down, 200u);
  EXPECT_LT((c1 - c0).norm(), 1e-12 * scale) << (c1 - c0).transpose();
  std::printf("peculiar momentum change %.3g of sum m|c|; %llu up, %llu down; lab dp_x %.6g, expected %.6g\n",
              (c1 - c0).norm() / scale, static_cast<unsigned long long>(crossed.up),
              static_cast<unsigned long long>(crossed.down), p1.x() - p0.x(),
              -image * (static_cast<double>(crossed.up) - static_cast<double>(crossed.down)));
  const double expected_dpx = -image * (static_cast<double>(crossed.up) - static_cast<double>(crossed.down));
  EXPECT_NEAR(p1.x() - p0.x(), expected_dpx, 1e-12 * scale)
      << crossed.up << " up, " << crossed.down << " down";
  EXPECT_NEAR(p1.y() - p0.y(), 0.0, 1e-12 * scale);
  EXPECT_NEAR(p1.z() - p0.z(), 0.0, 1e-12 * scale);
}

// --- kinetic theory -------------------------------------------------------------------------

// The Grad and Navier-Stokes solutions satisfy the energy balance gamma |P_xy| = (3/2) p zeta
// (S3), i.e. -a* P_xy/p = (3/2) zeta*, and the normal stresses of the Grad solution sum to 3p;
// reference values from an independent evaluation (python, docs/dsmc.md): a* = 0.358698 and
// 0.194581, theta/(gamma d)^2 = 20.4871 and 69.6208 at e = 0.9 and 0.97, phi = 0.05 with CS chi.
TEST(ShearTheory, GradAndNavierStokesBalanceHeatingAndCooling) {
  for (const double e : {0.5, 0.9, 0.97}) {
    for (const auto& s :
         {dsmc::gradUniformShear(e, 0.05, 1.2), dsmc::navierStokesUniformShear(e, 0.05, 1.2)}) {
      EXPECT_NEAR(-s.reduced_shear * s.p_xy, 1.5 * dsmc::coolingRate(e), 1e-14) << e;
      EXPECT_NEAR(s.p_xx + s.p_yy + s.p_zz, 3.0, 1e-14) << e;
    }
  }
  const double chi = dsmc::carnahanStarling(0.05);
  EXPECT_NEAR(dsmc::gradUniformShear(0.9, 0.05, chi).reduced_shear, 0.358698, 1e-6);
  EXPECT_NEAR(dsmc::gradUniformShear(0.97, 0.05, chi).reduced_shear, 0.194581, 1e-6);
  EXPECT_NEAR(dsmc::gradUniformShear(0.9, 0.05, chi).theta, 20.4871, 1e-4);
  EXPECT_NEAR(dsmc::gradUniformShear(0.97, 0.05, chi).theta, 69.6208, 1e-4);
  EXPECT_NEAR(dsmc::navierStokesUniformShear(0.9, 0.05, chi).theta, 23.1728, 1e-4);
  // Elastic limit: no cooling, no steady shear rate; nu_eta* = 1 (the elastic viscosity).
  EXPECT_EQ(dsmc::coolingRate(1.0), 0.0);
  EXPECT_EQ(dsmc::viscosityFrequency(1.0), 1.0);
  // nu0 = p/eta0 with eta0 = (5/16) sqrt(m T/pi)/d^2: nu0 = (4/5) x the collision frequency 2 f_c.
  EXPECT_NEAR(dsmc::shearFrequencyPerSqrtTheta(0.05, chi, 1e-6),
              0.8 * dsmc::collisionsPerParticle(0.05, 1e-6, chi, 1.0), 1e-9);
}

// --- regression, threads, restart ---------------------------------------------------------------

// shear_rate = 0 (or absent) is today's box bit for bit: the digests of 200 steps of a cube and
// of a slab were recorded with main at f6141b4 (before Lees-Edwards existed), same seeds.
TEST(ShearRegression, ZeroShearIsTodaysBoxBitForBit) {
#if defined(__clang__)
  // The digests are the gcc Release build's (target_clones, core/Simd.hpp); clang (the
  // sanitizer build) rounds differently, like App.BitIdentityWithReferences, not run there.
  GTEST_SKIP() << "digests recorded with the gcc build";
#endif
  const std::string cube =
      "particles: {restitution: 0.8, real_per_parcel: 1, drag: {model: none}}\n"
      "collision: {scheme: ntc, subcells: [1, 1, 3], enskog: true}\n"
      "box: {shape: cube, parcels: 4000, solids_fraction: 0.05, cells: [3, 3], collision_time_fraction: 0.05";
  const std::string slab =
      "particles: {restitution: 0.8, drag: {model: none}}\ncollision: {scheme: ntc}\n"
      "box: {parcels: 4000, solids_fraction: 0.01, cells: [4, 4], collision_time_fraction: 0.05";
  struct Case {
    std::string yaml;
    std::uint64_t digest, collisions;
  };
  omp_set_num_threads(1);
  for (const std::string shear : {"", ", shear_rate: 0 1/s"}) {
    for (const Case& c : {Case{cube + shear + "}\nrun: {seed: 5}\n", 0x1d0ca4902631c5ebULL, 19751},
                          Case{slab + shear + "}\nrun: {seed: 6}\n", 0x646e26f089b95dc8ULL, 19947}}) {
      auto cfg = core::Config::fromString(c.yaml);
      agglomeration::InelasticRebound rule(0.8);
      dsmc::PeriodicBox box(cfg.root(), rule);
      for (int k = 0; k < 200; ++k) box.step();
      EXPECT_EQ(digest(box.phase().parcels()), c.digest) << c.yaml;
      EXPECT_EQ(box.phase().collisions().counters().total_collisions, c.collisions) << c.yaml;
      EXPECT_EQ(box.phase().leesEdwards(), nullptr);
    }
  }
}

// A sheared box gives the same parcels, collisions and collisional stress on 1 and 2 threads.
TEST(ShearRegression, BitIdenticalForOneAndTwoThreads) {
  std::uint64_t d[2] = {0, 0}, events[2] = {0, 0};
  double virial[2] = {0.0, 0.0};
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    auto cfg = core::Config::fromString(SHEARED_CUBE);
    agglomeration::InelasticRebound rule(0.8);
    dsmc::PeriodicBox box(cfg.root(), rule);
    for (int k = 0; k < 100; ++k) box.step();
    d[threads - 1] = digest(box.phase().parcels());
    events[threads - 1] = box.phase().collisions().counters().total_collisions;
    virial[threads - 1] = box.phase().collisions().shearVirial();
  }
  omp_set_num_threads(1);
  EXPECT_EQ(d[0], d[1]);
  EXPECT_EQ(events[0], events[1]);
  EXPECT_EQ(virial[0], virial[1]);
  EXPECT_NE(virial[0], 0.0);
}

// The DSMC step's checkpoint carries the images' offset and crossing counts: 60 + 60 steps and
// 60 steps, save, restore into a fresh box, 60 steps give the same parcels bit for bit.
TEST(ShearRegression, CheckpointRestartIsBitIdentical) {
  omp_set_num_threads(1);
  const std::string path = (std::filesystem::temp_directory_path() / "riser_shear_restart.h5").string();
  agglomeration::InelasticRebound rule(0.8);
  auto cfg_a = core::Config::fromString(SHEARED_CUBE);
  dsmc::PeriodicBox a(cfg_a.root(), rule);
  for (int k = 0; k < 60; ++k) a.step();
  const double saved_offset = a.phase().leesEdwards()->offset();
  {
    core::h5::File f(path, core::h5::Mode::Create);
    a.phase().save(core::h5::group(f.id(), "particles").id());
  }
  for (int k = 0; k < 60; ++k) a.step();
  auto cfg_b = core::Config::fromString(SHEARED_CUBE);
  dsmc::PeriodicBox b(cfg_b.root(), rule);
  {
    core::h5::File f(path, core::h5::Mode::Read);
    b.phase().restore(core::h5::openGroup(f.id(), "particles").id());
  }
  EXPECT_EQ(b.phase().leesEdwards()->offset(), saved_offset);
  EXPECT_GT(saved_offset, 0.0);
  for (int k = 0; k < 60; ++k) b.step();
  EXPECT_EQ(digest(a.phase().parcels()), digest(b.phase().parcels()));
  EXPECT_EQ(a.phase().leesEdwards()->offset(), b.phase().leesEdwards()->offset());
  EXPECT_EQ(a.phase().shearCrossings().up, b.phase().shearCrossings().up);
  std::filesystem::remove(path);
}

}  // namespace
