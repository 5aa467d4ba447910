#pragma once
/// \file Parameter sweeps: a base configuration, axes of values (Cartesian product) or an
/// explicit list of cases, and replicates; every case is a `riser run` in its own directory,
/// run N at a time, recorded in an atomically updated manifest, resumable.
///
/// Sweep file:
///   base: base_case.yaml            # relative to the sweep file
///   output: runs/my_sweep           # relative to the working directory
///   set: {run.end_time: 2 s}        # overrides for every case
///   axes:                           # Cartesian product, in this order
///     cohesion.hamaker: [1e-19, 1e-18]
///     particles.restitution: {from: 0.5, to: 0.8, num: 2}   # or log: true
///   cases: [{particles.diameter: 2 um}]   # explicit cases instead of (or besides) axes
///   replicates: 1                   # run.seed = seed + k for k = 0..replicates-1
///   threads_per_case: 0             # 0: cores / jobs

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace riser::app {

/// One case: its stable name and the overrides that make it.
struct SweepCase {
  std::string name;
  std::vector<std::pair<std::string, std::string>> overrides;  ///< swept key -> value, in axis order
};

struct SweepSpec {
  std::filesystem::path file;
  std::filesystem::path base;
  std::filesystem::path output;
  std::vector<std::pair<std::string, std::string>> common;  ///< `set:` overrides
  std::vector<std::string> swept_keys;
  std::vector<SweepCase> cases;
  int threads_per_case = 0;

  /// Reads and validates the sweep file (ConfigError with line numbers on bad input).
  static SweepSpec load(const std::filesystem::path& file);
  /// Adds `--set key=value` overrides (for every case) and replaces the output directory
  /// when `out` is not empty. A Slurm script written afterwards carries both.
  void applyCommandLine(const std::vector<std::string>& overrides, const std::string& out);
};

/// Values of a range spec {from, to, num, log}: num values, linear or logarithmic, ends included.
std::vector<double> rangeValues(double from, double to, int num, bool log);

/// A case name made of `key=value` parts of the last key segments, safe as a directory name.
std::string caseName(const std::vector<std::pair<std::string, std::string>>& overrides);

struct SweepRunOptions {
  int jobs = 1;
  bool resume = false;
  std::string riser;  ///< path of the riser executable to run each case with
};

/// Runs (or resumes) the sweep; returns the number of failed cases.
int runSweep(const SweepSpec& spec, const SweepRunOptions& options);

/// Writes results.csv and results.md from the manifest and each case's summary.json.
void writeSweepTable(const SweepSpec& spec);

/// Prints the cases and their directories (writes nothing).
void printSweepPlan(const SweepSpec& spec);

/// Writes a Slurm job-array script that runs one case per array task through
/// `riser sweep FILE --case K`, sharing the same directories and manifest.
void writeSlurmScript(const SweepSpec& spec, const std::filesystem::path& script, const std::string& riser);

/// Runs case `index` alone (the body of one Slurm array task); returns its exit status.
int runSweepCase(const SweepSpec& spec, std::size_t index, const std::string& riser, int threads);

}  // namespace riser::app
