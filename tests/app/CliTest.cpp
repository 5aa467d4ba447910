// The `riser` command line as a user meets it: exit status 0 / 2 / 1, messages, outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agglomeration/CollisionRules.hpp"
#include "agglomeration/ForceLaws.hpp"
#include "app/ParticlePhases.hpp"
#include "core/Hdf5.hpp"
#include "dem/ContactLaw.hpp"
#include "dsmc/CollisionSchemes.hpp"
#include "dsmc/Verification.hpp"
#include "gas/GasPhases.hpp"
#include "gas/PressureSolvers.hpp"
#include "gas/SubgridModels.hpp"
#include "particles/drag/DragLaws.hpp"
#include "postproc/Analysis.hpp"
#include "core/RunLock.hpp"
#include "run_riser.hpp"
#include "same_datasets.hpp"

namespace fs = std::filesystem;

namespace {

using Result = riser::test::RiserResult;  // exit status, stdout and stderr together
using riser::test::expectSameDatasets;

Result runRiser(const std::string& args) { return riser::test::runRiserCaptured(args); }

const std::string TINY = std::string(RISER_TEST_DATA) + "/tiny_riser.yaml";

/// Starts `riser ARGS` in the background, its output to `log`; returns its process id.
int startRiser(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(RISER_BINARY) + " " + args + " > " + log.string() + " 2>&1 & echo $!";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  int pid = 0;
  if (std::fscanf(pipe, "%d", &pid) != 1) pid = 0;
  ::pclose(pipe);
  return pid;
}

/// Polls `done` every 50 ms for up to a minute.
template <class Done>
bool waitUntil(Done done) {
  for (int k = 0; k < 1200; ++k) {
    if (done()) return true;
    ::usleep(50000);
  }
  return false;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(Cli, VersionAndHelp) {
  const auto v = runRiser("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("riser-dsmc "), std::string::npos);
  for (const char* sub : {"run", "config", "post", "status", "sweep", "hamaker"}) {
    const auto h = runRiser(std::string(sub) + " --help");
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.output.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, BadInputExitsTwoWithLocatedMessage) {
  const auto r = runRiser("config " + TINY + " --set particles.restitution=2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--set particles.restitution: particles.restitution: value 2 is out of range"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(runRiser("config /nonexistent.yaml").status, 2);
  EXPECT_EQ(runRiser("frobnicate").status, 2);
}

// Every model family chosen in YAML: an unknown name is a bad input (exit 2) with the one
// message form, at the key, listing every registered name (taken from the registry, so a
// new model needs no edit here).
TEST(Cli, UnknownModelNameListsTheRegisteredOnesInEveryFamily) {
  using riser::core::unknownName;
  struct Family {
    std::string key;
    std::vector<std::string> names;
    std::string extra;  ///< further --set the family needs
  };
  const std::vector<Family> families{
      {"particles.drag.model", riser::particles::dragLaws().names(), ""},
      {"collision.model", riser::app::particlePaths().names(), ""},
      {"collision.scheme", riser::dsmc::collisionSchemes().names(), ""},
      {"collision.contact.model", riser::dem::contactLaws().names(), " --set collision.model=dem"},
      {"agglomeration.model", riser::agglomeration::collisionRules().names(), ""},
      {"cohesion.force_law.model", riser::agglomeration::forceLaws().names(), ""},
      {"gas.model", riser::gas::gasPhases().names(), ""},
      {"gas.subgrid.model", riser::gas::subgridModels().names(), ""},
      {"gas.solver.pressure_solver", riser::gas::pressureSolverChoices(), ""},
      {"postproc.analyses", riser::postproc::analyses().names(), ""},
  };
  for (const Family& f : families) {
    const auto r = runRiser("config " + TINY + f.extra + " --set " + f.key + "=bogus");
    EXPECT_EQ(r.status, 2) << f.key << ": " << r.output;
    EXPECT_NE(r.output.find(f.key + ": " + unknownName("bogus", f.names)), std::string::npos) << r.output;
  }
}

TEST(Cli, ConfigPrintsResolvedValuesAndDerivedQuantities) {
  const auto r = runRiser("config " + std::string(RISER_SOURCE_DIR) + "/inputs/base_case.yaml");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* s : {"diameter: 1e-06  # m", "inlet_parcel_rate: 1.462e+05 1/s",
                        "relaxation_time:", "stokes_number:", "critical_velocity_eq14: 0.0521 m/s",
                        "expected_parcels_in_domain:", "mean_solids_fraction_estimate:", "memory_estimate:",
                        "bond_number_riser:", "agglomerate_number_riser:", "agglomerate_number_riser_eq14:",
                        "critical_velocity_energy:"}) {
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  }
}

TEST(Cli, HamakerFromLifshitz) {
  const auto r = runRiser(
      "hamaker --dielectric 6.14 --refractive-index 1.545 --absorption-frequency 3e15 --temperature 300");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("8.295e-20 J"), std::string::npos) << r.output;
}

TEST(Cli, RunThenPostProducesResults) {
  const fs::path dir = fs::temp_directory_path() / "riser_cli_run";
  const auto r = runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --set run.end_time=10ms");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "run.h5"));
  EXPECT_TRUE(fs::exists(dir / "run.xmf"));
  EXPECT_TRUE(fs::exists(dir / "run.log"));
  EXPECT_TRUE(fs::exists(dir / "config.yaml"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  // Where the wall time went: the parts of the gas step fit inside the run's wall time, and
  // the DSMC stages inside the particles' part (both measured by the same clock, in order).
  const auto run_summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const auto& by_part = run_summary["wall_time_by_part_s"];
  double parts = 0.0, stages = 0.0;
  for (const char* key : {"particles", "coupling", "gas", "output"}) parts += by_part[key].get<double>();
  for (const auto& [name, seconds] : by_part["particle_stages"].items()) stages += seconds.get<double>();
  EXPECT_GT(by_part["gas"].get<double>(), 0.0);
  EXPECT_GT(by_part["particle_stages"]["push"].get<double>(), 0.0);
  EXPECT_LE(parts, run_summary["wall_time_s"].get<double>());
  EXPECT_LE(stages, by_part["particles"].get<double>());
  // Ag in summary.json is seed 004's (energy-based v_crit, Eq. 2); the Eq. (14) one is labelled.
  const auto& derived = run_summary["derived"];
  EXPECT_EQ(run_summary["agglomerate_number"], derived["agglomerate_number_riser"]);
  EXPECT_EQ(run_summary["agglomerate_number_eq14"], derived["agglomerate_number_riser_eq14"]);
  EXPECT_EQ(run_summary["critical_velocity"], derived["critical_velocity_energy"]);
  EXPECT_EQ(run_summary["critical_velocity_eq14"], derived["critical_velocity_eq14"]);
  EXPECT_NE(r.output.find("wall time by part: particles"), std::string::npos) << r.output;
  const auto again = runRiser("run " + TINY + " --out " + dir.string());
  EXPECT_EQ(again.status, 1);  // refuses to overwrite a run
  EXPECT_NE(again.output.find("already holds a run"), std::string::npos);
  const auto post = runRiser("post " + dir.string() + " --no-figures");
  EXPECT_EQ(post.status, 0) << post.output;
  ASSERT_TRUE(fs::exists(dir / "post" / "summary.json"));
  // The agglomeration rate is the window mean of the run's bonded fraction.
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "post" / "summary.json"));
  const double t0 = summary["run"]["window_start_s"], t1 = summary["run"]["window_end_s"];
  riser::core::h5::File f((dir / "run.h5").string(), riser::core::h5::Mode::Read);
  const auto t = riser::core::h5::readArray(f.id(), "time_series/time").data;
  const auto eta = riser::core::h5::readArray(f.id(), "time_series/agglomerated_fraction").data;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) sum += eta[k], ++n;
  ASSERT_GT(n, 0);
  EXPECT_GT(sum, 0.0);  // the tiny run does bond parcels
  EXPECT_NEAR(summary["agglomerates"]["agglomeration_rate"].get<double>(), sum / n, 1e-12);
}

// Issue #18 item 6: a sticking collision either makes a new bond or sticks a bonded pair
// again. summary.json, run.log and run.h5 count the two apart, agglomerating_fraction is new
// bonds per collision, and the sticking count (every Agglomerate outcome) is their sum. Without
// a bond graph the split is null, not zero, and the outputs say why.
TEST(Cli, SummaryLogAndRunFileCountNewBondsApartFromReCollisions) {
  namespace h5 = riser::core::h5;
  const fs::path dir = fs::temp_directory_path() / "riser_cli_bonds";
  const auto r =
      runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --no-post --set run.end_time=10ms");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const auto n = j["collisions"].get<std::uint64_t>(), stuck = j["sticking_collisions"].get<std::uint64_t>(),
             fresh = j["new_bond_collisions"].get<std::uint64_t>(),
             again = j["bonded_recollisions"].get<std::uint64_t>();
  EXPECT_TRUE(j["bonds_counted"].get<bool>());
  EXPECT_GT(fresh, 0u);
  EXPECT_GT(again, 0u) << "the tiny riser's bonded pairs re-collide";
  EXPECT_EQ(stuck, fresh + again);
  EXPECT_DOUBLE_EQ(j["agglomerating_fraction"].get<double>(),
                   static_cast<double>(fresh) / static_cast<double>(n));
  EXPECT_DOUBLE_EQ(j["bonded_recollision_fraction"].get<double>(),
                   static_cast<double>(again) / static_cast<double>(n));
  EXPECT_DOUBLE_EQ(j["sticking_fraction"].get<double>(), static_cast<double>(stuck) / static_cast<double>(n));
  EXPECT_FALSE(j.contains("agglomerating_collisions"));
  const std::string log = slurp(dir / "run.log");
  EXPECT_NE(log.find(fmt::format("{} collisions: {} new bonds (agglomerating fraction", n, fresh)),
            std::string::npos)
      << log;
  EXPECT_NE(log.find(fmt::format("{} re-collisions of bonded pairs", again)), std::string::npos) << log;
  {
    h5::File f((dir / "run.h5").string(), h5::Mode::Read);
    EXPECT_EQ(h5::readArray(f.id(), "time_series/new_bond_collisions").data.back(),
              static_cast<double>(fresh));
    EXPECT_EQ(h5::readArray(f.id(), "time_series/bonded_recollisions").data.back(),
              static_cast<double>(again));
    EXPECT_EQ(h5::readArray(f.id(), "time_series/agglomerating_collisions").data.back(),
              static_cast<double>(stuck));
    double per_cell = 0.0;  // the last frame is at the end, and every frame's counts are its own
    for (double v : h5::readArray(f.id(), "fields/new_bond_collisions").data) per_cell += v;
    EXPECT_EQ(per_cell, static_cast<double>(fresh));
  }
  const auto off =
      runRiser("run " + TINY + " --out " + dir.string() +
               " --overwrite --no-post --set run.end_time=4ms --set agglomeration.tracking.enabled=false --set run.parcel_snapshot_interval=2ms");
  ASSERT_EQ(off.status, 0) << off.output;
  const auto k = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_FALSE(k["bonds_counted"].get<bool>());
  for (const char* key : {"new_bond_collisions", "bonded_recollisions", "agglomerating_fraction",
                          "bonded_recollision_fraction"})
    EXPECT_TRUE(k[key].is_null()) << key;
  EXPECT_GT(k["sticking_fraction"].get<double>(), 0.0);
  EXPECT_NE(k["bonds_not_counted"].get<std::string>().find("agglomeration.tracking.enabled"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "run.log").find("new bonds and re-collisions of bonded pairs not counted apart"),
            std::string::npos);
  h5::File f((dir / "run.h5").string(), h5::Mode::Read);
  EXPECT_FALSE(h5::exists(f.id(), "time_series/new_bond_collisions"));
  EXPECT_TRUE(h5::exists(f.id(), "time_series/agglomerating_collisions"));
}

// Issue #18 item 8: run.h5 records the g0 of the collision rate (collision.enskog), which the
// kinetic-theory comparison of `riser post` then uses.
TEST(Cli, RunRecordsItsRadialDistribution) {
  for (const auto& [enskog, expected] : {std::pair{"false", "one"}, {"true", "carnahan_starling"}}) {
    const fs::path dir = fs::temp_directory_path() / (std::string("riser_cli_g0_") + enskog);
    const auto r =
        runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --no-post --set run.end_time=2ms" +
                 " --set run.parcel_snapshot_interval=2ms --set collision.enskog=" + enskog);
    ASSERT_EQ(r.status, 0) << r.output;
    riser::core::h5::File f((dir / "run.h5").string(), riser::core::h5::Mode::Read);
    EXPECT_EQ(riser::core::h5::stringAttribute(f.id(), "collision", "radial_distribution"), expected);
  }
}

// Parcels injected at 100 m/s, twice the runaway speed and (with 1e-5 s particle steps) half a
// cell per step, so the input is valid (issue #24) and the run stops.
TEST(Cli, BlowUpExitsOneAndKeepsTheFile) {
  const fs::path dir = fs::temp_directory_path() / "riser_cli_blowup";
  const auto r = runRiser("run " + TINY + " --out " + dir.string() +
                          " --overwrite --set particles.inlet.velocity=100 --set particles.time_step=1e-5");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("run stopped: parcel"), std::string::npos) << r.output;
  riser::core::h5::File f((dir / "run.h5").string(), riser::core::h5::Mode::Read);
  EXPECT_EQ(riser::core::h5::stringAttribute(f.id(), ".", "status"), "failed");
  const auto status = runRiser("status " + dir.string());
  EXPECT_EQ(status.status, 0) << status.output;
  EXPECT_NE(status.output.find(": failed: parcel"), std::string::npos) << status.output;
}

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// Issue 18, item 2: a gas step that hits gas.solver.max_iterations is no longer silent. With
// one outer iteration no step can pass the fixed-point test (it needs a second), so all 200
// steps of the tiny riser fail to converge: summary.json and run.log say so with the first
// occurrence, the series counts every step (not only the sampled ones), and the stop rule
// ends the run at its 100th step unless the fraction allows it.
TEST(Cli, NonConvergedGasStepsAreCountedReportedAndStopTheRun) {
  const fs::path dir = fs::temp_directory_path() / "riser_cli_nonconverged";
  const std::string one_iteration = " --set gas.solver.max_iterations=1";
  const auto r = runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --no-post" +
                          one_iteration + " --set gas.solver.max_nonconverged_fraction=1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"))["gas_convergence"];
  EXPECT_EQ(summary["steps"].get<int>(), 200);
  EXPECT_EQ(summary["nonconverged_steps"].get<int>(), 200);
  EXPECT_EQ(summary["first_nonconverged"]["step"].get<int>(), 1);
  EXPECT_EQ(summary["first_nonconverged"]["iterations"].get<int>(), 1);
  EXPECT_GT(summary["first_nonconverged"]["residual"].get<double>(), 0.0);
  const std::string log = readFile(dir / "run.log");
  EXPECT_NE(
      log.find("SIMPLEC did not converge to tolerance 1e-06 within gas.solver.max_iterations = 1 at step 1"),
      std::string::npos)
      << log;
  EXPECT_NE(log.find("SIMPLEC did not converge in 200 of 200 gas steps (100 %); first at step 1"),
            std::string::npos)
      << log;
  {
    namespace h5 = riser::core::h5;
    h5::File f((dir / "run.h5").string(), h5::Mode::Read);
    const auto counts = h5::readArray(f.id(), "time_series/gas_nonconverged_steps").data;
    const auto iterations = h5::readArray(f.id(), "time_series/gas_iterations_max").data;
    double total = 0.0;
    for (double c : counts) total += c;
    EXPECT_EQ(total, 200.0);  // 21 samples at 1 ms = 10 steps: every step counted once
    EXPECT_EQ(iterations.back(), 1.0);
  }
  const auto stopped =
      runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --no-post" + one_iteration);
  EXPECT_EQ(stopped.status, 1) << stopped.output;
  EXPECT_NE(stopped.output.find(
                "run stopped: gas solver failed in step 100 (from t = 0.0099 s): SIMPLEC did not converge in "
                "100 of 100 gas steps (100 %), more than gas.solver.max_nonconverged_fraction = 0.5: "
                "this step 100 (t = 0.01 s): 1 iterations"),
            std::string::npos)
      << stopped.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "summary.json"))["status"], "failed");
}

