// Issue #24, corrupt files: a checkpoint or run.h5 that is truncated, damaged or of a newer
// format is refused (core::BadFile; `riser` exits 2), never used for a silently wrong result.
// Checkpoints are written in the HDF5 1.10 format, whose metadata all carries checksums, with
// a Fletcher32 checksum on every array (core/Hdf5.hpp); HDF5 verifies both as it reads.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "app/Case.hpp"
#include "app/Simulation.hpp"
#include "core/FileErrors.hpp"
#include "core/Hdf5.hpp"
#include "core/RunOutput.hpp"
#include "run_riser.hpp"

using namespace riser;
namespace fs = std::filesystem;
namespace h5 = core::h5;

namespace {

const std::string TINY = std::string(RISER_TEST_DATA) + "/tiny_riser.yaml";

std::vector<char> bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Everything a checkpoint holds, as values: arrays by path, attributes by path and name.
/// `wall_time` is left out: it is the clock of the process that wrote the file.
struct Contents {
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> attributes;
  bool operator==(const Contents&) const = default;
};

herr_t collectAttribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
  auto& [out, path] = *static_cast<std::pair<Contents*, std::string>*>(data);
  if (std::string(name) == "wall_time") return 0;
  const h5::Handle attribute(H5Aopen(object, name, H5P_DEFAULT));
  const h5::Handle type(H5Aget_type(attribute.id()));
  out->attributes[path + "@" + name] = H5Tget_class(type.id()) == H5T_STRING
                                           ? h5::stringAttribute(object, ".", name)
                                           : fmt::format("{:a}", h5::numberAttribute(object, ".", name));
  return 0;
}

herr_t collectObject(hid_t root, const char* name, const H5O_info_t* info, void* data) {
  auto* out = static_cast<Contents*>(data);
  if (info->type == H5O_TYPE_DATASET) out->arrays[name] = h5::readArray(root, name).data;
  const h5::Handle object(H5Oopen(root, name, H5P_DEFAULT));
  std::pair<Contents*, std::string> where{out, name};
  H5Aiterate2(object.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collectAttribute, &where);
  return 0;
}

Contents contents(const fs::path& path) {
  h5::File f(path.string(), h5::Mode::Read);
  Contents c;
  H5Ovisit2(f.id(), H5_INDEX_NAME, H5_ITER_INC, collectObject, &c, H5O_INFO_BASIC);
  return c;
}

/// Paths of the datasets of a file that hold values.
std::vector<std::string> nonEmptyDatasets(const fs::path& path) {
  std::vector<std::string> names;
  for (const auto& [name, values] : contents(path).arrays) {
    if (!values.empty()) names.push_back(name);
  }
  return names;
}

/// Byte offset in the file of the middle of the stored values of dataset `name`.
std::uint64_t middleOfData(const fs::path& path, const std::string& name) {
  h5::File f(path.string(), h5::Mode::Read);
  const h5::Handle set(H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT));
  const h5::Handle dcpl(H5Dget_create_plist(set.id()));
  if (H5Pget_layout(dcpl.id()) != H5D_CHUNKED)
    return H5Dget_offset(set.id()) + H5Dget_storage_size(set.id()) / 2;
  const h5::Handle space(H5Dget_space(set.id()));
  std::vector<hsize_t> offset(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id())));
  unsigned mask = 0;
  haddr_t address = 0;
  hsize_t size = 0;
  H5Dget_chunk_info(set.id(), space.id(), 0, offset.data(), &mask, &address, &size);
  return address + size / 2;
}

/// The case of these tests: the tiny riser to 6 ms.
app::Case tinyCase() { return app::Case::load(TINY, {"run.end_time=6ms", "run.parcel_snapshot_interval=2ms"}); }

/// A tiny riser run to 6 ms by this code, with its checkpoint.
struct Checkpointed {
  fs::path dir;
  fs::path checkpoint;
};

Checkpointed runToSixMilliseconds(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  auto c = tinyCase();
  {
    core::RunOutput out(dir, c.grid, true);
    app::Simulation sim(c);
    std::atomic<bool> stop{false};
    sim.run(out, nullptr, stop, (dir / "checkpoint.h5").string());
    out.finish(core::RunStatus::Completed, "");
  }
  return {dir, dir / "checkpoint.h5"};
}

