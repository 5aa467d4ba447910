// The whole chain on a synthetic riser-like run (postproc/synthetic_run.py): runPost with
// figures drawn by postproc/plot.py. Skipped when /usr/bin/python3 is absent; the C++ side
// must then still produce everything but the PNGs and say so.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "postproc/RunPost.hpp"
#include "SyntheticRun.hpp"

namespace riser::postproc {
namespace {
namespace fs = std::filesystem;

const char* const PYTHON = "/usr/bin/python3";

TEST(Figures, SyntheticRunGivesEveryFigure) {
  if (!fs::exists(PYTHON)) GTEST_SKIP() << "no " << PYTHON;
  const std::string dir = test::freshDir("figures");
  const std::string make = std::string(PYTHON) + " " + RISER_SOURCE_DIR + "/postproc/synthetic_run.py " + dir +
                           " --seconds 2 > /dev/null";
  ASSERT_EQ(std::system(make.c_str()), 0);
  PostOptions o;
  o.clusters.criterion = "statistical";
  o.clusters.sigma_factor = 2.0;
  o.clusters.min_area = 2e-5;  // m^2: a few cells of the synthetic 2.5 mm x 13 mm grid
  const PostSummary s = runPost(dir, o);
  EXPECT_TRUE(s.figures);
  for (const char* png : {"snapshots", "traces", "lateral_profiles", "axial_profile", "velocity_histograms",
                          "sigma_theta", "collision_frequency", "agglomerate_maps", "agglomerate_profiles",
                          "clusters", "spectra"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / "post" / (std::string(png) + ".png"))) << png;
  }
}

TEST(Figures, MissingInterpreterIsReportedAndEverythingElseWritten) {
  const std::string dir = test::freshDir("no_python");
  test::SyntheticRun run;
  for (int k = 0; k < 20; ++k) run.times.push_back(0.01 * k);
  run.field("solids_fraction", 0.01);
  run.write(dir + "/run.h5");
  PostOptions o;
  o.python = "/nonexistent/python3";
  const PostSummary s = runPost(dir, o);
  EXPECT_FALSE(s.figures);
  ASSERT_FALSE(s.notes.empty());
  EXPECT_NE(s.notes.back().find("figures skipped"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "post" / "summary.json"));
}

}  // namespace
}  // namespace riser::postproc