TEST(Cli, VerifyListsCasesAndRunsOne) {
  const auto list = runRiser("verify --list");
  EXPECT_EQ(list.status, 0);
  std::string expected;
  for (const auto& name : riser::dsmc::verification::verificationCases().names()) expected += name + "\n";
  EXPECT_EQ(list.output, expected);
  const auto one = runRiser("verify terminal_velocity --json");
  EXPECT_EQ(one.status, 0) << one.output;
  EXPECT_NE(one.output.find("\"passed\": true"), std::string::npos) << one.output;
  const auto unknown = runRiser("verify no_such_case");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find(riser::core::unknownName(
                "no_such_case", riser::dsmc::verification::verificationCases().names())),
            std::string::npos)
      << unknown.output;
  // A verification file is also runnable with `riser run`.
  const fs::path dir = fs::temp_directory_path() / "riser_cli_verify_run";
  const auto run = runRiser("run " + std::string(RISER_SOURCE_DIR) +
                            "/inputs/verification/terminal_velocity.yaml --out " + dir.string());
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "verification.json"));
}

// Issue #19: the 3D cases are listed (above) and run by name.
TEST(Cli, VerifyRunsThe3dCases) {
  for (const char* name : {"collision_frequency_3d", "face_wall_flux"}) {
    const auto r = runRiser(std::string("verify ") + name + " --json");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("\"passed\": true"), std::string::npos) << r.output;
  }
}

