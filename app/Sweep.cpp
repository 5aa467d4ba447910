#include "app/Sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "agglomeration/DimensionlessGroups.hpp"
#include "core/Config.hpp"
#include "core/RunLock.hpp"
#include "core/RunOutput.hpp"
#include "postproc/Statistics.hpp"

namespace riser::app {
namespace fs = std::filesystem;
using nlohmann::json;

// ---- the sweep file ------------------------------------------------------------------

std::vector<double> rangeValues(double from, double to, int num, bool log) {
  std::vector<double> v;
  for (int k = 0; k < num; ++k) {
    const double f = num == 1 ? 0.0 : static_cast<double>(k) / (num - 1);
    v.push_back(log ? from * std::pow(to / from, f) : from + (to - from) * f);
  }
  return v;
}

std::string caseName(const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::string name;
  for (const auto& [key, value] : overrides) {
    if (!name.empty()) name += '_';
    name += key.substr(key.rfind('.') + 1) + '=' + value;
  }
  for (char& c : name) {
    if (c == '/' || c == ' ' || c == '\\' || c == ':' || c == '*' || c == '?') c = '-';
  }
  return name.empty() ? "case" : name;
}

namespace {

// Values of one axis: a list, or {from, to, num, log}.
std::vector<std::string> axisValues(const core::Node& axes, const std::string& key) {
  if (!axes.isMap(key)) return axes.scalars(key, "values of this key, one case each");
  const core::Node range = axes.child(key);
  const double from = range.number("from", {}, "first value");
  const double to = range.number("to", {}, "last value");
  const long num = range.integer("num", core::Range::closed(1, 10000), "number of values");
  const bool log = range.flag("log", false, "logarithmic spacing");
  if (log && !(from > 0 && to > 0)) range.fail("from", "a logarithmic range needs positive ends");
  std::vector<std::string> out;
  for (double v : rangeValues(from, to, static_cast<int>(num), log)) out.push_back(fmt::format("{:.6g}", v));
  return out;
}

std::vector<std::vector<std::pair<std::string, std::string>>> cartesian(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  std::vector<std::vector<std::pair<std::string, std::string>>> out{{}};
  for (const auto& [key, values] : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& partial : out) {
      for (const auto& v : values) {
        auto c = partial;
        c.emplace_back(key, v);
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

SweepSpec SweepSpec::load(const fs::path& file) {
  auto cfg = core::Config::fromFile(file.string());
  const core::Node root = cfg.root();
  SweepSpec spec;
  spec.file = fs::absolute(file);
  const std::string base = root.text("base", "", "base configuration, relative to the sweep file");
  if (base.empty()) root.fail("base", "required key is missing (the base configuration file)");
  spec.base = fs::absolute(file).parent_path() / base;
  if (!fs::exists(spec.base)) root.fail("base", "no such file: " + spec.base.string());
  spec.output = fs::absolute(root.text("output", "runs/" + file.stem().string(), "directory of the sweep"));
  spec.threads_per_case = static_cast<int>(root.integer("threads_per_case", 0L, core::Range::closed(0, 1024),
                                                        "OpenMP threads of each case (0: cores / jobs)"));
  const core::Node set = root.child("set");
  for (const auto& key : set.keys()) {
    const auto v = set.scalars(key, "override applied to every case");
    if (v.size() != 1) set.fail(key, "expected one value");
    spec.common.emplace_back(key, v.front());
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  const core::Node axes_node = root.child("axes");
  for (const auto& key : axes_node.keys()) {
    axes.emplace_back(key, axisValues(axes_node, key));
    if (axes.back().second.empty()) axes_node.fail(key, "an axis needs at least one value");
    spec.swept_keys.push_back(key);
  }
  std::vector<std::vector<std::pair<std::string, std::string>>> combos;
  if (!axes.empty()) combos = cartesian(axes);
  // Explicit cases: a list of maps key -> value, run besides the Cartesian product.
  for (const core::Node& item : root.items("cases")) {
    std::vector<std::pair<std::string, std::string>> combo;
    for (const auto& key : item.keys()) {
      const auto v = item.scalars(key, "value of this key in this case");
      if (v.size() != 1) item.fail(key, "expected one value");
      combo.emplace_back(key, v.front());
      if (std::find(spec.swept_keys.begin(), spec.swept_keys.end(), key) == spec.swept_keys.end()) {
        spec.swept_keys.push_back(key);
      }
    }
    combos.push_back(std::move(combo));
  }
  const long replicates = root.integer("replicates", 1L, core::Range::closed(1, 1000), "replicates with seeds seed + k");
  const long seed = root.integer("seed", 1L, core::Range::closed(0, 9.0e15), "seed of the first replicate");
  if (combos.empty()) combos.push_back({});  // no axes and no cases: the base case alone
  for (const auto& combo : combos) {
    for (long k = 0; k < replicates; ++k) {
      SweepCase c;
      c.overrides = combo;
      if (replicates > 1) c.overrides.emplace_back("run.seed", std::to_string(seed + k));
      c.name = caseName(c.overrides);
      spec.cases.push_back(std::move(c));
    }
  }
  if (replicates > 1) spec.swept_keys.push_back("run.seed");
  cfg.checkAllKeysUsed();
  return spec;
}

void SweepSpec::applyCommandLine(const std::vector<std::string>& overrides, const std::string& out) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw core::ConfigError("--set " + o + ": expected path.to.key=value");
    common.emplace_back(o.substr(0, eq), o.substr(eq + 1));
  }
  if (!out.empty()) output = fs::absolute(out);
}

namespace {

// The `set:` overrides of every case, as command-line text.
std::string commonArguments(const SweepSpec& spec) {
  std::string out;
  for (const auto& [k, v] : spec.common) out += fmt::format(" --set '{}={}'", k, v);
  return out;
}

}  // namespace

// ---- the manifest --------------------------------------------------------------------

namespace {

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

/// Serialises read-modify-write cycles of the manifest across processes (Slurm tasks).
class ManifestLock {
 public:
  explicit ManifestLock(const fs::path& dir) {
    m_fd = ::open((dir / "manifest.lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (m_fd >= 0) ::flock(m_fd, LOCK_EX);
  }
  ~ManifestLock() {
    if (m_fd >= 0) ::close(m_fd);
  }

 private:
  int m_fd = -1;
};

json readManifest(const fs::path& dir) {
  std::ifstream in(dir / "manifest.json");
  if (!in) return json::object();
  return json::parse(in);
}

void writeManifest(const fs::path& dir, const json& manifest) {
  core::writeFileAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
}

/// The manifest entry of every case, created as pending where missing.
json initialManifest(const SweepSpec& spec, json manifest) {
  manifest["sweep"] = spec.file.string();
  manifest["base"] = spec.base.string();
  json& cases = manifest["cases"];
  if (!cases.is_object()) cases = json::object();
  for (const auto& c : spec.cases) {
    if (cases.contains(c.name)) continue;
    json entry;
    entry["dir"] = (spec.output / c.name).string();
    entry["state"] = "pending";
    entry["overrides"] = json::object();
    for (const auto& [k, v] : c.overrides) entry["overrides"][k] = v;
    cases[c.name] = entry;
  }
  return manifest;
}

void updateCase(const SweepSpec& spec, const std::string& name, const json& fields) {
  ManifestLock lock(spec.output);
  json manifest = readManifest(spec.output);
  for (auto it = fields.begin(); it != fields.end(); ++it) manifest["cases"][name][it.key()] = it.value();
  writeManifest(spec.output, manifest);
}

/// The last non-empty line of a case's stderr, the error to record when it fails.
std::string lastErrorLine(const fs::path& dir) {
  std::ifstream in(dir / "stderr.log");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

std::vector<std::string> caseArguments(const SweepSpec& spec, const SweepCase& c, const std::string& riser,
                                       int threads, bool restart) {
  const fs::path dir = spec.output / c.name;
  std::vector<std::string> args{riser, "run", spec.base.string()};
  if (restart) {
    args.insert(args.end(), {"--restart", dir.string()});
  } else {
    args.insert(args.end(), {"--out", dir.string(), "--overwrite"});
  }
  for (const auto& [k, v] : spec.common) args.insert(args.end(), {"--set", k + "=" + v});
  for (const auto& [k, v] : c.overrides) args.insert(args.end(), {"--set", k + "=" + v});
  args.insert(args.end(), {"--threads", std::to_string(threads)});
  return args;
}

/// Starts one case as a child process (stdout/stderr to the case directory); it is
/// terminated if the sweep itself dies, so a killed sweep leaves no orphans.
pid_t startCase(const fs::path& dir, const std::vector<std::string>& args) {
  fs::create_directories(dir);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(1);
  const int out = ::open((dir / "stdout.log").c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  const int err = ::open((dir / "stderr.log").c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(err, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

/// Starts case `c` and records it as running; resumes from its checkpoint when `restart`.
pid_t launchCase(const SweepSpec& spec, const SweepCase& c, const std::string& riser, int threads, bool restart) {
  const pid_t pid = startCase(spec.output / c.name, caseArguments(spec, c, riser, threads, restart));
  updateCase(spec, c.name, {{"state", "running"}, {"started", nowIso()}, {"pid", pid}, {"restarted", restart}});
  return pid;
}

/// Records how case `c` ended (raw waitpid status); returns its exit code.
int recordCaseEnd(const SweepSpec& spec, const SweepCase& c, int status, std::chrono::steady_clock::time_point t0) {
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  updateCase(spec, c.name, {{"state", code == 0 ? "done" : "failed"}, {"exit_code", code}, {"finished", nowIso()},
                            {"wall_time_s", wall}, {"error", code == 0 ? "" : lastErrorLine(spec.output / c.name)}});
  return code;
}

/// Waits (up to a minute) for a riser still writing the case in `dir` to end. A sweep that
/// was killed sends its running cases SIGTERM, and they take a moment to write their
/// checkpoints; a sweep resumed at once would otherwise see its cases refused.
void awaitPreviousWriter(const fs::path& dir) {
  for (int k = 0; k < 600 && core::RunLock::holder(dir); ++k) {
    if (k == 0) std::fprintf(stdout, "sweep: waiting for the riser still writing %s to stop\n", dir.c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

bool caseCompleted(const fs::path& dir) { return fs::exists(dir / "run.h5") && fs::exists(dir / "summary.json"); }

int defaultThreads(const SweepSpec& spec, int jobs) {
  if (spec.threads_per_case > 0) return spec.threads_per_case;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, jobs));
}

}  // namespace

namespace {

/// Overlay figures across cases (scripts/sweep_plot.py), when Python with h5py is there.
void drawOverlay(const SweepSpec& spec) {
  const fs::path script = fs::path(RISER_SOURCE_DIR) / "scripts" / "sweep_plot.py";
  if (!fs::exists("/usr/bin/python3") || !fs::exists(script)) return;
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' > '{}' 2>&1", script.string(), spec.output.string(),
                                      (spec.output / "overlay.log").string());
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sweep: overlay figure failed, see overlay.log\n");
}

}  // namespace

// ---- running -------------------------------------------------------------------------

int runSweep(const SweepSpec& spec, const SweepRunOptions& options) {
  core::prepareOutputDirectory(spec.output);
  const core::RunLock lock(spec.output, core::LockScope::Sweep);  // before the manifest is touched
  {
    ManifestLock lock(spec.output);
    json previous = options.resume ? readManifest(spec.output) : json::object();
    writeManifest(spec.output, initialManifest(spec, previous));
  }
  const int threads = defaultThreads(spec, options.jobs);
  const json manifest = readManifest(spec.output);
  std::vector<const SweepCase*> todo;
  for (const auto& c : spec.cases) {
    const bool done = manifest["cases"][c.name]["state"] == "done" && caseCompleted(spec.output / c.name);
    if (!(options.resume && done)) todo.push_back(&c);
  }
  std::map<pid_t, std::pair<const SweepCase*, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, finished = 0;
  int failed = 0;
  const auto start = std::chrono::steady_clock::now();
  auto progress = [&] {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = finished ? wall / finished * (todo.size() - finished) : 0.0;
    std::fprintf(stdout, "sweep: %zu/%zu done, %zu running, %d failed, wall %.0f s, ETA %.0f s\n", finished,
                 todo.size(), running.size(), failed, wall, eta);
    std::fflush(stdout);
  };
  std::fprintf(stdout, "sweep: %zu cases (%zu to run), %d at a time, %d threads each, in %s\n", spec.cases.size(),
               todo.size(), options.jobs, threads, spec.output.c_str());
  std::fflush(stdout);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < options.jobs) {
      const SweepCase& c = *todo[next++];
      awaitPreviousWriter(spec.output / c.name);
      const bool restart = options.resume && fs::exists(spec.output / c.name / "checkpoint.h5");
      running[launchCase(spec, c, options.riser, threads, restart)] = {&c, std::chrono::steady_clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [c, t0] = it->second;
    running.erase(it);
    ++finished;
    if (recordCaseEnd(spec, *c, status, t0) != 0) ++failed;
    progress();
  }
  writeSweepTable(spec);
  drawOverlay(spec);
  return failed;
}

int runSweepCase(const SweepSpec& spec, std::size_t index, const std::string& riser, int threads) {
  if (index >= spec.cases.size()) throw std::runtime_error(fmt::format("case index {} out of range", index));
  core::prepareOutputDirectory(spec.output);
  const core::RunLock sweep_lock(spec.output, core::LockScope::SweepCase);
  {
    ManifestLock lock(spec.output);
    writeManifest(spec.output, initialManifest(spec, readManifest(spec.output)));
  }
  const SweepCase& c = spec.cases[index];
  const fs::path dir = spec.output / c.name;
  if (readManifest(spec.output)["cases"][c.name]["state"] == "done" && caseCompleted(dir)) return 0;
  awaitPreviousWriter(dir);
  const bool restart = fs::exists(dir / "checkpoint.h5");
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = launchCase(spec, c, riser, threads > 0 ? threads : defaultThreads(spec, 1), restart);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return recordCaseEnd(spec, c, status, t0);
}

namespace {

/// Numeric leaves of a JSON object as "prefix.section.key" -> value.
void flattenNumbers(const json& j, const std::string& prefix, std::map<std::string, double>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flattenNumbers(*it, key, out);
    else if (it->is_number()) out[key] = it->get<double>();
  }
}

json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return json::object();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json::object();
  }
}

// Headline columns of results.md, in this order, where the cases have them (the CSV has all).
const std::vector<std::string> HEADLINE = {
    "post.profiles.mean_solids_fraction", "post.agglomerates.r_over_d_0.025_mean_frequency_hz",
    "post.agglomerates.r_over_d_0.475_mean_frequency_hz",
    // beside each criterion statistic: counting noise alone and the excess over it (docs/postproc.md)
    "post.agglomerates.r_over_d_0.025_noise_mean_frequency_hz",
    "post.agglomerates.r_over_d_0.475_noise_mean_frequency_hz",
    "post.agglomerates.r_over_d_0.025_excess_mean_frequency_hz",
    "post.agglomerates.r_over_d_0.475_excess_mean_frequency_hz",
    "post.agglomerates.r_over_d_0.025_mean_time_fraction",
    "post.agglomerates.r_over_d_0.475_mean_time_fraction",
    "post.agglomerates.r_over_d_0.025_noise_mean_time_fraction",
    "post.agglomerates.r_over_d_0.475_noise_mean_time_fraction",
    "post.agglomerates.r_over_d_0.025_excess_mean_time_fraction",
    "post.agglomerates.r_over_d_0.475_excess_mean_time_fraction", "theta_centre", "theta_wall",
    "collision_ratio_dsmc_kt", "collision_ratio_dsmc_kt_subcell",
    // new bonds per collision, and the sticking collisions that only touched a bonded pair again
    "run.agglomerating_fraction", "run.bonded_recollision_fraction", "run.sticking_fraction",
    "post.agglomerates.agglomeration_rate", "run.bond_number", "run.agglomerate_number", "run.wall_time_s"};

/// Columns computed from others: granular temperature at the centre and wall probes
/// (seed 000 Eq. 18 from the fitted sigmas) and the DSMC / kinetic-theory collision ratio.
void addDerivedColumns(std::map<std::string, double>& row) {
  auto has = [&](const std::string& k) { return row.count(k) > 0; };
  for (const auto& [probe, name] : {std::pair{"probe0", "theta_centre"}, {"probe1", "theta_wall"}}) {
    const std::string ax = std::string("post.velocity.") + probe + "_axial_sigma";
    const std::string lat = std::string("post.velocity.") + probe + "_lateral_sigma";
    if (has(ax) && has(lat)) row[name] = postproc::temperatureEq18(row[lat] * row[lat], row[ax] * row[ax]);
  }
  if (has("post.collisions.dsmc_rate_per_particle") && has("post.collisions.kt_rate_per_particle")) {
    row["collision_ratio_dsmc_kt"] = row["post.collisions.dsmc_rate_per_particle"] / row["post.collisions.kt_rate_per_particle"];
    if (has("post.collisions.kt_rate_per_particle_subcell")) {
      row["collision_ratio_dsmc_kt_subcell"] =
          row["post.collisions.dsmc_rate_per_particle"] / row["post.collisions.kt_rate_per_particle_subcell"];
    }
  }
}

}  // namespace

/// A run written before issue #18 stored Eq. (14)'s v_cr^2/(3 U_t^2) as agglomerate_number; its
/// summary.json has v_crit and U_t among the derived values, so seed 004's Ag is recomputed.
void upgradeAgglomerateNumber(std::map<std::string, double>& row) {
  const auto ag = row.find("run.agglomerate_number"), v = row.find("run.derived.critical_velocity_energy"),
             ut = row.find("run.derived.terminal_velocity");
  if (row.count("run.agglomerate_number_eq14") || ag == row.end() || v == row.end() || ut == row.end())
    return;
  row["run.agglomerate_number_eq14"] = ag->second;
  ag->second = agglomeration::agglomerateNumber(v->second, ut->second * ut->second);  // seed 004 Eq. (16)
}

namespace {

/// A run written before issue #18 item 6 counted every sticking collision as agglomerating,
/// re-collisions of bonded pairs included; its summary.json has agglomerating_collisions and no
/// new_bond_collisions. Its counts are sticking counts, and its new bonds are unknown.
void upgradeCollisionCounts(std::map<std::string, double>& row) {
  const auto old = row.find("run.agglomerating_collisions");
  if (old == row.end() || row.count("run.new_bond_collisions")) return;
  row["run.sticking_collisions"] = old->second;
  row.erase(old);
  if (const auto f = row.find("run.agglomerating_fraction"); f != row.end()) {
    row["run.sticking_fraction"] = f->second;
    row.erase(f);
  }
}

}  // namespace

void writeSweepTable(const SweepSpec& spec) {
  const json manifest = readManifest(spec.output);
  std::vector<std::map<std::string, double>> rows;
  std::vector<std::string> columns;
  for (const auto& c : spec.cases) {
    std::map<std::string, double> row;
    const fs::path dir = spec.output / c.name;
    flattenNumbers(readJson(dir / "summary.json"), "run", row);
    upgradeAgglomerateNumber(row);
    upgradeCollisionCounts(row);
    flattenNumbers(readJson(dir / "post" / "summary.json"), "post", row);
    addDerivedColumns(row);
    for (const auto& [k, v] : row) {
      if (std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
    }
    rows.push_back(std::move(row));
  }
  std::sort(columns.begin(), columns.end());
  auto cell = [](const std::map<std::string, double>& row, const std::string& k) {
    const auto it = row.find(k);
    return it == row.end() ? std::string() : fmt::format("{:.4g}", it->second);
  };
  auto state = [&](const SweepCase& c) {
    const auto& e = manifest["cases"][c.name];
    return e.contains("state") ? e["state"].get<std::string>() : std::string("pending");
  };
  std::string csv = "case,state";
  for (const auto& k : spec.swept_keys) csv += "," + k;
  for (const auto& k : columns) csv += "," + k;
  csv += "\n";
  std::string md = "| case | state |";
  std::string rule = "|---|---|";
  std::vector<std::string> headline;
  for (const auto& k : spec.swept_keys) { md += " " + k + " |"; rule += "---|"; }
  for (const auto& k : HEADLINE) {
    if (std::find(columns.begin(), columns.end(), k) != columns.end()) {
      headline.push_back(k);
      md += " " + k + " |";
      rule += "---|";
    }
  }
  md += "\n" + rule + "\n";
  for (std::size_t r = 0; r < spec.cases.size(); ++r) {
    const SweepCase& c = spec.cases[r];
    std::map<std::string, std::string> inputs(c.overrides.begin(), c.overrides.end());
    csv += fmt::format("{},{}", c.name, state(c));
    md += fmt::format("| {} | {} |", c.name, state(c));
    for (const auto& k : spec.swept_keys) {
      csv += fmt::format(",{}", inputs[k]);
      md += fmt::format(" {} |", inputs[k]);
    }
    for (const auto& k : columns) csv += fmt::format(",{}", cell(rows[r], k));
    for (const auto& k : headline) md += fmt::format(" {} |", cell(rows[r], k));
    csv += "\n";
    md += "\n";
  }
  core::writeFileAtomically(spec.output / "results.csv", csv);
  core::writeFileAtomically(spec.output / "results.md", md);
}

void printSweepPlan(const SweepSpec& spec) {
  std::printf("sweep %s: base %s, %zu cases, output %s\n", spec.file.c_str(), spec.base.c_str(), spec.cases.size(),
              spec.output.c_str());
  if (!spec.common.empty()) std::printf("  every case:%s\n", commonArguments(spec).c_str());
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    const auto& c = spec.cases[k];
    std::string sets;
    for (const auto& [key, v] : c.overrides) sets += " --set " + key + "=" + v;
    std::printf("  [%zu] %s -> %s%s\n", k, c.name.c_str(), (spec.output / c.name).c_str(), sets.c_str());
  }
}

void writeSlurmScript(const SweepSpec& spec, const fs::path& script, const std::string& riser) {
  const std::string text = fmt::format(
      "#!/bin/bash\n"
      "# Slurm job array for the sweep {0}: one case per array task.\n"
      "# Submit with: sbatch {1}\n"
      "# Each task runs `riser sweep {0} --case $SLURM_ARRAY_TASK_ID`, which uses the same case\n"
      "# directories and manifest as a local run, so `riser sweep {0} --resume` works afterwards.\n"
      "#SBATCH --job-name=riser-sweep\n"
      "#SBATCH --array=0-{2}\n"
      "#SBATCH --cpus-per-task={3}\n"
      "#SBATCH --output={4}/slurm-%A_%a.out\n"
      "#SBATCH --time=24:00:00\n"
      "set -euo pipefail\n"
      "export OMP_NUM_THREADS=${{SLURM_CPUS_PER_TASK:-1}}\n"
      "exec \"{5}\" sweep \"{0}\" --out \"{4}\"{6} --case \"$SLURM_ARRAY_TASK_ID\" --threads \"$OMP_NUM_THREADS\"\n",
      spec.file.string(), script.string(), spec.cases.size() - 1, std::max(1, spec.threads_per_case),
      spec.output.string(), riser, commonArguments(spec));
  fs::create_directories(fs::absolute(script).parent_path());
  // Slurm opens --output before the task runs, so the directory must exist at submission
  // (found by the localhost Slurm test: tasks died with "Could not open stdout file").
  fs::create_directories(spec.output);
  core::writeFileAtomically(script, text);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

}  // namespace riser::app
