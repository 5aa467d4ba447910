#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "core/Hdf5.hpp"
#include "core/RunLock.hpp"
#include "core/RunOutput.hpp"

using namespace riser::core;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(RunOutput, WritesPartialThenRenamesAndReadsBack) {
  const fs::path dir = freshDir("riser_runoutput_test");
  const Grid grid = Grid::uniform(4, 3, 0.04, 0.03, 1e-6);
  {
    RunOutput out(dir, grid, false);
    out.writeConfig("run:\n  end_time: 1\n", "run: {end_time: 1}\n", "x.yaml");
    out.attributes("particles", {{"diameter", 1e-6}});
    out.addSeries("parcels", "count");
    out.addField("solids_fraction", "1");
    std::vector<double> field(grid.cells());
    for (int k = 0; k < 3; ++k) {
      out.appendSeries(0.1 * k, {{"parcels", 10.0 * k}});
      for (std::size_t c = 0; c < field.size(); ++c) field[c] = k + 0.01 * c;
      out.appendFields(0.1 * k, {{"solids_fraction", field}});
      out.flush();
      // While running only the partial file exists, and it is readable after each flush.
      EXPECT_TRUE(fs::exists(dir / "run.h5.partial"));
      EXPECT_FALSE(fs::exists(dir / "run.h5"));
    }
    EXPECT_THROW(out.appendSeries(0.4, {}), std::logic_error);
    out.finish(RunStatus::Completed, "");
  }
  EXPECT_FALSE(fs::exists(dir / "run.h5.partial"));
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::stringAttribute(f.id(), ".", "status"), "completed");
  EXPECT_EQ(h5::stringAttribute(f.id(), "config", "source"), "x.yaml");
  EXPECT_DOUBLE_EQ(h5::numberAttribute(f.id(), "particles", "diameter"), 1e-6);
  EXPECT_EQ(h5::readArray(f.id(), "time_series/parcels").data, (std::vector<double>{0, 10, 20}));
  const auto sf = h5::readArray(f.id(), "fields/solids_fraction");
  ASSERT_EQ(sf.dims, (std::vector<hsize_t>{3, 3, 4}));
  EXPECT_DOUBLE_EQ(sf.data[2 * 12 + 5], 2.05);  // frame 2, cell 5 = (i 1, j 1)
  EXPECT_EQ(h5::stringAttribute(f.id(), "fields/solids_fraction", "units"), "1");
  const std::string xmf = slurp(dir / "run.xmf");
  EXPECT_NE(xmf.find(">run.h5</DataItem>"), std::string::npos);
  EXPECT_NE(xmf.find("<Time Value=\"0.2\"/>"), std::string::npos);
  EXPECT_NE(slurp(dir / "config.yaml").find("end_time: 1"), std::string::npos);
}

TEST(RunOutput, RefusesToOverwriteAnExistingRun) {
  const fs::path dir = freshDir("riser_runoutput_exists");
  const Grid grid = Grid::uniform(3, 3, 1, 1, 1);
  {
    RunOutput out(dir, grid, false);
    out.finish(RunStatus::Completed, "");
  }
  EXPECT_THROW(RunOutput(dir, grid, false), std::runtime_error);
  EXPECT_NO_THROW(RunOutput(dir, grid, true));
}

TEST(RunOutput, UnfinishedOutputIsKeptAndMarkedFailed) {
  const fs::path dir = freshDir("riser_runoutput_unwound");
  const Grid grid = Grid::uniform(3, 3, 1, 1, 1);
  try {
    RunOutput out(dir, grid, false);
    out.addSeries("x", "1");
    out.appendSeries(0.0, {{"x", 1.0}});
    out.flush();
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::stringAttribute(f.id(), ".", "status"), "failed");
  EXPECT_EQ(h5::readArray(f.id(), "time_series/x").data, (std::vector<double>{1.0}));
}

TEST(AtomicWrite, ReplacesWholeFile) {
  const fs::path p = fs::temp_directory_path() / "riser_atomic.txt";
  writeFileAtomically(p, "first");
  writeFileAtomically(p, "second");
  EXPECT_EQ(slurp(p), "second");
}