// Issue 7: a run stopped at 9 ms and restarted to 20 ms is bit-identical to one that ran
// 20 ms without stopping (the checkpoint is not on a field-frame boundary on purpose). Parcel
// snapshots every 5 ms: the first leg must write one (issue #24), the last (frame 4, 20 ms)
// comes from the continuation.
TEST(Cli, RestartIsBitIdenticalToAnUninterruptedRun) {
  const fs::path full = fs::temp_directory_path() / "riser_restart_full";
  const fs::path part = fs::temp_directory_path() / "riser_restart_part";
  const std::string snapshots = " --set run.parcel_snapshot_interval=5ms";
  ASSERT_EQ(runRiser("run " + TINY + " --out " + full.string() + " --overwrite --no-post" + snapshots).status,
            0);
  ASSERT_EQ(runRiser("run " + TINY + " --out " + part.string() +
                     " --overwrite --no-post --set run.end_time=9ms" + snapshots)
                .status,
            0);
  const auto wall = [&] {
    return nlohmann::json::parse(std::ifstream(part / "summary.json"))["wall_time_s"].get<double>();
  };
  const double first_wall = wall();
  const auto r = runRiser("run --restart " + part.string() + " --no-post --set run.end_time=20ms");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(wall(), first_wall);  // the wall time is the whole run's, not the last invocation's
  for (const char* group : {"time_series", "fields", "parcels/frame_4"}) {
    expectSameDatasets(full / "run.h5", part / "run.h5", group);
  }
  expectSameDatasets(full / "checkpoint.h5", part / "checkpoint.h5", "particles/parcels");
}

