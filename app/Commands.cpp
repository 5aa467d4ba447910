#include "app/Commands.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include <omp.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>

#include "agglomeration/Hamaker.hpp"
#include "app/Case.hpp"
#include "app/CaseEstimates.hpp"
#include "app/Simulation.hpp"
#include "app/Sweep.hpp"
#include "core/FileErrors.hpp"
#include "core/RunOutput.hpp"
#include "dsmc/DsmcStep.hpp"
#include "postproc/RunPost.hpp"
#include "postproc/RunState.hpp"

namespace riser::app {
namespace fs = std::filesystem;

std::string selfExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("riser") : self.string();
}

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

std::shared_ptr<spdlog::logger> runLogger(const fs::path& dir) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "run.log").string(), true);
  auto log = std::make_shared<spdlog::logger>("riser", spdlog::sinks_init_list{console, file});
  log->set_pattern("[%Y-%m-%d %H:%M:%S] [%l] %v");
  log->flush_on(spdlog::level::info);
  return log;
}

void writeRunAttributes(core::RunOutput& out, const Case& c) {
  const auto& p = c.particles;
  out.attributes("particles", {{"diameter", p.diameter},
                               {"density", p.density},
                               {"real_per_parcel", p.real_per_parcel},
                               {"restitution", p.restitution},
                               {"wall_restitution", p.wall_restitution},
                               {"time_step", p.time_step}});
  out.attributes(
      "gas", {{"density", c.gas.density}, {"viscosity", c.gas.viscosity}, {"time_step", c.gas.time_step}});
  // The g0 the collision rate contains, for the kinetic-theory comparison (seed 000 Eq. 19).
  out.textAttributes("collision", {{"radial_distribution", c.path->radialDistribution(c)}});
}

/// Where this invocation's wall time went: the parts of the gas step, and the DSMC stages.
nlohmann::json wallTimeJson(const WallTimes& w, const Simulation& sim) {
  nlohmann::json j = {
      {"particles", w.particles}, {"coupling", w.coupling}, {"gas", w.gas}, {"output", w.output}};
  for (const auto& [name, seconds] : sim.particles().stageTimes()) j["particle_stages"][name] = seconds;
  return j;
}

std::string wallTimeText(const WallTimes& w, const Simulation& sim) {
  std::string text = fmt::format("wall time by part: particles {:.1f} s", w.particles);
  const char* separator = " (";
  for (const auto& [name, seconds] : sim.particles().stageTimes()) {
    text += fmt::format("{}{} {:.1f}", separator, name, seconds);
    separator = ", ";
  }
  if (*separator == ',') text += ")";
  return text +
         fmt::format(", coupling {:.1f} s, gas {:.1f} s, output {:.1f} s", w.coupling, w.gas, w.output);
}

/// The SIMPLEC steps that did not converge: count, fraction, the first one (or null).
nlohmann::json gasConvergenceJson(const gas::ConvergenceMonitor& m) {
  nlohmann::json j = {{"steps", m.steps()},
                      {"nonconverged_steps", m.nonconverged()},
                      {"nonconverged_fraction", m.nonconvergedFraction()},
                      {"first_nonconverged", nullptr}};
  if (const auto& f = m.first()) {
    j["first_nonconverged"] = {{"step", f->step},
                               {"time_s", f->time},
                               {"iterations", f->iterations},
                               {"residual", f->residual},
                               {"momentum_residual", f->momentum_residual}};
  }
  return j;
}

/// Part `part` of the run's `collisions`, or null when there were none.
nlohmann::json fractionOf(std::uint64_t part, std::uint64_t collisions) {
  if (collisions == 0) return nullptr;
  return static_cast<double>(part) / static_cast<double>(collisions);
}

/// Why a run has no count of new bonds: DSMC without the bond graph.
constexpr const char* BONDS_NOT_COUNTED =
    "no bond graph (agglomeration.tracking.enabled: false), so a sticking collision cannot be told to make "
    "a new bond or to stick a bonded pair again; sticking_fraction counts both";

/// The collisions since the start of the run, with the sticking ones split into new bonds and
/// re-collisions of bonded pairs (issue #18 item 6). agglomerating_fraction is new bonds per
/// collision; it is null, not zero, where the split is not counted. From the particle phase's
/// counters, so a failed run reports them too.
void collisionJson(const particles::CollisionCounts& t, nlohmann::json& j) {
  j["collisions"] = t.total_collisions;
  j["sticking_collisions"] = t.total_sticking;
  j["sticking_fraction"] = fractionOf(t.total_sticking, t.total_collisions);
  j["bonds_counted"] = t.bonds_counted;
  if (t.bonds_counted) {
    j["new_bond_collisions"] = t.total_new_bonds;
    j["bonded_recollisions"] = t.total_bonded_recollisions;
    j["agglomerating_fraction"] = fractionOf(t.total_new_bonds, t.total_collisions);
    j["bonded_recollision_fraction"] = fractionOf(t.total_bonded_recollisions, t.total_collisions);
  } else {
    for (const char* key : {"new_bond_collisions", "bonded_recollisions", "agglomerating_fraction",
                            "bonded_recollision_fraction"})
      j[key] = nullptr;
    j["bonds_not_counted"] = BONDS_NOT_COUNTED;
  }
}

