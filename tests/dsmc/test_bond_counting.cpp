// Issue #18 item 6: which sticking collisions make a new bond. Bonded parcels drift to slightly
// different gas velocities and re-collide with a tiny normal speed, which the Iwadate-Horio rule
// always sticks (g_n = 1 mm/s against v_cr = 0.052 m/s, seed 000 Eq. 14 at Table 1's values).
// Such a re-collision is no agglomerating collision: the bond exists already.
//  - bonded pairs forced to re-collide every step make no new bond;
//  - a pair of parcels from two agglomerates, or from one (closing a loop), bonds at its first
//    sticking collision, counted once; its later collisions are re-collisions;
//  - in a box of random velocities (rebounds, new bonds and re-collisions all happen) the split
//    is the same on one and two threads, adds up to the sticking count in every cell, and
//    survives a checkpoint; a checkpoint written before the split is refused by name.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstdint>
#include <filesystem>
#include <numeric>
#include <string>

#include "agglomeration/AgglomerateTracker.hpp"
#include "agglomeration/IwadateHorio.hpp"
#include "core/Config.hpp"
#include "core/Hdf5.hpp"
#include "core/Random.hpp"
#include "dsmc/DsmcStep.hpp"
#include "gas/GasField.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;

constexpr double D = 1e-6, RHO = 1600.0, MU = 1.8e-5, DT = 1e-5;
// W = 1e6 real particles per parcel: a pair alone in a 0.5 mm x 0.5 mm x 1 um sub-cell at
// g = 1 mm/s collides with probability W dt sigma g / V_sub = 0.13 per step.
constexpr double WEIGHT = 1e6;
constexpr double G_REL = 1e-3;  ///< relative speed given to every colliding pair each step, m/s

/// 4 x 4 gas cells of 1 mm, 2 x 2 sub-cells each, periodic, no drag: nothing but the test's
/// velocities moves the parcels.
struct Box {
  core::Grid grid = core::Grid::uniform(4, 4, 4e-3, 4e-3, D);
  gas::QuiescentGas gas{grid, 1.2, MU, true, true};
  agglomeration::IwadateHorio rule{[] {
    agglomeration::IwadateHorioParams p;  // seed 000 Table 1, e = 0.6
    p.restitution = 0.6;
    return p;
  }()};
  dsmc::DsmcStep step;
  agglomeration::AgglomerateTracker tracker;

  Box() : step(setup(grid, rule)) { step.track(&tracker); }

  static dsmc::DsmcStepSetup setup(const core::Grid& grid, const agglomeration::CollisionRule& rule) {
    auto cfg = core::Config::fromString(
        "particles: {time_step: 1e-5 s, drag: {model: none}}\n"
        "collision: {scheme: ntc, subcells: [2, 2]}\n");
    auto s = dsmc::DsmcStepSetup::fromYaml(cfg.root(), grid, core::Boundaries::periodicBox(), rule, 11);
    s.gravity = {0.0, 0.0};
    return s;
  }
  /// A parcel at rest at the centre of sub-cell (sx, sy) of the 8 x 8 sub-cells; returns its id.
  std::uint64_t add(int sx, int sy) {
    const std::size_t k =
        step.parcels().add({(sx + 0.5) * 0.5e-3, (sy + 0.5) * 0.5e-3, 0.0, 0.0, 0.0, D, RHO, WEIGHT});
    return step.parcels().id()[k];
  }
  void bond(std::uint64_t a, std::uint64_t b) {
    tracker.bond(static_cast<agglomeration::ParcelId>(a), static_cast<agglomeration::ParcelId>(b));
  }
  /// `steps` particle steps; before each, parcels with odd ids get +G_REL in x, even ids
  /// -G_REL: what differing gas velocities would give a stuck pair.
  void run(int steps) {
    for (int s = 0; s < steps; ++s) {
      auto& p = step.parcels();
      for (std::size_t k = 0; k < p.size(); ++k) p.u()[k] = (p.id()[k] % 2 ? 0.5 : -0.5) * G_REL;
      step.step(gas.view(), DT);
    }
  }
  const dsmc::CollisionCounters& counters() const { return step.collisions().counters(); }
};