// Issue #19: a slab 6 particles deep (z moving, front and back walls, sub-cells through the
// depth) restarts bit-identically as well: z is in the checkpoint.
TEST(Cli, SlabRestartIsBitIdenticalToAnUninterruptedRun) {
  const std::string sets =
      " --overwrite --no-post --set geometry.depth=6um --set agglomeration.tracking.break_separation=0"
      " --set \"collision.subcells=[2, 2, 3]\" --set run.parcel_snapshot_interval=2ms";
  const fs::path full = fs::temp_directory_path() / "riser_slab_restart_full";
  const fs::path part = fs::temp_directory_path() / "riser_slab_restart_part";
  ASSERT_EQ(runRiser("run " + TINY + " --out " + full.string() + sets).status, 0);
  ASSERT_EQ(runRiser("run " + TINY + " --out " + part.string() + sets + " --set run.end_time=9ms").status, 0);
  const auto r = runRiser("run --restart " + part.string() + " --no-post --set run.end_time=20ms");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* group : {"time_series", "fields", "parcels/frame_2"}) {
    expectSameDatasets(full / "run.h5", part / "run.h5", group);
  }
  expectSameDatasets(full / "checkpoint.h5", part / "checkpoint.h5", "particles/parcels");
  riser::core::h5::File f((full / "checkpoint.h5").string(), riser::core::h5::Mode::Read);
  const auto z = riser::core::h5::readArray(f.id(), "particles/parcels/z").data;
  ASSERT_GT(z.size(), 100u);
  EXPECT_LT(*std::min_element(z.begin(), z.end()), 1e-6);  // spread through the depth, inside [d/2, depth - d/2]
  EXPECT_GT(*std::max_element(z.begin(), z.end()), 5e-6);
  EXPECT_GE(*std::min_element(z.begin(), z.end()), 0.5e-6);
  EXPECT_LE(*std::max_element(z.begin(), z.end()), 5.5e-6);
}