/// The same for run.log.
std::string collisionText(const particles::CollisionCounts& t) {
  const auto share = [&](std::uint64_t part) {
    const double n = static_cast<double>(t.total_collisions);
    return t.total_collisions ? fmt::format("{:.4g}", static_cast<double>(part) / n) : std::string("-");
  };
  if (!t.bonds_counted) {
    return fmt::format(
        "{} collisions, {} sticking ({}); new bonds and re-collisions of bonded pairs not counted "
        "apart: {}",
        t.total_collisions, t.total_sticking, share(t.total_sticking), BONDS_NOT_COUNTED);
  }
  return fmt::format(
      "{} collisions: {} new bonds (agglomerating fraction {}), {} re-collisions of bonded pairs ({}); "
      "{} sticking in all",
      t.total_collisions, t.total_new_bonds, share(t.total_new_bonds), t.total_bonded_recollisions,
      share(t.total_bonded_recollisions), t.total_sticking);
}

nlohmann::json summaryJson(const Case& c, const CaseEstimates& d, const RunTotals& t, const Simulation& sim,
                           const std::string& status, const std::string& message = "") {
  const auto& b = sim.balance();
  nlohmann::json j;
  j["status"] = status;
  if (!message.empty()) j["status_message"] = message;
  j["simulated_time_s"] = t.simulated_time;
  j["wall_time_s"] = t.wall_time;
  j["gas_steps"] = t.gas_steps;
  j["particle_steps"] = t.particle_steps;
  j["parcel_steps"] = t.parcel_steps;
  j["parcel_steps_per_second"] = t.parcel_steps_per_second;
  j["threads"] = omp_get_max_threads();
  j["parcels_final"] = sim.parcels().size();
  j["parcels_initial"] = b.initial;
  j["parcels_injected"] = b.injected;
  j["parcels_exited"] = b.exited_top + b.exited_bottom;
  j["particle_balance_error"] =
      static_cast<double>(b.expectedResident()) - static_cast<double>(sim.parcels().size());
  collisionJson(sim.particles().counters(), j);
  j["mean_solids_fraction"] = t.mean_solids_fraction;
  j["gas_convergence"] = gasConvergenceJson(sim.gasConvergence());
  j["wall_time_by_part_s"] = wallTimeJson(t.times, sim);
  for (const auto& line : d.lines()) j["derived"][line.name] = line.value;
  j["bond_number"] = d.bond_number;
  j["agglomerate_number"] = d.agglomerate_number;  // seed 004 Eqs. (2), (16)
  j["agglomerate_number_eq14"] = d.agglomerate_number_eq14;
  j["critical_velocity"] = d.critical_velocity_energy;  // seed 004 Eq. (2), the v_crit of Ag
  j["critical_velocity_eq14"] = d.critical_velocity_eq14;
  j["config"] = c.source;
  return j;
}

/// The output of the run in `dir`, reopened to continue it from a checkpoint: a run.h5 that
/// HDF5 cannot open (truncated, damaged) cannot be continued and is bad input.
std::unique_ptr<core::RunOutput> reopenRun(const fs::path& dir, const core::Grid& grid,
                                           const core::ResumePoint& at) {
  try {
    return std::make_unique<core::RunOutput>(dir, grid, at);
  } catch (const core::h5::Error& e) {
    throw core::BadFile(fmt::format("the run in {} cannot be continued: {}", dir.string(), e.what()));
  }
}

}  // namespace

