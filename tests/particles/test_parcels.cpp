// Parcels: counting sort by sub-cell (contiguous, stable, a permutation, thread-count
// independent), stable removal, binning.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <filesystem>

#include <hdf5.h>

#include "core/Hdf5.hpp"
#include "core/Random.hpp"
#include "particles/Parcels.hpp"
#include "test_util.hpp"

namespace {

using namespace riser;
using particles::Binning;
using particles::Parcels;

Parcels randomParcels(const core::Grid& grid, std::size_t n, std::uint64_t seed) {
  Parcels p;
  core::RandomStream rng(seed, core::Stream::Test, 0, 0);
  for (std::size_t k = 0; k < n; ++k)
    p.add({rng.uniform(0.0, grid.width), rng.uniform(0.0, grid.height), rng.normal(), rng.normal(), rng.normal(),
           1e-6 * (1.0 + rng.uniform()), 1600.0, 100.0, rng.uniform(0.0, grid.depth)});
  return p;
}

// The equal-weight flag DSMC collisions rely on: set while every parcel has the weight of
// the first, cleared by one odd parcel, set again only once the phase is empty.
TEST(Parcels, UniformWeightFlagFollowsTheParcels) {
  particles::Parcels p;
  EXPECT_TRUE(p.uniformWeight());
  p.add({0.1, 0.1, 0, 0, 0, 1e-6, 1600.0, 100.0});
  p.add({0.2, 0.1, 0, 0, 0, 2e-6, 1600.0, 100.0});  // polydisperse, equal weights
  EXPECT_TRUE(p.uniformWeight());
  EXPECT_FALSE(p.uniformProperties());
  p.add({0.3, 0.1, 0, 0, 0, 1e-6, 1600.0, 50.0});
  EXPECT_FALSE(p.uniformWeight());
  std::vector<std::uint8_t> odd{0, 0, 1};
  p.removeFlagged(odd);
  EXPECT_FALSE(p.uniformWeight());  // not recomputed while parcels remain
  p.clear();
  EXPECT_TRUE(p.uniformWeight());
}

TEST(Binning, SubcellsOfACellAreConsecutive) {
  const auto grid = core::Grid::uniform(4, 5, 4.0, 5.0, 1.0);
  const Binning b{&grid, 2, 3};
  EXPECT_EQ(b.bins(), 4u * 5u * 6u);
  // Point in cell (2, 3), sub-cell (1, 2) of that cell.
  const double x = 2.0 + 0.75, y = 3.0 + 0.9;
  EXPECT_EQ(b.binOf(x, y, 0.5), grid.index(2, 3) * 6 + 1 + 2 * 2);
  EXPECT_EQ(b.binOf(x, y, 7.0), b.binOf(x, y, -3.0)) << "one layer: z plays no part";
  EXPECT_EQ(b.binOf(4.0, 5.0, 1.0), grid.cells() * 6 - 1);  // far corner clamps into the last bin
  EXPECT_DOUBLE_EQ(b.subcellVolume(), 1.0 / 6.0);
}

// Layers across the depth follow the in-plane sub-cells of the same cell: bin = cell S + si
// + sx sj + sx sy sk, and the sub-cell volume is the cell's over sx sy sz.
TEST(Binning, LayersAcrossTheDepthAreTheOuterIndexOfACell) {
  const auto grid = core::Grid::uniform(4, 5, 4.0, 5.0, 2.0);
  const Binning b{&grid, 2, 3, 4};
  EXPECT_EQ(b.bins(), 4u * 5u * 24u);
  const double x = 2.0 + 0.75, y = 3.0 + 0.9, z = 1.3;  // layer 2 of 4 (0.5 m each)
  EXPECT_EQ(b.binOf(x, y, z), grid.index(2, 3) * 24 + 1 + 2 * 2 + 6 * 2);
  EXPECT_EQ(b.binOf(4.0, 5.0, 2.0), grid.cells() * 24 - 1);
  EXPECT_EQ(b.binOf(x, y, -0.1), grid.index(2, 3) * 24 + 1 + 2 * 2) << "clamped into the first layer";
  EXPECT_DOUBLE_EQ(b.subcellVolume(), 2.0 / 24.0);
  // The locator gives the same bins.
  Parcels p = randomParcels(grid, 2000, 4);
  p.sortByBin(b);
  for (std::size_t bin = 0; bin < b.bins(); ++bin)
    for (std::size_t k = p.binStart(bin); k < p.binStart(bin + 1); ++k)
      ASSERT_EQ(b.binOf(p.x()[k], p.y()[k], p.z()[k]), bin);
}

TEST(Parcels, SortMakesEachBinContiguousAndIsAStablePermutation) {
  const auto grid = core::Grid::uniform(7, 9, 0.7, 0.9, 1e-6);
  Parcels p = randomParcels(grid, 5000, 3);
  std::vector<std::uint64_t> ids(p.id().begin(), p.id().end());
  std::vector<double> u_of_id(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) u_of_id[p.id()[k]] = p.u()[k];
  const Binning b{&grid, 2, 2};
  p.sortByBin(b);
  ASSERT_TRUE(p.sorted());
  EXPECT_EQ(p.binStart(b.bins()), p.size());
  for (std::size_t bin = 0; bin < b.bins(); ++bin) {
    for (std::size_t k = p.binStart(bin); k < p.binStart(bin + 1); ++k) {
      EXPECT_EQ(b.binOf(p.x()[k], p.y()[k], p.z()[k]), bin);
      if (k > p.binStart(bin)) {
        EXPECT_LT(p.id()[k - 1], p.id()[k]) << "stable: input order kept in a bin";
      }
    }
  }
  // A permutation: every id once, fields moved with their parcel.
  std::vector<std::uint64_t> sorted_ids(p.id().begin(), p.id().end());
  std::sort(sorted_ids.begin(), sorted_ids.end());
  EXPECT_EQ(sorted_ids, ids);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p.u()[k], u_of_id[p.id()[k]]);
  // Cell ranges are the union of their sub-cells.
  std::size_t total = 0;
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    EXPECT_EQ(p.cellStart(c), p.binStart(4 * c));
    total += p.cellCount(c);
    for (std::size_t k = p.cellStart(c); k < p.cellStart(c) + p.cellCount(c); ++k) EXPECT_EQ(p.cellOf(k), c);
  }
  EXPECT_EQ(total, p.size());
}

