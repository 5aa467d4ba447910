// Sweeps: Cartesian product, naming, ranges, the manifest, failures, resume and dry runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/Sweep.hpp"
#include "core/Config.hpp"

using namespace riser;
namespace fs = std::filesystem;

namespace {

fs::path writeSweep(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / ("riser_sweep_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(std::string(RISER_TEST_DATA) + "/tiny_riser.yaml", dir / "tiny.yaml");
  std::ofstream(dir / "sweep.yaml") << "base: tiny.yaml\noutput: " << (dir / "out").string() << "\n" << body;
  return dir;
}

nlohmann::json manifest(const fs::path& dir) {
  std::ifstream in(dir / "out" / "manifest.json");
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(Sweep, RangesAndNames) {
  const auto lin = app::rangeValues(0.5, 0.8, 4, false);
  EXPECT_DOUBLE_EQ(lin[1], 0.6);
  EXPECT_DOUBLE_EQ(lin[3], 0.8);
  const auto lg = app::rangeValues(1e-20, 1e-18, 3, true);
  EXPECT_NEAR(lg[1], 1e-19, 1e-33);
  EXPECT_EQ(app::caseName({{"cohesion.hamaker", "1e-19"}, {"particles.restitution", "0.5"}}),
            "hamaker=1e-19_restitution=0.5");
}

TEST(Sweep, ProductCasesAndReplicates) {
  const fs::path dir = writeSweep("spec", "axes:\n  cohesion.hamaker: [1e-19, 1e-18]\n"
                                          "  particles.restitution: {from: 0.5, to: 0.8, num: 2}\n"
                                          "cases:\n  - {particles.diameter: 2 um}\nreplicates: 2\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  ASSERT_EQ(spec.cases.size(), 10u);  // (2 x 2 + 1) x 2 replicates
  EXPECT_EQ(spec.cases[0].name, "hamaker=1e-19_restitution=0.5_seed=1");
  EXPECT_EQ(spec.cases[9].name, "diameter=2-um_seed=2");  // blanks are not kept in directory names
  EXPECT_EQ(spec.swept_keys.size(), 4u);
}

TEST(Sweep, BadSweepFileHasLineNumbers) {
  const fs::path dir = writeSweep("bad", "axis:\n  cohesion.hamaker: [1e-19]\n");
  try {
    app::SweepSpec::load(dir / "sweep.yaml");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:1: unknown key 'axis'; did you mean 'axes'"), std::string::npos) << e.what();
  }
}

TEST(Sweep, TwoByTwoWithTwoJobsAndOneFailingCase) {
  const fs::path dir = writeSweep("run", "axes:\n  cohesion.hamaker: [1e-19, 1e-18]\n"
                                         "  particles.restitution: [0.5, 0.8]\n"
                                         "cases:\n  - {particles.restitution: 1.5}\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  ASSERT_EQ(spec.cases.size(), 5u);
  const int failed = app::runSweep(spec, {2, false, RISER_BINARY});
  EXPECT_EQ(failed, 1);
  const auto m = manifest(dir);
  int done = 0;
  for (const auto& [name, entry] : m["cases"].items()) {
    if (entry["state"] == "done") ++done;
  }
  EXPECT_EQ(done, 4);
  const auto& bad = m["cases"]["restitution=1.5"];
  EXPECT_EQ(bad["state"], "failed");
  EXPECT_EQ(bad["exit_code"], 2);
  EXPECT_NE(bad["error"].get<std::string>().find("particles.restitution"), std::string::npos) << bad["error"];
  // The table has the four good rows with their parameter values.
  std::ifstream csv(dir / "out" / "results.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("case,state,cohesion.hamaker,particles.restitution", 0), 0u) << header;
  // Issue #18 item 7: seed 004's Ag, and its Eq. (14) variant under its own name.
  for (const char* column : {",run.agglomerate_number,", ",run.agglomerate_number_eq14,"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  int rows = 0;
  while (std::getline(csv, line)) {
    if (line.find(",done,") != std::string::npos) ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_TRUE(fs::exists(dir / "out" / "results.md"));
  // Issue #18 item 6: new bonds and re-collisions of bonded pairs, in both tables.
  std::ifstream md(dir / "out" / "results.md");
  std::string md_header;
  std::getline(md, md_header);
  for (const char* column :
       {"run.agglomerating_fraction", "run.bonded_recollision_fraction", "run.sticking_fraction"}) {
    EXPECT_NE(header.find(std::string(",") + column + ","), std::string::npos) << column;
    EXPECT_NE(md_header.find(std::string(" ") + column + " |"), std::string::npos) << column;
  }
  for (const char* column :
       {",run.new_bond_collisions,", ",run.bonded_recollisions,", ",run.sticking_collisions,"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
}

// Issue #18 item 6: a run written before new bonds were counted apart from re-collisions of
// bonded pairs called every sticking collision agglomerating; the table shows its counts as
// sticking counts and leaves its new-bond fraction empty, beside a run that has the split.
TEST(Sweep, TableShowsOldAgglomeratingCountsAsStickingCounts) {
  const fs::path dir = writeSweep("old_split", "axes:\n  cohesion.hamaker: [1e-19, 1e-18]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  ASSERT_EQ(spec.cases.size(), 2u);
  nlohmann::json now, before, cases;
  now = {{"collisions", 1000},
         {"sticking_collisions", 900},
         {"sticking_fraction", 0.9},
         {"new_bond_collisions", 100},
         {"bonded_recollisions", 800},
         {"agglomerating_fraction", 0.1},
         {"bonded_recollision_fraction", 0.8}};
  before = {{"collisions", 1000}, {"agglomerating_collisions", 900}, {"agglomerating_fraction", 0.9}};
  for (const auto& [c, summary] : {std::pair{spec.cases[0], now}, {spec.cases[1], before}}) {
    fs::create_directories(spec.output / c.name);
    std::ofstream(spec.output / c.name / "summary.json") << summary.dump();
    cases["cases"][c.name]["state"] = "done";
  }
  std::ofstream(spec.output / "manifest.json") << cases.dump();
  app::writeSweepTable(spec);
  std::ifstream csv(spec.output / "results.csv");
  std::vector<std::vector<std::string>> table;
  for (std::string line; std::getline(csv, line);) {
    std::stringstream in(line);
    table.emplace_back();
    for (std::string item; std::getline(in, item, ',');) table.back().push_back(item);
    if (line.back() == ',') table.back().push_back("");
  }
  ASSERT_EQ(table.size(), 3u);
  const auto value = [&](std::size_t row, const std::string& column) {
    const auto at = std::find(table[0].begin(), table[0].end(), column);
    EXPECT_NE(at, table[0].end()) << column;
    return at == table[0].end() ? std::string("?")
                                : table[row].at(static_cast<std::size_t>(at - table[0].begin()));
  };
  EXPECT_EQ(value(1, "run.agglomerating_fraction"), "0.1");
  EXPECT_EQ(value(1, "run.bonded_recollision_fraction"), "0.8");
  EXPECT_EQ(value(1, "run.sticking_fraction"), "0.9");
  EXPECT_EQ(value(2, "run.agglomerating_fraction"), "");
  EXPECT_EQ(value(2, "run.sticking_fraction"), "0.9");
  EXPECT_EQ(value(2, "run.sticking_collisions"), "900");
  EXPECT_EQ(std::find(table[0].begin(), table[0].end(), "run.agglomerating_collisions"), table[0].end());
}

// Issue #18 item 10: results.md shows, beside the criterion's time fraction and frequency at
// each probe, their values for counting noise alone and the excess (from post/summary.json).
TEST(Sweep, TableShowsTheNoiseFloorBesideTheCriterion) {
  const fs::path dir = writeSweep("noise_table", "axes:\n  cohesion.hamaker: [1e-19]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  const fs::path case_dir = spec.output / spec.cases.at(0).name;
  fs::create_directories(case_dir / "post");
  nlohmann::json post;
  for (const char* probe : {"0.025", "0.475"}) {
    for (const char* stat : {"mean_frequency_hz", "noise_mean_frequency_hz", "excess_mean_frequency_hz",
                             "mean_time_fraction", "noise_mean_time_fraction", "excess_mean_time_fraction"})
      post["agglomerates"][std::string("r_over_d_") + probe + "_" + stat] = 1.0;
  }
  std::ofstream(case_dir / "post" / "summary.json") << post.dump();
  nlohmann::json cases;
  cases["cases"][spec.cases.at(0).name]["state"] = "done";
  std::ofstream(spec.output / "manifest.json") << cases.dump();
  app::writeSweepTable(spec);
  std::ifstream md(spec.output / "results.md");
  std::string header;
  std::getline(md, header);
  for (const char* probe : {"0.025", "0.475"}) {
    for (const char* stat : {"noise_mean_frequency_hz", "excess_mean_frequency_hz",
                             "noise_mean_time_fraction", "excess_mean_time_fraction"}) {
      const std::string column = std::string("post.agglomerates.r_over_d_") + probe + "_" + stat;
      EXPECT_NE(header.find(column), std::string::npos) << column;
    }
  }
  // The noise floor sits next to the statistic it belongs to.
  EXPECT_LT(header.find("r_over_d_0.475_mean_frequency_hz"),
            header.find("r_over_d_0.025_noise_mean_frequency_hz"))
      << header;
  EXPECT_LT(header.find("r_over_d_0.475_excess_mean_frequency_hz"),
            header.find("r_over_d_0.025_mean_time_fraction"));
}

// Issue #18 item 7: a run written before the fix stored Eq. (14)'s Ag under agglomerate_number;
// the table gives seed 004's from the run's derived v_crit and U_t (0.2972^2/(3 x 6.045e-5^2)
// = 8.06e6) and keeps the old value as the Eq. (14) variant.
TEST(Sweep, TableGivesSeed004AgForRunsWrittenBefore) {
  const fs::path dir = writeSweep("old_ag", "axes:\n  cohesion.hamaker: [1e-19]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  const fs::path case_dir = spec.output / spec.cases.at(0).name;
  fs::create_directories(case_dir);
  nlohmann::json run;
  run["agglomerate_number"] = 2.476e5;
  run["derived"]["critical_velocity_energy"] = 0.2972;
  run["derived"]["terminal_velocity"] = 6.045e-5;
  std::ofstream(case_dir / "summary.json") << run.dump();
  nlohmann::json cases;
  cases["cases"][spec.cases.at(0).name]["state"] = "done";
  std::ofstream(spec.output / "manifest.json") << cases.dump();
  app::writeSweepTable(spec);
  std::ifstream csv(spec.output / "results.csv");
  std::string header, line;
  std::getline(csv, header);
  std::getline(csv, line);
  auto value = [&](const std::string& column) {
    std::vector<std::string> names, cells;
    for (auto [text, out] : {std::pair{&header, &names}, {&line, &cells}}) {
      std::stringstream in(*text);
      for (std::string item; std::getline(in, item, ',');) out->push_back(item);
    }
    const auto at = std::find(names.begin(), names.end(), column) - names.begin();
    return std::stod(cells.at(static_cast<std::size_t>(at)));
  };
  EXPECT_NEAR(value("run.agglomerate_number"), 0.2972 * 0.2972 / (3.0 * 6.045e-5 * 6.045e-5), 1e3);
  EXPECT_DOUBLE_EQ(value("run.agglomerate_number_eq14"), 2.476e5);
}

// Derived columns: theta at a probe from the fitted sigmas, seed 000 Eq. (18):
// sigma_axial^2 / 3 + 2 sigma_lateral^2 / 3 = 0.09 / 3 + 2 x 0.01 / 3 = 0.036667.
TEST(Sweep, TableDerivesProbeTemperatureFromSigmas) {
  const fs::path dir = writeSweep("table", "axes:\n  cohesion.hamaker: [1e-19]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  ASSERT_EQ(spec.cases.size(), 1u);
  const fs::path case_dir = spec.output / spec.cases[0].name;
  fs::create_directories(case_dir / "post");
  std::ofstream(spec.output / "manifest.json")
      << R"({"cases": {")" << spec.cases[0].name << R"(": {"state": "done"}}})";
  std::ofstream(case_dir / "summary.json") << "{}";
  std::ofstream(case_dir / "post" / "summary.json")
      << R"({"velocity": {"probe0_axial_sigma": 0.3, "probe0_lateral_sigma": 0.1}})";
  app::writeSweepTable(spec);
  std::ifstream csv(spec.output / "results.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const auto column = [](const std::string& line, std::size_t k) {
    std::stringstream in(line);
    std::string cell;
    for (std::size_t i = 0; i <= k; ++i) std::getline(in, cell, ',');
    return cell;
  };
  std::size_t index = 0;
  while (column(header, index) != "theta_centre" && index < 50) ++index;
  ASSERT_LT(index, 50u) << header;
  EXPECT_EQ(column(row, index), "0.03667") << row;
}

TEST(Sweep, ResumeAfterKillDoesNotRedoFinishedCases) {
  const fs::path dir = writeSweep("resume", "axes:\n  cohesion.hamaker: [1e-19, 2e-19, 5e-19]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  // Run the sweep in a child process and kill it once the first case is done.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(RISER_BINARY, RISER_BINARY, "sweep", (dir / "sweep.yaml").c_str(), "-j", "1", nullptr);
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(dir / "out" / "manifest.json")) {
      const auto m = manifest(dir);
      if (m["cases"]["hamaker=1e-19"]["state"] == "done") break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ASSERT_EQ(manifest(dir)["cases"]["hamaker=1e-19"]["state"], "done");
  const auto first_time = fs::last_write_time(dir / "out" / "hamaker=1e-19" / "run.h5");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const int failed = app::runSweep(spec, {1, true, RISER_BINARY});
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(fs::last_write_time(dir / "out" / "hamaker=1e-19" / "run.h5"), first_time);  // not redone
  for (const auto& c : spec.cases) EXPECT_EQ(manifest(dir)["cases"][c.name]["state"], "done") << c.name;
}

TEST(Sweep, DryRunWritesNothing) {
  const fs::path dir = writeSweep("dry", "axes:\n  cohesion.hamaker: [1e-19, 1e-18]\n");
  const std::string cmd = std::string(RISER_BINARY) + " sweep " + (dir / "sweep.yaml").string() + " --dry-run > " +
                          (dir / "plan.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "out"));
  std::ifstream in(dir / "plan.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("hamaker=1e-18"), std::string::npos) << text;
  EXPECT_NE(text.find("--set cohesion.hamaker=1e-18"), std::string::npos) << text;
}

TEST(Sweep, SlurmScriptIsAValidJobArray) {
  const fs::path dir = writeSweep("slurm", "axes:\n  cohesion.hamaker: [1e-19, 1e-18, 1e-17]\n");
  const auto spec = app::SweepSpec::load(dir / "sweep.yaml");
  app::writeSlurmScript(spec, dir / "job.sh", RISER_BINARY);
  std::ifstream in(dir / "job.sh");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("#SBATCH --array=0-2"), std::string::npos);
  EXPECT_NE(text.find("--case \"$SLURM_ARRAY_TASK_ID\""), std::string::npos);
  EXPECT_EQ(std::system(("bash -n " + (dir / "job.sh").string()).c_str()), 0);  // valid bash
  // One array task, as Slurm would run it.
  ASSERT_EQ(app::runSweepCase(spec, 1, RISER_BINARY, 1), 0);
  EXPECT_EQ(manifest(dir)["cases"]["hamaker=1e-18"]["state"], "done");
}