// The DEM path restarts bit-identically too: its checkpoint holds the angular velocities,
// the forces held for the next half-kick, the contact list with its tangential springs and
// the inlet's deferred particles (dem::DemStep::save, dem::DemPhase::save). A dense feed
// (3000 kg/m^2/s into a 3 m/s gas) so that at the stop, 13 ms, between field frames, about
// 30 contacts carry springs and thousands of inlet particles wait for a free spot.
TEST(Cli, DemRestartIsBitIdenticalToAnUninterruptedRun) {
  const std::string dem = std::string(RISER_SOURCE_DIR) + "/inputs/dem_small_riser.yaml";
  const std::string sets =
      " --no-post --set run.parcel_snapshot_interval=10ms --set particles.inlet.mass_flux=3000"
      " --set boundaries.bottom.gas_velocity=3";
  const fs::path full = fs::temp_directory_path() / "riser_dem_restart_full";
  const fs::path part = fs::temp_directory_path() / "riser_dem_restart_part";
  ASSERT_EQ(
      runRiser("run " + dem + " --out " + full.string() + " --overwrite" + sets + " --set run.end_time=30ms")
          .status,
      0);
  ASSERT_EQ(
      runRiser("run " + dem + " --out " + part.string() + " --overwrite" + sets + " --set run.end_time=13ms")
          .status,
      0);
  const auto r = runRiser("run --restart " + part.string() + " --no-post --set run.end_time=30ms");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* group : {"time_series", "fields", "parcels/frame_3"}) {
    expectSameDatasets(full / "run.h5", part / "run.h5", group);
  }
  for (const char* group :
       {"particles/parcels", "particles/particle_state", "particles/contacts", "particles/counters", "gas"}) {
    expectSameDatasets(full / "checkpoint.h5", part / "checkpoint.h5", group);
  }
  // What the restart had to carry: contacts and deferred inlet particles at 13 ms.
  const auto r13 =
      runRiser("run " + dem + " --out " + part.string() + " --overwrite" + sets + " --set run.end_time=13ms");
  ASSERT_EQ(r13.status, 0) << r13.output;
  riser::core::h5::File f((part / "checkpoint.h5").string(), riser::core::h5::Mode::Read);
  EXPECT_GT(riser::core::h5::readArray(f.id(), "particles/contacts/a").data.size(), 10u);
  EXPECT_GT(riser::core::h5::numberAttribute(f.id(), "particles", "deferred_inlet_particles"), 100.0);
}