// The sort leaves a monodisperse phase's diameter, density and weight in place; every field
// must still follow its parcel, with and without that shortcut.
TEST(Parcels, EveryFieldFollowsItsParcelMonodisperseOrNot) {
  const auto grid = core::Grid::uniform(6, 6, 0.6, 0.6, 1e-6);
  for (const bool mono : {true, false}) {
    Parcels p;
    core::RandomStream rng(5, core::Stream::Test, 0, 0);
    std::vector<particles::ParcelState> state;
    for (std::size_t k = 0; k < 3000; ++k) {
      const double f = mono ? 1.0 : 1.0 + rng.uniform();
      state.push_back({rng.uniform(0.0, grid.width), rng.uniform(0.0, grid.height), rng.normal(), rng.normal(),
                       rng.normal(), 1e-6 * f, 1600.0 * f, 100.0 * f, rng.uniform(0.0, grid.depth)});
      p.add(state.back());
    }
    EXPECT_EQ(p.uniformProperties(), mono);
    p.sortByBin(Binning{&grid, 2, 2, 2});
    for (std::size_t k = 0; k < p.size(); ++k) {
      const particles::ParcelState& s = state[p.id()[k]];
      ASSERT_EQ(p.x()[k], s.x);
      ASSERT_EQ(p.y()[k], s.y);
      ASSERT_EQ(p.z()[k], s.z);
      ASSERT_EQ(p.u()[k], s.u);
      ASSERT_EQ(p.v()[k], s.v);
      ASSERT_EQ(p.w()[k], s.w);
      ASSERT_EQ(p.diameter()[k], s.diameter);
      ASSERT_EQ(p.density()[k], s.density);
      ASSERT_EQ(p.weight()[k], s.weight);
    }
  }
}