std::uint64_t sum(const std::vector<std::uint64_t>& v) {
  return std::accumulate(v.begin(), v.end(), std::uint64_t{0});
}

}  // namespace

TEST(BondCounting, ReCollisionsOfBondedPairsMakeNoNewBond) {
  Box box;
  for (int sy = 0; sy < 8; ++sy) {  // one bonded pair in each of the 64 sub-cells
    for (int sx = 0; sx < 8; ++sx) {
      const auto a = box.add(sx, sy);
      box.bond(a, box.add(sx, sy));
    }
  }
  box.run(200);
  const dsmc::CollisionCounters& c = box.counters();
  EXPECT_GT(c.total_collisions, 1000u);  // 64 pairs x 200 steps x 0.13
  EXPECT_EQ(box.tracker.bondCount(), 64u);
  // Every collision stuck (g_n << v_cr) and none made a bond: all are re-collisions.
  EXPECT_EQ(c.total_sticking, c.total_collisions);
  EXPECT_EQ(c.total_new_bonds, 0u) << "of " << c.total_collisions << " collisions";
  EXPECT_EQ(c.total_bonded_recollisions, c.total_collisions);
  EXPECT_EQ(sum(c.new_bonds), 0u);
  EXPECT_EQ(sum(c.bonded_recollisions), c.total_collisions);
}

TEST(BondCounting, ANewBondBetweenOrWithinAgglomeratesIsCountedOnce) {
  Box box;
  // Agglomerates {0, 1} and {2, 3}: 1 and 2 meet in sub-cell (0, 0) of gas cell 0, their
  // partners sit in other cells. Chain {4, 5, 6}: 4 and 6 meet in sub-cell (4, 4) of gas
  // cell 10 and close a loop. Ids are given in order by add(); odd and even ids approach.
  const auto p0 = box.add(3, 0), p1 = box.add(0, 0), p2 = box.add(0, 0), p3 = box.add(0, 3);
  const auto p4 = box.add(4, 4), p5 = box.add(7, 7), p6 = box.add(4, 4);
  ASSERT_EQ(p6, 6u);
  box.bond(p0, p1);
  box.bond(p2, p3);
  box.bond(p4, p5);
  box.bond(p5, p6);
  // 4 and 6 are both even: make 6 approach 4 by giving it an odd partner's velocity (below).
  for (int s = 0; s < 300; ++s) {
    auto& p = box.step.parcels();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto id = p.id()[k];
      p.u()[k] = (id % 2 || id == p6 ? 0.5 : -0.5) * G_REL;
    }
    box.step.step(box.gas.view(), DT);
  }
  const dsmc::CollisionCounters& c = box.counters();
  const std::size_t joining = box.grid.index(0, 0), closing = box.grid.index(2, 2);
  ASSERT_GT(c.collisions[joining], 5u);
  ASSERT_GT(c.collisions[closing], 5u);
  EXPECT_EQ(c.total_collisions, c.collisions[joining] + c.collisions[closing]);
  EXPECT_EQ(box.tracker.bondCount(), 6u);
  EXPECT_EQ(box.tracker.agglomerateSize(static_cast<agglomeration::ParcelId>(p0)), 4u);
  // One new bond in each cell, the first collision of the pair; the rest re-collide.
  for (const std::size_t cell : {joining, closing}) {
    EXPECT_EQ(c.new_bonds[cell], 1u) << "of " << c.collisions[cell];
    EXPECT_EQ(c.bonded_recollisions[cell], c.collisions[cell] - 1);
    EXPECT_EQ(c.sticking[cell], c.collisions[cell]);
  }
  EXPECT_EQ(c.total_new_bonds, 2u);
  EXPECT_EQ(c.total_bonded_recollisions, c.total_collisions - 2);
}