TEST(Cli, RestartRejectsAChangedGasStepAndKeepsTheRun) {
  const fs::path dir = fs::temp_directory_path() / "riser_restart_dt";
  ASSERT_EQ(runRiser("run " + TINY + " --out " + dir.string() +
                     " --overwrite --no-post --set run.end_time=4ms --set run.parcel_snapshot_interval=2ms")
                .status,
            0);
  const auto before = fs::file_size(dir / "run.h5");
  // The clock counts gas steps, so a different gas step would misplace every later time.
  const auto r = runRiser("run --restart " + dir.string() +
                          " --no-post --set run.end_time=8ms --set gas.time_step=5e-5s");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("gas.time_step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("must keep the gas time step"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(dir / "run.h5"), before);  // the run is untouched
}

// Issue #18 item 4: a restart that changes the parcel weight would mix weights (the inlet
// adds parcels of the new one), which DSMC collisions cannot conserve momentum with.
// The run's outputs count new bonds and re-collisions of bonded pairs only where bonds are
// tracked (issue #18 item 6), and a run's datasets are fixed at its start: a restart that
// switches tracking is refused by the key's name, in both directions.
TEST(Cli, RestartRejectsAChangedBondTracking) {
  const fs::path dir = fs::temp_directory_path() / "riser_restart_tracking";
  for (const char* enabled : {"true", "false"}) {
    const std::string other = std::string(enabled) == "true" ? "false" : "true";
    ASSERT_EQ(
        runRiser("run " + TINY + " --out " + dir.string() + " --overwrite --no-post --set run.end_time=4ms" +
                 " --set agglomeration.tracking.enabled=" + enabled + " --set run.parcel_snapshot_interval=2ms")
            .status,
        0);
    const auto r =
        runRiser("run --restart " + dir.string() +
                 " --no-post --set run.end_time=8ms --set agglomeration.tracking.enabled=" + other);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("agglomeration.tracking.enabled"), std::string::npos) << r.output;
  }
}