TEST(Parcels, UniformPropertiesIsTrueOnlyWhenItHolds) {
  Parcels p;
  EXPECT_TRUE(p.uniformProperties());
  p.add({0.1, 0.1, 0, 0, 0, 1e-6, 1600.0, 100.0});
  p.add({0.2, 0.1, 0, 0, 0, 1e-6, 1600.0, 100.0});
  EXPECT_TRUE(p.uniformProperties());
  p.add({0.3, 0.1, 0, 0, 0, 1e-6, 1600.0, 50.0});  // another weight
  EXPECT_FALSE(p.uniformProperties());
  std::vector<std::uint8_t> all(3, 1);
  p.removeFlagged(all);
  EXPECT_TRUE(p.uniformProperties());  // empty again
  p.add({0.3, 0.1, 0, 0, 0, 2e-6, 1600.0, 50.0});
  EXPECT_TRUE(p.uniformProperties());
}

TEST(Parcels, SortIsIdenticalForOneAndTwoThreads) {
  const auto grid = core::Grid::uniform(10, 10, 1.0, 1.0, 1e-6);
  Parcels a = randomParcels(grid, 20000, 9), b = randomParcels(grid, 20000, 9);
  const Binning bins{&grid, 3, 2};
  omp_set_num_threads(1);
  a.sortByBin(bins);
  omp_set_num_threads(2);
  b.sortByBin(bins);
  omp_set_num_threads(1);
  EXPECT_TRUE(std::equal(a.id().begin(), a.id().end(), b.id().begin()));
}

TEST(Parcels, RemoveFlaggedKeepsOrderAndIds) {
  const auto grid = core::Grid::uniform(3, 3, 1.0, 1.0, 1.0);
  Parcels p = randomParcels(grid, 10, 1);
  const std::vector<double> z_before(p.z().begin(), p.z().end());
  std::vector<std::uint8_t> flags(10, 0);
  flags[0] = flags[4] = flags[9] = 1;
  EXPECT_EQ(p.removeFlagged(flags), 3u);
  const std::vector<std::uint64_t> expected{1, 2, 3, 5, 6, 7, 8};
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), p.id().begin()));
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p.z()[k], z_before[p.id()[k]]) << "z moves with its parcel";
  EXPECT_EQ(p.size(), 7u);
  EXPECT_FALSE(p.sorted());
  EXPECT_EQ(p.nextId(), 10u);  // ids are never reused
}

// A client's side arrays (the DEM's spins and held forces) are compacted with the parcels:
// each value stays with its parcel; a side array of the wrong length is refused.
TEST(Parcels, RemoveFlaggedCompactsSideFieldsAlike) {
  const auto grid = core::Grid::uniform(3, 3, 1.0, 1.0, 1.0);
  Parcels p = randomParcels(grid, 10, 1);
  std::vector<double> spin(10), force(10);
  for (std::size_t k = 0; k < 10; ++k) {
    spin[k] = 10.0 * static_cast<double>(p.id()[k]);
    force[k] = -static_cast<double>(p.id()[k]);
  }
  std::vector<std::uint8_t> flags(10, 0);
  flags[2] = flags[3] = flags[7] = 1;
  EXPECT_EQ(p.removeFlagged(flags, {&spin, &force}), 3u);
  ASSERT_EQ(spin.size(), 7u);
  ASSERT_EQ(force.size(), 7u);
  const std::vector<double> expected_spin{0, 10, 40, 50, 60, 80, 90};
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(spin[k], expected_spin[k]);
    EXPECT_EQ(spin[k], 10.0 * static_cast<double>(p.id()[k]));
    EXPECT_EQ(force[k], -static_cast<double>(p.id()[k]));
  }
  std::vector<double> short_side(3, 0.0);
  std::vector<std::uint8_t> none(p.size(), 0);
  EXPECT_THROW(p.removeFlagged(none, {&short_side}), std::invalid_argument);
  EXPECT_EQ(p.removeFlagged(none, {&spin}), 0u);
  EXPECT_EQ(spin.size(), 7u);
}