namespace {

/// 20 parcels per gas cell with velocities of 3 cm/s standard deviation, no drag, 150 steps:
/// g_n is spread about v_cr = 0.052 m/s, so pairs stick and rebound; a stuck pair moves apart
/// again when one of its parcels collides with a third, and re-collides.
dsmc::CollisionCounters randomBox(int threads) {
  omp_set_num_threads(threads);
  Box box;
  core::RandomStream rng(5, core::Stream::Test, 0, 0);
  for (std::size_t k = 0; k < 20 * box.grid.cells(); ++k)
    box.step.parcels().add({rng.uniform(0.0, box.grid.width), rng.uniform(0.0, box.grid.height),
                            0.03 * rng.normal(), 0.03 * rng.normal(), 0.03 * rng.normal(), D, RHO, WEIGHT});
  for (int s = 0; s < 150; ++s) box.step.step(box.gas.view(), DT);
  omp_set_num_threads(1);
  return box.counters();
}

}  // namespace

TEST(BondCounting, SplitIsThreadIndependentAddsUpAndSurvivesACheckpoint) {
  const dsmc::CollisionCounters one = randomBox(1), two = randomBox(2);
  std::printf("%llu collisions: %llu sticking = %llu new bonds + %llu re-collisions of bonded pairs\n",
              static_cast<unsigned long long>(one.total_collisions),
              static_cast<unsigned long long>(one.total_sticking),
              static_cast<unsigned long long>(one.total_new_bonds),
              static_cast<unsigned long long>(one.total_bonded_recollisions));
  EXPECT_GT(one.total_new_bonds, 100u);
  EXPECT_GT(one.total_bonded_recollisions, 10u);
  EXPECT_GT(one.total_collisions, one.total_sticking);  // some rebound
  EXPECT_EQ(one.total_sticking, one.total_new_bonds + one.total_bonded_recollisions);
  for (std::size_t c = 0; c < one.collisions.size(); ++c)
    EXPECT_EQ(one.sticking[c], one.new_bonds[c] + one.bonded_recollisions[c]) << "cell " << c;
  EXPECT_EQ(one.new_bonds, two.new_bonds);
  EXPECT_EQ(one.bonded_recollisions, two.bonded_recollisions);
  EXPECT_EQ(one.total_new_bonds, two.total_new_bonds);
  EXPECT_EQ(one.total_bonded_recollisions, two.total_bonded_recollisions);

  const std::string path = (std::filesystem::temp_directory_path() / "riser_bond_counters.h5").string();
  {
    core::h5::File f(path, core::h5::Mode::Create);
    one.save(core::h5::group(f.id(), "counters").id());
    core::h5::writeCounts(core::h5::group(f.id(), "before_the_split").id(), "collisions", one.collisions);
  }
  core::h5::File f(path, core::h5::Mode::Read);
  const auto back =
      dsmc::CollisionCounters::restore(core::h5::openGroup(f.id(), "counters").id(), one.collisions.size());
  EXPECT_EQ(back.sticking, one.sticking);
  EXPECT_EQ(back.new_bonds, one.new_bonds);
  EXPECT_EQ(back.bonded_recollisions, one.bonded_recollisions);
  EXPECT_EQ(back.total_sticking, one.total_sticking);
  EXPECT_EQ(back.total_new_bonds, one.total_new_bonds);
  EXPECT_EQ(back.total_bonded_recollisions, one.total_bonded_recollisions);
  try {
    dsmc::CollisionCounters::restore(core::h5::openGroup(f.id(), "before_the_split").id(),
                                     one.collisions.size());
    ADD_FAILURE() << "a checkpoint without new_bonds was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("re-collisions of bonded pairs"), std::string::npos) << e.what();
  }
}