TEST(Cli, RestartRejectsAChangedParcelWeight) {
  const fs::path dir = fs::temp_directory_path() / "riser_restart_weight";
  ASSERT_EQ(runRiser("run " + TINY + " --out " + dir.string() +
                     " --overwrite --no-post --set run.end_time=4ms --set run.parcel_snapshot_interval=2ms")
                .status,
            0);
  const auto r = runRiser("run --restart " + dir.string() + " --no-post --set run.end_time=8ms --set particles.real_per_parcel=40");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("particles.real_per_parcel"), std::string::npos) << r.output;
}

TEST(Cli, SigtermWritesACheckpointAndTheRunContinues) {
  const fs::path dir = fs::temp_directory_path() / "riser_sigterm";
  fs::remove_all(dir);
  const std::string cmd = std::string(RISER_BINARY) + " run " + TINY + " --out " + dir.string() +
                          " --no-post --set run.end_time=100 --set run.checkpoint_interval=5ms > " +
                          (fs::temp_directory_path() / "riser_sigterm.log").string() + " 2>&1 & echo $!";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(std::fscanf(pipe, "%d", &pid), 1);
  ::pclose(pipe);
  // Wait for the first periodic checkpoint, then stop the run.
  for (int k = 0; k < 600 && !fs::exists(dir / "checkpoint.h5"); ++k) ::usleep(50000);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5"));
  ::usleep(200000);
  ::kill(pid, SIGTERM);
  for (int k = 0; k < 600 && !fs::exists(dir / "run.h5"); ++k) ::usleep(50000);
  ASSERT_TRUE(fs::exists(dir / "run.h5"));  // finalised, not left as .partial
  ::usleep(200000);
  double stopped_at = 0.0;
  {
    riser::core::h5::File f((dir / "run.h5").string(), riser::core::h5::Mode::Read);
    EXPECT_EQ(riser::core::h5::stringAttribute(f.id(), ".", "status"), "interrupted");
    stopped_at = riser::core::h5::readArray(f.id(), "time_series/time").data.back();
  }
  const auto status = runRiser("status " + dir.string());
  EXPECT_NE(status.output.find(": interrupted: stopped by a signal"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("riser run --restart " + dir.string()), std::string::npos) << status.output;
  EXPECT_GT(stopped_at, 0.0);
  const auto r = runRiser("run --restart " + dir.string() +
                          " --no-post --set run.end_time=" + std::to_string(stopped_at + 0.005));
  EXPECT_EQ(r.status, 0) << r.output;
  riser::core::h5::File f((dir / "run.h5").string(), riser::core::h5::Mode::Read);
  EXPECT_EQ(riser::core::h5::stringAttribute(f.id(), ".", "status"), "completed");
  const auto t = riser::core::h5::readArray(f.id(), "time_series/time").data;
  EXPECT_NEAR(t.back(), stopped_at + 0.005, 1e-9);
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]);  // no duplicated samples
}