namespace {

const std::vector<ColumnSpec> COLUMNS{{"x", "m"}, {"id", "1"}};

/// A run output with one series, one field and parcel snapshots planned at 0, 0.1, 0.2 s.
std::unique_ptr<RunOutput> smallRun(const fs::path& dir, const Grid& grid) {
  auto out = std::make_unique<RunOutput>(dir, grid, true);
  out->attributes("particles", {{"diameter", 1e-6}});
  out->addSeries("parcels", "count");
  out->addField("solids_fraction", "1");
  out->planParcelSnapshots({0.0, 0.1, 0.2}, COLUMNS);
  return out;
}

/// Sample k of smallRun: series, field frame (values k + c/100) and, at k = 0 and 1, a snapshot of k + 1
/// parcels.
void sample(RunOutput& out, const Grid& grid, int k) {
  out.appendSeries(0.1 * k, {{"parcels", 10.0 * k}});
  std::vector<double> field(grid.cells());
  for (std::size_t c = 0; c < field.size(); ++c) field[c] = k + 0.01 * c;
  out.appendFields(0.1 * k, {{"solids_fraction", field}});
  if (k < 2) {
    const std::vector<double> x(k + 1, 0.5 * k), id(k + 1, 7.0);
    out.appendParcels(0.1 * k, {{"x", "m", x}, {"id", "1", id}});
  }
  out.flush();
}

/// The values of the Binary DataItems of run.xmf, read from the file they name at their Seek offset.
std::vector<std::vector<double>> rawFramesOfXdmf(const fs::path& dir, std::size_t values) {
  const std::string xmf = slurp(dir / "run.xmf");
  std::vector<std::vector<double>> frames;
  for (std::size_t at = xmf.find("Seek=\""); at != std::string::npos; at = xmf.find("Seek=\"", at + 1)) {
    const std::uint64_t offset = std::stoull(xmf.substr(at + 6));
    const std::size_t name = xmf.find('>', at) + 1;
    std::ifstream raw(dir / xmf.substr(name, xmf.find('<', name) - name), std::ios::binary);
    std::vector<double> v(values);
    raw.seekg(static_cast<std::streamoff>(offset));
    raw.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(values * sizeof(double)));
    frames.push_back(v);
  }
  return frames;
}

}  // namespace