/// Loads `file` into a fresh simulation of the case and saves that state to `resaved`: what a
/// restart from `file` would continue from. Throws core::BadFile for a file it refuses.
void restoreAndSave(const fs::path& file, const fs::path& resaved) {
  auto c = tinyCase();
  app::Simulation sim(c);
  const core::ResumePoint at = sim.loadCheckpoint(file.string());
  sim.saveCheckpoint(resaved.string(), at);
}

std::uint64_t seedOfTest() {
  const char* text = std::getenv("RISER_TEST_SEED");
  return text ? std::strtoull(text, nullptr, 10) : 24;
}

}  // namespace

// Random single-bit flips anywhere in the file: each one is refused, or it hit bytes HDF5
// never reads (free space, padding) and the restored state is exactly the undamaged one.
// On the code before issue #24 (default HDF5 format, contiguous arrays) a flip in a value
// was restored as it stood.
TEST(Checkpoint, EveryFlippedBitIsRefusedOrChangesNothing) {
  Checkpointed run = runToSixMilliseconds("riser_flip_checkpoint");
  const fs::path damaged = run.dir / "damaged.h5", resaved = run.dir / "resaved.h5";
  restoreAndSave(run.checkpoint, resaved);
  const Contents reference = contents(resaved);
  const std::vector<char> original = bytesOf(run.checkpoint);
  const std::uint64_t seed = seedOfTest();
  std::mt19937_64 rng(seed);
  constexpr int FLIPS = 400;
  int refused = 0;
  for (int k = 0; k < FLIPS; ++k) {
    const std::size_t at = rng() % original.size();
    const int bit = static_cast<int>(rng() % 8);
    std::vector<char> bytes = original;
    bytes[at] = static_cast<char>(bytes[at] ^ (1 << bit));
    writeBytes(damaged, bytes);
    try {
      restoreAndSave(damaged, resaved);
    } catch (const core::BadFile&) {
      ++refused;
      continue;
    }
    EXPECT_TRUE(contents(resaved) == reference)
        << "bit " << bit << " of byte " << at << " of " << original.size() << " (RISER_TEST_SEED=" << seed
        << ") changed the restored state and was not refused";
  }
  std::printf("%d of %d flipped bits refused, the others changed nothing (seed %llu, %zu bytes)\n", refused,
              FLIPS, static_cast<unsigned long long>(seed), original.size());
  EXPECT_GT(refused, FLIPS / 2);  // most of the file is metadata and values
}

// A flip in the stored values of any array, the part HDF5's metadata checksums do not cover,
// is caught by the array's Fletcher32 checksum.
TEST(Checkpoint, DamageInTheValuesOfAnyArrayIsRefused) {
  Checkpointed run = runToSixMilliseconds("riser_flip_arrays");
  const fs::path damaged = run.dir / "damaged.h5", resaved = run.dir / "resaved.h5";
  const std::vector<char> original = bytesOf(run.checkpoint);
  const std::vector<std::string> arrays = nonEmptyDatasets(run.checkpoint);
  EXPECT_GT(arrays.size(), 15u);
  for (const auto& name : arrays) {
    std::vector<char> bytes = original;
    bytes[middleOfData(run.checkpoint, name)] ^= 0x10;
    writeBytes(damaged, bytes);
    EXPECT_THROW(restoreAndSave(damaged, resaved), core::BadFile) << name << " damaged, not refused";
  }
}

TEST(Checkpoint, ATruncatedCheckpointIsRefused) {
  Checkpointed run = runToSixMilliseconds("riser_truncated_checkpoint");
  const fs::path damaged = run.dir / "damaged.h5", resaved = run.dir / "resaved.h5";
  const std::vector<char> original = bytesOf(run.checkpoint);
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{100}, original.size() / 4, original.size() / 2, original.size() - 1}) {
    writeBytes(damaged, std::vector<char>(original.begin(), original.begin() + static_cast<long>(size)));
    EXPECT_THROW(restoreAndSave(damaged, resaved), core::BadFile) << "cut at " << size;
  }
}