// Issue 25: `riser post` and `riser status` on a run while it runs, after it was killed
// (SIGKILL: no status recorded, and HDF5's superblock still says the file is open for
// writing), and after its restart, which is bit-identical to a run that was never stopped.
TEST(Cli, PostAndStatusFollowARunThatIsKilledAndRestarted) {
  namespace h5 = riser::core::h5;
  const fs::path full = fs::temp_directory_path() / "riser_watch_full";
  const fs::path dir = fs::temp_directory_path() / "riser_watch_killed";
  fs::remove_all(dir);
  const std::string sets = " --no-post --threads 1 --set run.checkpoint_interval=5ms";
  const int pid = startRiser("run " + TINY + " --out " + dir.string() + sets + " --set run.end_time=100",
                             fs::temp_directory_path() / "riser_watch_killed.log");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(waitUntil([&] {
    return fs::exists(dir / "checkpoint.h5") &&
           slurp(dir / "run.log").find("progress: ") != std::string::npos;
  }));
  const auto post = runRiser("post " + dir.string() + " --no-figures");
  EXPECT_EQ(post.status, 0) << post.output;
  EXPECT_NE(post.output.find("run still in progress, up to t = "), std::string::npos) << post.output;
  const auto running = runRiser("status " + dir.string());
  EXPECT_EQ(running.status, 0) << running.output;
  for (const std::string& s : std::vector<std::string>{": running (process " + std::to_string(pid) + ")",
                                                       "simulated time: t = ", "of 100 s", "parcels: ", "ETA",
                                                       "last progress line"}) {
    EXPECT_NE(running.output.find(s), std::string::npos) << s << " in\n" << running.output;
  }
  ::kill(pid, SIGKILL);
  ASSERT_TRUE(
      waitUntil([&] { return !riser::core::RunLock::holder(dir).has_value(); }));  // the kernel drops it
  ASSERT_TRUE(fs::exists(dir / "run.h5.partial"));
  const auto killed = runRiser("status " + dir.string());
  EXPECT_EQ(killed.status, 0) << killed.output;
  EXPECT_NE(killed.output.find("stopped without finishing"), std::string::npos) << killed.output;
  EXPECT_NE(killed.output.find("riser run --restart " + dir.string()), std::string::npos) << killed.output;
  const auto post_killed = runRiser("post " + dir.string() + " --no-figures");
  EXPECT_EQ(post_killed.status, 0) << post_killed.output;
  EXPECT_NE(post_killed.output.find("run did not complete (status running), up to t = "), std::string::npos)
      << post_killed.output;
  // Restarted from its last checkpoint to 12 ms beyond it, it equals a run to that time.
  double checkpoint = 0.0;
  {
    h5::File f((dir / "checkpoint.h5").string(), h5::Mode::Read);
    checkpoint = h5::numberAttribute(f.id(), ".", "time");
  }
  const std::string end = fmt::format(" --set run.end_time={:.4f}", checkpoint + 0.012);
  ASSERT_EQ(runRiser("run --restart " + dir.string() + " --no-post" + end).status, 0);
  ASSERT_EQ(runRiser("run " + TINY + " --out " + full.string() + " --overwrite" + sets + end).status, 0);
  expectSameDatasets(full / "run.h5", dir / "run.h5", "time_series");
  expectSameDatasets(full / "run.h5", dir / "run.h5", "fields");
  h5::File f((full / "run.h5").string(), h5::Mode::Read);
  for (const auto& name : h5::members(f.id(), "parcels")) {
    if (name.starts_with("frame_")) expectSameDatasets(full / "run.h5", dir / "run.h5", "parcels/" + name);
  }
  const auto done = runRiser("status " + dir.string());
  EXPECT_NE(done.output.find(": completed"), std::string::npos) << done.output;
  EXPECT_NE(done.output.find("(whole run)"), std::string::npos) << done.output;
}