// Tags are a client's per-parcel cache: each must stay with its parcel through sorts (one
// and two threads) and removals; parcels added later start untagged.
TEST(Parcels, TagsMoveWithTheirParcels) {
  const auto grid = core::Grid::uniform(6, 5, 0.6, 0.5, 1e-6);
  Parcels p = randomParcels(grid, 3000, 4);
  EXPECT_TRUE(p.tags().empty()) << "off until asked for";
  p.keepTags();
  ASSERT_EQ(p.tags().size(), p.size());
  const auto tag_of = [](std::uint64_t id) { return static_cast<std::uint32_t>(7 * id + 1); };
  for (std::size_t k = 0; k < p.size(); ++k) p.tags()[k] = tag_of(p.id()[k]);
  const Binning bins{&grid, 2, 2};
  omp_set_num_threads(2);
  p.sortByBin(bins);
  omp_set_num_threads(1);
  std::vector<std::uint8_t> flags(p.size(), 0);
  for (std::size_t k = 0; k < p.size(); k += 3) flags[k] = 1;
  p.removeFlagged(flags);
  const std::uint64_t added = p.id()[p.add({0.1, 0.1, 0.0, 0.0, 0.0, 1e-6, 1600.0, 100.0})];
  p.sortByBin(bins);
  ASSERT_EQ(p.tags().size(), p.size());
  std::size_t untagged = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.id()[k] == added) {
      EXPECT_EQ(p.tags()[k], Parcels::NO_TAG);
      ++untagged;
    } else {
      EXPECT_EQ(p.tags()[k], tag_of(p.id()[k])) << "parcel " << p.id()[k];
    }
  }
  EXPECT_EQ(untagged, 1u);
}

// The per-thread cell ranges cover every cell once, in order, and split the parcels evenly
// (to within one cell's parcels).
TEST(Parcels, CellRangesCoverTheCellsAndSplitTheParcels) {
  const auto grid = core::Grid::uniform(8, 12, 0.8, 1.2, 1e-6);
  Parcels p = randomParcels(grid, 9600, 5);
  p.sortByBin({&grid, 2, 2});
  for (int parts : {1, 2, 3, 7}) {
    std::size_t next = 0, largest_cell = 0;
    for (std::size_t c = 0; c < grid.cells(); ++c) largest_cell = std::max(largest_cell, p.cellCount(c));
    for (int t = 0; t < parts; ++t) {
      const auto [first, last] = p.cellRange(t, parts);
      EXPECT_EQ(first, next) << parts << " parts, part " << t;
      EXPECT_LE(first, last);
      next = last;
      const std::size_t begin = first < grid.cells() ? p.cellStart(first) : p.size();
      const std::size_t end = last < grid.cells() ? p.cellStart(last) : p.size();
      const double even = static_cast<double>(p.size()) / parts;
      EXPECT_NEAR(static_cast<double>(end - begin), even, static_cast<double>(largest_cell));
    }
    EXPECT_EQ(next, grid.cells());
  }
}

// Checkpoint round trip of every field, z included; a group written before parcels had a
// z (the planar code) restores every parcel onto the given mid-plane.
TEST(Parcels, SaveRestoreKeepsZAndPlacesOldCheckpointsOnTheMidPlane) {
  const auto grid = core::Grid::uniform(3, 3, 1.0, 1.0, 0.5);
  const Parcels p = randomParcels(grid, 50, 2);
  const std::string path = (std::filesystem::temp_directory_path() / "riser_parcels_z.h5").string();
  {
    core::h5::File file(path, core::h5::Mode::Create);
    p.save(core::h5::group(file.id(), "now").id());
    const auto old = core::h5::group(file.id(), "planar");
    p.save(old.id());
    H5Ldelete(old.id(), "z", H5P_DEFAULT);
  }
  core::h5::File file(path, core::h5::Mode::Read);
  Parcels now, planar;
  now.restore(core::h5::openGroup(file.id(), "now").id(), 0.25);
  planar.restore(core::h5::openGroup(file.id(), "planar").id(), 0.25);
  ASSERT_EQ(now.size(), p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(now.z()[k], p.z()[k]);
    EXPECT_EQ(now.x()[k], p.x()[k]);
    EXPECT_EQ(now.id()[k], p.id()[k]);
    EXPECT_EQ(planar.z()[k], 0.25);
    EXPECT_EQ(planar.y()[k], p.y()[k]);
  }
  std::filesystem::remove(path);
}

}  // namespace