TEST(RunOutput, PlannedParcelSnapshotsFillInOrderAndUnreachedOnesAreDropped) {
  const fs::path dir = freshDir("riser_runoutput_snapshots");
  const Grid grid = Grid::uniform(4, 3, 0.04, 0.03, 1e-6);
  {
    auto out = smallRun(dir, grid);
    EXPECT_THROW(out->appendParcels(0.05, {{"x", "m", {}}, {"id", "1", {}}}),
                 std::logic_error);  // not planned
    sample(*out, grid, 0);
    EXPECT_TRUE(out->watchable());
    // Declarations after the first sample would create objects under SWMR readers.
    EXPECT_THROW(out->addField("pressure", "Pa"), std::logic_error);
    EXPECT_THROW(out->attributes("gas", {{"density", 1.2}}), std::logic_error);
    EXPECT_THROW(out->appendParcels(0.1, {{"id", "1", {}}, {"x", "m", {}}}),
                 std::logic_error);  // wrong columns
    sample(*out, grid, 1);
    out->finish(RunStatus::Interrupted, "stopped");  // before the snapshot at 0.2 s
  }
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::members(f.id(), "parcels"), (std::vector<std::string>{"time", "frame_0", "frame_1"}));
  EXPECT_EQ(h5::readArray(f.id(), "parcels/time").data, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(h5::readArray(f.id(), "parcels/frame_1/x").data, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(h5::stringAttribute(f.id(), "parcels/frame_1/x", "units"), "m");
  EXPECT_DOUBLE_EQ(h5::numberAttribute(f.id(), "parcels/frame_1", "time"), 0.1);
  EXPECT_EQ(h5::stringAttribute(f.id(), ".", "status"), "interrupted");
}

// While the writer holds the file, readers get in (HDF5 SWMR) and run.xmf gives ParaView the
// frames written so far as raw bytes in run.h5.partial; the lock says who writes.
TEST(RunOutput, ReadersWatchTheRunWhileItIsWritten) {
  const fs::path dir = freshDir("riser_runoutput_watch");
  const Grid grid = Grid::uniform(4, 3, 0.04, 0.03, 1e-6);
  int ready[2], go[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto out = smallRun(dir, grid);
    for (int k = 0; k < 2; ++k) sample(*out, grid, k);
    char byte = 1;
    if (::write(ready[1], &byte, 1) != 1 || ::read(go[0], &byte, 1) != 1) ::_exit(2);
    sample(*out, grid, 2);
    out->finish(RunStatus::Completed, "");
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  EXPECT_EQ(RunLock::holder(dir), std::optional<long>(child));
  {
    h5::File f((dir / "run.h5.partial").string(), h5::Mode::Read);
    EXPECT_EQ(h5::stringAttribute(f.id(), ".", "status"), "running");
    EXPECT_EQ(h5::readArray(f.id(), "time_series/parcels").data, (std::vector<double>{0, 10}));
    EXPECT_EQ(h5::readArray(f.id(), "parcels/time").data, (std::vector<double>{0.0, 0.1}));
    const auto sf = h5::readArray(f.id(), "fields/solids_fraction");
    ASSERT_EQ(sf.dims, (std::vector<hsize_t>{2, 3, 4}));
    // run.xmf is rewritten at most every 30 s: the first flush wrote it, with frame 0 only.
    const auto raw = rawFramesOfXdmf(dir, grid.cells());
    ASSERT_EQ(raw.size(), 1u);
    EXPECT_EQ(raw[0], std::vector<double>(sf.data.begin(), sf.data.begin() + 12));
    EXPECT_NE(slurp(dir / "run.xmf").find(">run.h5.partial</DataItem>"), std::string::npos);
  }
  ASSERT_EQ(::write(go[1], &byte, 1), 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(RunLock::holder(dir).has_value());
  EXPECT_FALSE(fs::exists(dir / "run.lock"));
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::readArray(f.id(), "time_series/parcels").data, (std::vector<double>{0, 10, 20}));
  // Finished: run.xmf names the bytes of every frame in run.h5 (ParaView's Xdmf3 reader
  // drops attributes given as HDF5 hyperslabs).
  const std::string xmf = slurp(dir / "run.xmf");
  EXPECT_NE(xmf.find("<Time Value=\"0.2\"/>"), std::string::npos);
  EXPECT_EQ(xmf.find("run.h5.partial"), std::string::npos);
  const auto sf = h5::readArray(f.id(), "fields/solids_fraction");
  const auto raw = rawFramesOfXdmf(dir, grid.cells());
  ASSERT_EQ(raw.size(), 3u);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    EXPECT_EQ(raw[k], std::vector<double>(sf.data.begin() + 12 * k, sf.data.begin() + 12 * (k + 1))) << k;
  }
}

// A writer killed after its checkpoint (here: a snapshot and two samples) leaves the file
// flagged as open; the restarted run reopens it, truncates it to the checkpoint and goes on.
TEST(RunOutput, ARunKilledInSwmrModeContinuesFromItsCheckpoint) {
  const fs::path dir = freshDir("riser_runoutput_killed");
  const Grid grid = Grid::uniform(4, 3, 0.04, 0.03, 1e-6);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto* out = smallRun(dir, grid).release();  // never destroyed: the process dies
    for (int k = 0; k < 3; ++k) sample(*out, grid, k);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(fs::exists(dir / "run.h5.partial"));
  EXPECT_FALSE(RunLock::holder(dir).has_value());  // the kernel dropped the dead writer's lock
  {
    RunOutput out(dir, grid, ResumePoint{1, 1, 1});
    EXPECT_EQ(out.written().parcels, 1u);
    out.planParcelSnapshots({0.1}, COLUMNS);
    sample(out, grid, 1);
    EXPECT_TRUE(out.watchable());
    out.finish(RunStatus::Completed, "");
  }
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::readArray(f.id(), "time_series/parcels").data, (std::vector<double>{0, 10}));
  EXPECT_EQ(h5::readArray(f.id(), "fields/time").data, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(h5::readArray(f.id(), "parcels/time").data, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(h5::members(f.id(), "parcels"), (std::vector<std::string>{"time", "frame_0", "frame_1"}));
}

TEST(RunOutput, RefusesASecondWriterOfTheSameRun) {
  const fs::path dir = freshDir("riser_runoutput_second");
  const Grid grid = Grid::uniform(3, 3, 1, 1, 1);
  RunOutput first(dir, grid, false);
  EXPECT_EQ(RunLock::holder(dir), std::optional<long>(::getpid()));
  try {
    RunOutput second(dir, grid, true);
    FAIL() << "a second writer was let in";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is being written by a running riser"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(RunOutput(dir, grid, ResumePoint{}), std::runtime_error);
  first.finish(RunStatus::Completed, "");
  EXPECT_FALSE(RunLock::holder(dir).has_value());
  EXPECT_NO_THROW(RunOutput(dir, grid, true));
}

// A run written before riser used SWMR (older file format) still continues; it just cannot
// be watched until it ends.
TEST(RunOutput, ARunOfTheOldFormatContinuesWithoutSwmr) {
  const fs::path dir = freshDir("riser_runoutput_oldformat");
  const Grid grid = Grid::uniform(4, 3, 0.04, 0.03, 1e-6);
  fs::create_directories(dir);
  {
    // HDF5's default format, as riser wrote before it used SWMR.
    const h5::Handle f(H5Fcreate((dir / "run.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    h5::Appendable time(f.id(), "time_series/time", {}, "s"),
        parcels(f.id(), "time_series/parcels", {}, "count");
    h5::Appendable ftime(f.id(), "fields/time", {}, "s"), sf(f.id(), "fields/solids_fraction", {3, 4}, "1");
    time.append(0.0);
    parcels.append(0.0);
  }
  {
    RunOutput out(dir, grid, ResumePoint{1, 0, 0});
    sample(out, grid, 2);
    EXPECT_FALSE(out.watchable());
    EXPECT_NE(slurp(dir / "run.xmf").find(">run.h5.partial</DataItem>"), std::string::npos);
    out.finish(RunStatus::Completed, "");
  }
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::readArray(f.id(), "time_series/parcels").data, (std::vector<double>{0, 20}));
}

// Snapshot groups are made 32 at a time (SWMR forbids new objects while readers watch, and
// thousands of empty groups up front would cost minutes): the 33rd snapshot makes the next
// batch on the way, and the file stays watchable.
TEST(RunOutput, SnapshotsBeyondTheFirstBatchAreCreatedOnTheWay) {
  const fs::path dir = freshDir("riser_runoutput_batches");
  const Grid grid = Grid::uniform(3, 3, 1, 1, 1);
  std::vector<double> times;
  for (int k = 0; k < 70; ++k) times.push_back(0.01 * k);
  {
    RunOutput out(dir, grid, true);
    out.planParcelSnapshots(times, COLUMNS);
    {
      h5::File f((dir / "run.h5.partial").string(), h5::Mode::Read);
      EXPECT_EQ(h5::members(f.id(), "parcels").size(), 1u + 32u);  // time and the first batch
    }
    for (int k = 0; k < 40; ++k) {
      const std::vector<double> x(k % 5, 1.0 * k), id(k % 5, 2.0 * k);
      out.appendSeries(times[k], {});
      out.appendParcels(times[k], {{"x", "m", x}, {"id", "1", id}});
      out.flush();
    }
    EXPECT_TRUE(out.watchable());
    h5::File f((dir / "run.h5.partial").string(), h5::Mode::Read);
    EXPECT_EQ(h5::members(f.id(), "parcels").size(), 1u + 64u);
    EXPECT_EQ(h5::readArray(f.id(), "parcels/frame_39/x").data, std::vector<double>(4, 39.0));
    out.finish(RunStatus::Interrupted, "");
  }
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_EQ(h5::members(f.id(), "parcels").size(), 1u + 40u);
  EXPECT_EQ(h5::readArray(f.id(), "parcels/time").size(), 40u);
  EXPECT_EQ(h5::readArray(f.id(), "parcels/frame_33/id").data, std::vector<double>(3, 66.0));
}