int commandRun(const RunOptions& options) {
  if (options.restart.empty() && isVerificationCase(options.config)) return runVerificationCase(options);
  // A restart continues RUN_DIR from its checkpoint with the configuration the run resolved
  // (config.yaml), plus any --set (e.g. a later run.end_time).
  const bool restart = !options.restart.empty();
  const fs::path dir = restart               ? fs::path(options.restart)
                       : options.out.empty() ? fs::path("runs") / fs::path(options.config).stem()
                                             : fs::path(options.out);
  if (restart && !fs::exists(dir / "checkpoint.h5")) {
    throw core::ConfigError(fmt::format("--restart {}: no checkpoint.h5 there", dir.string()));
  }
  Case c = Case::load(restart ? (dir / "config.yaml").string() : options.config, options.overrides);
  core::prepareOutputDirectory(dir);
  const int threads = options.threads.value_or(c.run.threads);
  if (threads > 0) omp_set_num_threads(threads);
  const CaseEstimates derived = CaseEstimates::of(c);
  Simulation sim(c);
  std::unique_ptr<core::RunOutput> out;
  if (restart) {
    const core::ResumePoint at = sim.loadCheckpoint((dir / "checkpoint.h5").string());
    out = reopenRun(dir, c.grid, at);
  } else {
    out = std::make_unique<core::RunOutput>(dir, c.grid, options.overwrite);
    fs::remove(dir / "checkpoint.h5");
  }
  auto log = runLogger(dir);
  spdlog::set_default_logger(log);  // the modules' warnings (DSMC load, SIMPLEC) go to run.log too
  out->writeConfig(c.config.resolvedYaml(), c.config.sourceText(), c.source);
  writeRunAttributes(*out, c);
  log->info("riser-dsmc {}: {} -> {}{}", RISER_VERSION, c.source, dir.string(),
            restart ? fmt::format(" (restarted at t = {:.6g} s)", sim.time()) : "");
  log->info(
      "grid {} x {} ({} x {} m, depth {:.3g} m), gas {} dt {:.3g} s, particles dt {:.3g} s ({} sub-steps), "
      "{} threads, end {:.4g} s",
      c.grid.nx, c.grid.ny, c.grid.width, c.grid.height, c.grid.depth, c.gas_model, c.gas.time_step,
      c.particles.time_step, c.substeps(), omp_get_max_threads(), c.run.end_time);
  for (const auto& line : derived.lines()) log->info("  {} = {}", line.name, line.text());
  if (const std::string note = sim.gasSetupNote(); !note.empty()) log->info("gas: {}", note);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  core::Progress progress(stderr, sim.time(), c.run.end_time);
  // run.log gets the progress line too, for `riser status`: a logger on its file sink
  // alone (the last of runLogger's), since the terminal has its own line.
  auto progress_log = std::make_shared<spdlog::logger>("riser.progress", log->sinks().back());
  progress_log->flush_on(spdlog::level::info);
  progress.logTo([progress_log](const std::string& line) { progress_log->info("progress: {}", line); });
  RunTotals totals;
  std::string status = "completed";
  // A run that cannot go on: the reason goes to run.log, to run.h5's status and to
  // summary.json, each as far as the disk still takes them.
  auto stopFailed = [&](const std::string& reason, bool can_continue) {
    log->error("run stopped: {}", reason);
    if (const std::string s = sim.gasConvergence().summary(); !s.empty()) log->warn("{}", s);
    try {
      out->finish(core::RunStatus::Failed, reason);
      core::writeFileAtomically(dir / "summary.json",
                                summaryJson(c, derived, totals, sim, "failed", reason).dump(2) + "\n");
    } catch (const core::WriteError& e) {
      log->error("{}", e.what());
    }
    if (out->damaged()) {
      log->error("{} is left as the failed write left it; no run.h5 was made from it",
                 out->h5Path().string());
    } else {
      log->error("everything up to the last sample is kept in {}", out->h5Path().string());
    }
    if (can_continue && fs::exists(dir / "checkpoint.h5")) {
      log->error("once there is room, continue from the last checkpoint: riser run --restart {}",
                 dir.string());
    }
    return EXIT_RUN_FAILED;
  };
  try {
    totals = sim.run(*out, &progress, g_stop, (dir / "checkpoint.h5").string());
    if (g_stop.load()) status = "interrupted";
    out->finish(status == "completed" ? core::RunStatus::Completed : core::RunStatus::Interrupted,
                status == "completed"
                    ? ""
                    : "stopped by a signal; continue with riser run --restart " + dir.string());
    core::writeFileAtomically(dir / "summary.json",
                              summaryJson(c, derived, totals, sim, status).dump(2) + "\n");
  } catch (const BlowUp& e) {
    return stopFailed(e.what(), false);
  } catch (const core::WriteError& e) {
    return stopFailed(e.what(), true);
  }
  log->info("{}: t = {:.4g} s reached in {:.1f} s wall, {:.3g} parcel-steps/s, {}", status,
            totals.simulated_time, totals.wall_time, totals.parcel_steps_per_second,
            collisionText(sim.particles().counters()));
  log->info("{}", wallTimeText(totals.times, sim));
  if (const std::string s = sim.gasConvergence().summary(); !s.empty()) log->warn("{}", s);
  if (status != "completed") {
    log->info("checkpoint written; continue with: riser run --restart {}", dir.string());
    return EXIT_RUN_FAILED;
  }
  if (c.run.post && !options.no_post) {
    const auto summary = postproc::runPost(dir.string(), c.post);
    log->info("post-processing: {} analyses, {} files in {}{}", summary.analyses.size(), summary.files.size(),
              summary.output_dir, summary.figures ? " (with figures)" : " (figures skipped)");
    for (const auto& note : summary.notes) log->info("  note: {}", note);
  }
  std::printf("results: %s\n", dir.c_str());
  return EXIT_OK;
}

