#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/Hdf5.hpp"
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
  EXPECT_NE(xmf.find("run.h5:/fields/solids_fraction"), std::string::npos);
  EXPECT_NE(xmf.find("<Time Value=\"0.2\"/>"), std::string::npos);
  EXPECT_NE(slurp(dir / "config.yaml").find("end_time: 1"), std::string::npos);
}

TEST(RunOutput, RefusesToOverwriteAnExistingRun) {
  const fs::path dir = freshDir("riser_runoutput_exists");
  const Grid grid = Grid::uniform(3, 3, 1, 1, 1);
  { RunOutput out(dir, grid, false); out.finish(RunStatus::Completed, ""); }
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