// On the command line: exit status 2, a message naming the file, and the run left as it was,
// so that it can still be continued from an intact checkpoint. Before issue #24 a truncated
// checkpoint or one of a newer version exited 1, and a flipped value was continued from.
TEST(Cli, RestartFromADamagedCheckpointExitsTwoAndLeavesTheRun) {
  const fs::path dir = fs::temp_directory_path() / "riser_restart_damaged";
  fs::remove_all(dir);
  ASSERT_EQ(test::runRiser("run " + TINY + " --out " + dir.string() + " --no-post --set run.end_time=6ms --set run.parcel_snapshot_interval=2ms"),
            0);
  const fs::path checkpoint = dir / "checkpoint.h5";
  const std::vector<char> original = bytesOf(checkpoint), run_h5 = bytesOf(dir / "run.h5");
  std::vector<char> flipped = original;
  flipped[middleOfData(checkpoint, "particles/parcels/x")] ^= 0x01;
  const std::vector<std::pair<std::string, std::vector<char>>> damages{
      {"truncated file", std::vector<char>(original.begin(), original.begin() + original.size() / 2)},
      {"Fletcher32", flipped}};
  const std::string restart = "run --restart " + dir.string() + " --no-post --set run.end_time=10ms";
  for (const auto& [what, bytes] : damages) {
    writeBytes(checkpoint, bytes);
    const auto r = test::runRiserCaptured(restart);
    EXPECT_EQ(r.status, 2) << what << ": " << r.output;
    EXPECT_NE(r.output.find(checkpoint.string() + " is damaged"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_TRUE(bytesOf(dir / "run.h5") == run_h5) << what << ": run.h5 was touched";
    EXPECT_FALSE(fs::exists(dir / "run.h5.partial")) << what;
  }
  writeBytes(checkpoint, original);
  {
    h5::File f(checkpoint.string(), h5::Mode::ReadWrite);
    h5::setAttribute(f.id(), "checkpoint_version", std::int64_t{3});
  }
  const auto newer = test::runRiserCaptured(restart);
  EXPECT_EQ(newer.status, 2) << newer.output;
  EXPECT_NE(newer.output.find("checkpoint version 3, this riser reads version 2"), std::string::npos)
      << newer.output;
  writeBytes(checkpoint, original);
  EXPECT_EQ(test::runRiser(restart), 0);  // the intact checkpoint continues the untouched run
}

// `riser post` on a truncated run.h5 or one of a newer format version: exit 2 and a message
// naming the file. Before issue #24 the truncated file exited 1 and the newer one was
// post-processed as if its layout were known.
TEST(Cli, PostOfATruncatedRunOrOfANewerFormatExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / "riser_post_damaged";
  fs::remove_all(dir);
  ASSERT_EQ(test::runRiser("run " + TINY + " --out " + dir.string() + " --no-post --set run.end_time=6ms --set run.parcel_snapshot_interval=2ms"),
            0);
  const fs::path run_h5 = dir / "run.h5";
  const std::vector<char> original = bytesOf(run_h5);
  writeBytes(run_h5, std::vector<char>(original.begin(), original.begin() + original.size() * 2 / 3));
  const auto truncated = test::runRiserCaptured("post " + dir.string() + " --no-figures");
  EXPECT_EQ(truncated.status, 2) << truncated.output;
  EXPECT_NE(truncated.output.find(run_h5.string() + " cannot be read"), std::string::npos)
      << truncated.output;
  EXPECT_NE(truncated.output.find("truncated file"), std::string::npos) << truncated.output;
  writeBytes(run_h5, original);
  {
    h5::File f(run_h5.string(), h5::Mode::ReadWrite);
    h5::setAttribute(f.id(), "format_version", core::RUN_FORMAT_VERSION + 1);
  }
  const auto newer = test::runRiserCaptured("post " + dir.string() + " --no-figures");
  EXPECT_EQ(newer.status, 2) << newer.output;
  EXPECT_NE(newer.output.find(run_h5.string() + " has format version 2; this riser reads versions up to 1"),
            std::string::npos)
      << newer.output;
  writeBytes(run_h5, original);
  EXPECT_EQ(test::runRiser("post " + dir.string() + " --no-figures"), 0);
}