int commandConfig(const ConfigOptions& options) {
  Case c = Case::load(options.config, options.overrides);
  if (options.reference) {
    std::fputs(c.config.reference().c_str(), stdout);
    return EXIT_OK;
  }
  std::printf("# Resolved configuration of %s (SI units; '# default' marks values not in the file)\n",
              c.source.c_str());
  std::fputs(c.config.resolvedYaml().c_str(), stdout);
  std::printf("\n# Derived quantities\nderived:\n");
  for (const auto& line : CaseEstimates::of(c).lines())
    std::printf("  %s: %s\n", line.name.c_str(), line.text().c_str());
  return EXIT_OK;
}

int commandHamaker(const HamakerOptions& options) {
  const auto& p = options.params;
  if (!(p.dielectric >= 1.0 && p.refractive_index >= 1.0 && p.absorption_frequency > 0 &&
        p.temperature > 0)) {
    std::fprintf(stderr,
                 "error: need dielectric >= 1, refractive index >= 1, absorption frequency > 0 Hz, "
                 "temperature > 0 K\n");
    return EXIT_BAD_INPUT;
  }
  const double zero = agglomeration::lifshitzZeroFrequencyTerm(p);
  const double dispersion = agglomeration::lifshitzDispersionTerm(p);
  std::printf("Hamaker constant (seed 000 Eq. 22, Planck's h): %.4g J\n", agglomeration::lifshitzHamaker(p));
  std::printf("  zero-frequency (Keesom + Debye) term: %.4g J\n", zero);
  std::printf("  dispersion (London) term:              %.4g J\n", dispersion);
  return EXIT_OK;
}

int commandPost(const PostCliOptions& options) {
  postproc::PostOptions post;
  if (options.sigma_factor) post.sigma_factor = *options.sigma_factor;
  if (options.window.size() == 2) {
    post.window_start = options.window[0];
    post.window_end = options.window[1];
  }
  post.figures = !options.no_figures;
  const auto summary = postproc::runPost(options.run_dir, post);
  if (summary.in_progress) {
    std::printf("run still in progress, up to t = %.6g s of %.6g s: post-processed what was written so far\n",
                summary.read_until, summary.end_time);
  } else if (summary.incomplete_run) {
    std::printf("run did not complete (status %s), up to t = %.6g s of %.6g s\n", summary.run_status.c_str(),
                summary.read_until, summary.end_time);
  }
  std::printf("post-processed %s (status %s%s), window %.4g .. %.4g s, %zu frames, %zu parcel snapshots\n",
              summary.input.c_str(), summary.run_status.c_str(), summary.incomplete_run ? ", incomplete" : "",
              summary.t0, summary.t1, summary.frames, summary.parcel_snapshots);
  for (const auto& note : summary.notes) std::printf("  note: %s\n", note.c_str());
  std::printf("results in %s (%zu files%s)\n", summary.output_dir.c_str(), summary.files.size(),
              summary.figures ? ", with figures" : ", no figures");
  return EXIT_OK;
}

int commandStatus(const StatusOptions& options) {
  const postproc::RunState state = postproc::inspectRun(options.run_dir);
  for (const auto& line : postproc::describe(state, options.run_dir)) std::printf("%s\n", line.c_str());
  return EXIT_OK;
}

int commandSweep(const SweepOptions& options) {
  SweepSpec spec = SweepSpec::load(options.file);
  spec.applyCommandLine(options.overrides, options.out);
  if (options.dry_run) {
    printSweepPlan(spec);
    return EXIT_OK;
  }
  if (!options.slurm_script.empty()) {
    writeSlurmScript(spec, options.slurm_script, selfExecutable());
    std::printf("wrote %s: a job array of %zu cases; submit with sbatch %s\n", options.slurm_script.c_str(),
                spec.cases.size(), options.slurm_script.c_str());
    return EXIT_OK;
  }
  if (options.case_index) return runSweepCase(spec, *options.case_index, selfExecutable(), options.threads);
  if (options.jobs < 1) {
    std::fprintf(stderr, "error: -j must be at least 1\n");
    return EXIT_BAD_INPUT;
  }
  const int failed = runSweep(spec, {options.jobs, options.resume, selfExecutable()});
  std::printf("sweep finished: %zu cases, %d failed; table in %s\n", spec.cases.size(), failed,
              (spec.output / "results.md").c_str());
  return failed == 0 ? EXIT_OK : EXIT_RUN_FAILED;
}

}  // namespace riser::app
