/// \file The `riser` command line. Exit status: 0 success, 2 bad input (a configuration, or a
/// file or directory riser cannot use: core::BadFile), 1 failed run.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/Commands.hpp"
#include "core/Config.hpp"
#include "core/FileErrors.hpp"

namespace {
/// OpenMP threads that spin at barriers steal the cores of everything else running on the
/// machine (other sweep cases, a build): measured 4x slower on a loaded 2-core machine, 80 %
/// of the time in libgomp. libgomp reads OMP_WAIT_POLICY once, before main, so when the user
/// has not chosen a policy the program re-executes itself with `passive` (threads sleep at
/// barriers; about 2 % slower on an idle machine). Set OMP_WAIT_POLICY=active to opt out.
void sleepAtBarriersUnlessChosen(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run with the default
}
}  // namespace

int main(int argc, char** argv) {
  sleepAtBarriersUnlessChosen(argv);
  // At a file-size limit (ulimit -f) the kernel kills a writer with SIGXFSZ unless it ignores
  // it; ignored, the write fails with EFBIG, and the run stops as failed with a message,
  // keeping its files readable (core/SpaceReserve.hpp) instead of dying mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  using namespace riser::app;
  CLI::App cli{"riser-dsmc: Euler–Lagrange DSMC simulation of cohesive micro-particles in a riser"};
  cli.set_version_flag("--version", std::string("riser-dsmc ") + RISER_VERSION);
  cli.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = cli.add_subcommand("run", "Run a simulation from a YAML configuration");
  run_cmd->add_option("config", run.config, "YAML configuration file (not needed with --restart)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out, "run directory (default runs/<config name>)");
  run_cmd->add_option("--set", run.overrides, "override a key: path.to.key=value (repeatable)");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: run.threads, 0 = all cores)");
  run_cmd->add_option("--restart", run.restart,
                      "continue the stopped run in this directory from its checkpoint");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace an existing run in the output directory");
  run_cmd->add_flag("--no-post", run.no_post, "skip the post-processing at the end");

  ConfigOptions config;
  auto* config_cmd = cli.add_subcommand("config", "Print the resolved configuration and derived quantities");
  config_cmd->add_option("config", config.config, "YAML configuration file")
      ->required()
      ->check(CLI::ExistingFile);
  config_cmd->add_option("--set", config.overrides, "override a key: path.to.key=value (repeatable)");
  config_cmd->add_flag("--reference", config.reference, "print the Markdown reference of every key instead");

  PostCliOptions post;
  auto* post_cmd = cli.add_subcommand("post", "Post-process a run directory (finished, running or crashed)");
  post_cmd->add_option("run_dir", post.run_dir, "run directory")->required()->check(CLI::ExistingDirectory);
  post_cmd->add_option("--sigma-factor,-n", post.sigma_factor, "agglomerate threshold: mean + n sigma");
  post_cmd->add_option("--window", post.window, "averaging window t0 t1 in s")->expected(2);
  post_cmd->add_flag("--no-figures", post.no_figures, "skip the PNG figures");

  StatusOptions status;
  auto* status_cmd = cli.add_subcommand(
      "status", "How far a run has got: time, wall time, ETA, parcels, last progress line");
  status_cmd
      ->add_option("run_dir", status.run_dir,
                   "run directory (running, finished, failed, interrupted or killed)")
      ->required()
      ->check(CLI::ExistingDirectory);

  SweepOptions sweep;
  auto* sweep_cmd = cli.add_subcommand("sweep", "Run a parameter sweep");
  sweep_cmd->add_option("sweep", sweep.file, "sweep YAML file")->required()->check(CLI::ExistingFile);
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "cases run at once (cases x threads <= cores)");
  sweep_cmd->add_flag("--resume", sweep.resume, "skip finished cases, continue interrupted ones");
  sweep_cmd->add_flag("--dry-run", sweep.dry_run, "list the cases and their directories, write nothing");
  sweep_cmd->add_option("--emit-slurm", sweep.slurm_script, "write a Slurm job-array script to this file");
  sweep_cmd->add_option("--set", sweep.overrides,
                        "override a key of every case: path.to.key=value (repeatable)");
  sweep_cmd->add_option("--out", sweep.out, "sweep directory (replaces the file's output:)");
  sweep_cmd->add_option("--case", sweep.case_index, "run only case K (what each Slurm array task does)");
  sweep_cmd->add_option("--threads", sweep.threads, "with --case: OpenMP threads of the case");

  VerifyOptions verify;
  auto* verify_cmd =
      cli.add_subcommand("verify", "Run verification cases against theory (inputs/verification/)");
  verify_cmd->add_option("names", verify.names, "cases to run (default: all)");
  verify_cmd->add_option("--set", verify.overrides, "override a key: path.to.key=value (repeatable)");
  verify_cmd->add_option("--inputs", verify.inputs, "directory of the case files");
  verify_cmd->add_flag("--json", verify.json, "print the results as JSON");
  verify_cmd->add_flag("--list", verify.list, "list the cases");

  HamakerOptions hamaker;
  auto* hamaker_cmd =
      cli.add_subcommand("hamaker", "Hamaker constant from Lifshitz theory (seed 000 Eq. 22)");
  hamaker_cmd
      ->add_option("--dielectric", hamaker.params.dielectric, "static dielectric constant of the particles")
      ->required();
  hamaker_cmd
      ->add_option("--refractive-index", hamaker.params.refractive_index, "refractive index of the particles")
      ->required();
  hamaker_cmd
      ->add_option("--absorption-frequency", hamaker.params.absorption_frequency,
                   "UV absorption frequency, Hz")
      ->required();
  hamaker_cmd->add_option("--temperature", hamaker.params.temperature, "temperature, K")
      ->capture_default_str();
  hamaker_cmd
      ->add_option("--medium-dielectric", hamaker.params.medium_dielectric,
                   "dielectric constant of the medium")
      ->capture_default_str();
  hamaker_cmd
      ->add_option("--medium-refractive-index", hamaker.params.medium_refractive_index,
                   "refractive index of the medium")
      ->capture_default_str();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : EXIT_BAD_INPUT;
  }

  if (*run_cmd && run.config.empty() && run.restart.empty()) {
    std::fprintf(stderr, "error: riser run needs CONFIG (or --restart RUN_DIR)\n");
    return EXIT_BAD_INPUT;
  }
  try {
    if (*run_cmd) return commandRun(run);
    if (*config_cmd) return commandConfig(config);
    if (*post_cmd) return commandPost(post);
    if (*status_cmd) return commandStatus(status);
    if (*sweep_cmd) return commandSweep(sweep);
    if (*hamaker_cmd) return commandHamaker(hamaker);
    if (*verify_cmd) return commandVerify(verify);
  } catch (const riser::core::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return EXIT_BAD_INPUT;
  } catch (const riser::core::BadFile& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return EXIT_BAD_INPUT;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return EXIT_RUN_FAILED;
  }
  return EXIT_BAD_INPUT;
}
