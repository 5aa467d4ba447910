#include "postproc/RunFile.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "core/Config.hpp"
#include "core/FileErrors.hpp"
#include "core/RunLock.hpp"
#include "core/RunOutput.hpp"

namespace riser::postproc {
namespace h5 = core::h5;

namespace {

constexpr std::array<const char*, FIELD_COUNT> FIELD_NAMES{"solids_fraction",
                                                           "gas_velocity_x",
                                                           "gas_velocity_y",
                                                           "pressure",
                                                           "parcel_count",
                                                           "solids_velocity_x",
                                                           "solids_velocity_y",
                                                           "solids_velocity_z",
                                                           "solids_velocity_var_x",
                                                           "solids_velocity_var_y",
                                                           "solids_velocity_var_z",
                                                           "granular_temperature",
                                                           "collisions",
                                                           "agglomerating_collisions",
                                                           "parcel_steps",
                                                           "granular_temperature_subcell"};

constexpr std::array<const char*, 8> PARCEL_DATASETS{"x", "y",        "u",  "v",
                                                     "w", "diameter", "id", "agglomerate"};

/// Extent of a dataset (its dims), without reading it.
std::vector<hsize_t> extent(hid_t loc, const std::string& path) {
  h5::Handle set(H5Dopen2(loc, path.c_str(), H5P_DEFAULT));
  if (!set.valid()) throw h5::Error("HDF5: cannot open dataset '" + path + "'");
  h5::Handle space(H5Dget_space(set.id()));
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(0, H5Sget_simple_extent_ndims(space.id()))));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims;
}

/// String attribute, fixed or variable length in any character set. core::h5::stringAttribute
/// converts variable-length strings to ASCII, which HDF5 refuses for UTF-8 ones (as written
/// by h5py); reading with the stored character set works for both.
std::string textAttribute(hid_t loc, const std::string& path, const std::string& name) {
  h5::Handle attr(H5Aopen_by_name(loc, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid()) throw h5::Error("HDF5: cannot open attribute " + name);
  h5::Handle type(H5Aget_type(attr.id()));
  if (H5Tis_variable_str(type.id()) <= 0) return h5::stringAttribute(loc, path, name);
  h5::Handle mem(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem.id(), H5T_VARIABLE);
  H5Tset_cset(mem.id(), H5Tget_cset(type.id()));
  char* text = nullptr;
  if (H5Aread(attr.id(), mem.id(), &text) < 0) throw h5::Error("HDF5: cannot read attribute " + name);
  std::string out = text ? text : "";
  H5free_memory(text);
  return out;
}

double attributeOr(hid_t loc, const std::string& path, const std::string& name, double def) {
  return h5::hasAttribute(loc, path, name) ? h5::numberAttribute(loc, path, name) : def;
}

/// The resolved configuration, or nothing when the file has none we can parse.
std::optional<core::Config> resolvedConfig(hid_t file) {
  if (!h5::hasAttribute(file, "config", "resolved")) return std::nullopt;
  try {
    return core::Config::fromString(textAttribute(file, "config", "resolved"), "/config/resolved");
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable configuration leaves what it would say unknown
  }
}

/// A positive time `section.key` (s) of the resolved configuration text; NaN if it does not say.
double configTime(hid_t file, const std::string& section, const std::string& key) {
  const std::optional<core::Config> config = resolvedConfig(file);
  try {
    if (config && config->root().has(section)) {
      const core::Node node = config->root().child(section);
      if (node.has(key)) return node.quantity(key, "s", core::Range::positive());
    }
  } catch (const std::exception&) {
    // A value we cannot read leaves it unknown; its users say so.
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// collision.enskog of the resolved configuration (DSMC's g0 switch), if it is there.
std::optional<bool> enskogFromConfig(hid_t file) {
  const std::optional<core::Config> config = resolvedConfig(file);
  try {
    if (config && config->root().has("collision")) {
      const core::Node collision = config->root().child("collision");
      if (collision.has("enskog")) return collision.flag("enskog", false);
    }
  } catch (const std::exception&) {
    // Unreadable: unknown.
  }
  return std::nullopt;
}

}  // namespace

const char* fieldName(Field f) { return FIELD_NAMES[static_cast<std::size_t>(f)]; }

std::string RunFile::locate(const std::string& run_dir) {
  namespace fs = std::filesystem;
  for (const char* name : {"run.h5", "run.h5.partial"}) {
    const fs::path p = fs::path(run_dir) / name;
    if (fs::exists(p)) return p.string();
  }
  throw std::runtime_error("no run.h5 or run.h5.partial in '" + run_dir + "'");
}

RunFile::RunFile(const std::string& path) try : m_path(path), m_file(h5::openForReading(path)) {
  const hid_t f = m_file.id();
  checkFormat();
  if (h5::hasAttribute(f, ".", "status")) m_status = textAttribute(f, ".", "status");
  if (h5::hasAttribute(f, ".", "status_message")) m_status_message = textAttribute(f, ".", "status_message");
  m_incomplete = path.ends_with(".partial") || m_status != "completed";
  readGrid();
  readParticles();
  readConfig();
  readCollision();
  // Each dataset grows on its own, so the series are scanned before the fields and those
  // before the snapshots: what a later scan adds is never needed by an earlier one.
  scanSeries();
  scanFields();
  scanParcels();
} catch (const h5::Error& e) {
  // HDF5 checks the superblock, the end of the file (a truncated file says "truncated file:
  // eof = ..., stored_eof = ...") and, in the 1.10 format riser writes, a checksum on every
  // piece of metadata it reads.
  throw core::BadFile(path + " cannot be read (truncated, damaged or not a run file): " + e.what());
}

void RunFile::checkFormat() const {
  const hid_t f = m_file.id();
  if (h5::hasAttribute(f, ".", "format")) {
    const std::string format = textAttribute(f, ".", "format");
    if (format != "riser-dsmc run")
      throw core::BadFile(m_path + " is not a riser-dsmc run (format '" + format + "')");
  }
  if (!h5::hasAttribute(f, ".", "format_version")) return;
  const double version = h5::numberAttribute(f, ".", "format_version");
  if (version > static_cast<double>(core::RUN_FORMAT_VERSION)) {
    throw core::BadFile(
        fmt::format("{} has format version {}; this riser reads versions up to {}: use the riser "
                    "that wrote it, or a newer one",
                    m_path, version, core::RUN_FORMAT_VERSION));
  }
}

template <class Read>
auto RunFile::reading(Read&& read) const {
  try {
    return read();
  } catch (const h5::Error& e) {
    throw core::BadFile(m_path + " is damaged: " + e.what());
  }
}

RunFile RunFile::openRun(const std::string& run_dir) {
  constexpr int ATTEMPTS = 50;  // 10 s: far longer than the writer's moments without readers
  for (int attempt = 1;; ++attempt) {
    const std::string path = locate(run_dir);
    try {
      return RunFile(path);
    } catch (const core::BadFile&) {
      // A live writer's refusal passes, and so does a file renamed to run.h5 as we opened it;
      // a file nobody writes stays unreadable.
      const bool renamed =
          path.ends_with(".partial") && std::filesystem::exists(std::filesystem::path(run_dir) / "run.h5");
      if (attempt == ATTEMPTS || !(renamed || core::RunLock::holder(run_dir))) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
}

void RunFile::readConfig() { m_end_time = configTime(m_file.id(), "run", "end_time"); }

void RunFile::scanSeries() {
  const hid_t f = m_file.id();
  if (!h5::exists(f, "time_series")) return;
  std::size_t complete = std::numeric_limits<std::size_t>::max();
  for (const auto& name : h5::members(f, "time_series")) {
    const std::vector<hsize_t> dims = extent(f, "time_series/" + name);
    complete = std::min<std::size_t>(complete, dims.empty() ? 0 : dims[0]);
  }
  m_series_samples = complete == std::numeric_limits<std::size_t>::max() ? 0 : complete;
}

void RunFile::readGrid() {
  const hid_t f = m_file.id();
  const auto nx = static_cast<int>(h5::numberAttribute(f, "grid", "nx"));
  const auto ny = static_cast<int>(h5::numberAttribute(f, "grid", "ny"));
  m_grid =
      core::Grid::uniform(nx, ny, h5::numberAttribute(f, "grid", "width"),
                          h5::numberAttribute(f, "grid", "height"), h5::numberAttribute(f, "grid", "depth"));
  m_x = h5::readArray(f, "grid/x").data;
  m_y = h5::readArray(f, "grid/y").data;
  if (m_x.size() != static_cast<std::size_t>(nx) || m_y.size() != static_cast<std::size_t>(ny)) {
    throw h5::Error("'" + m_path + "': /grid/x or /grid/y does not match nx, ny");
  }
}

void RunFile::readParticles() {
  const hid_t f = m_file.id();
  m_has_particles =
      h5::hasAttribute(f, "particles", "diameter") && h5::hasAttribute(f, "particles", "density");
  if (!m_has_particles) return;
  ParticleProperties& p = m_particles;
  p.diameter = h5::numberAttribute(f, "particles", "diameter");
  p.density = h5::numberAttribute(f, "particles", "density");
  p.real_per_parcel = attributeOr(f, "particles", "real_per_parcel", 1.0);
  p.restitution = attributeOr(f, "particles", "restitution", 1.0);
  p.wall_restitution = attributeOr(f, "particles", "wall_restitution", 1.0);
  p.time_step = attributeOr(f, "particles", "time_step", std::numeric_limits<double>::quiet_NaN());
  if (std::isnan(p.time_step)) p.time_step = configTime(f, "particles", "time_step");
}

const ParticleProperties& RunFile::particles() const {
  if (!m_has_particles) throw h5::Error("'" + m_path + "': no /particles attributes diameter and density");
  return m_particles;
}

void RunFile::readCollision() {
  const hid_t f = m_file.id();
  CollisionProperties& c = m_collision;
  if (h5::hasAttribute(f, "collision", "radial_distribution")) {
    const std::string g0 = textAttribute(f, "collision", "radial_distribution");
    if (g0 != "carnahan_starling" && g0 != "one") {
      throw h5::Error("'" + m_path + "': /collision radial_distribution '" + g0 +
                      "' is not carnahan_starling or one");
    }
    c.radial_distribution = g0 == "one" ? RadialDistribution::One : RadialDistribution::CarnahanStarling;
    c.source = "/collision attribute radial_distribution";
  } else if (const std::optional<bool> enskog = enskogFromConfig(f)) {
    c.radial_distribution = *enskog ? RadialDistribution::CarnahanStarling : RadialDistribution::One;
    c.source = "collision.enskog in /config resolved";
  } else {
    c.radial_distribution = RadialDistribution::CarnahanStarling;
    c.source = "not recorded: Carnahan-Starling assumed";
  }
}

void RunFile::scanFields() {
  const hid_t f = m_file.id();
  if (!h5::exists(f, "fields/time")) return;
  std::vector<double> times = h5::readArray(f, "fields/time").data;
  std::size_t complete = times.size();
  const std::size_t cells = m_grid.cells();
  for (std::size_t k = 0; k < FIELD_COUNT; ++k) {
    const std::string path = std::string("fields/") + FIELD_NAMES[k];
    m_has_field[k] = h5::exists(f, path);
    if (!m_has_field[k]) continue;
    const std::vector<hsize_t> dims = extent(f, path);
    if (dims.size() != 3 || dims[1] * dims[2] != cells)
      throw h5::Error("'" + m_path + "': " + path + " is not [m, ny, nx]");
    complete = std::min<std::size_t>(complete, dims[0]);
  }
  times.resize(complete);
  m_field_times = std::move(times);
}

void RunFile::scanParcels() {
  const hid_t f = m_file.id();
  if (!h5::exists(f, "parcels/time")) return;
  const std::vector<double> times = h5::readArray(f, "parcels/time").data;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string group = "parcels/frame_" + std::to_string(k);
    if (!h5::exists(f, group)) break;
    // A snapshot is complete when every dataset is there with the same length.
    bool complete = true;
    hsize_t n = 0;
    for (std::size_t d = 0; d < PARCEL_DATASETS.size() && complete; ++d) {
      const std::string path = group + "/" + PARCEL_DATASETS[d];
      if (!h5::exists(f, path)) {
        complete = false;
        break;
      }
      const std::vector<hsize_t> dims = extent(f, path);
      const hsize_t len = dims.empty() ? 0 : dims[0];
      if (d == 0) n = len;
      complete = len == n;
    }
    if (!complete) break;
    m_parcel_times.push_back(times[k]);
    m_parcel_groups.push_back(group);
  }
}

std::vector<double> RunFile::readField(Field field, std::size_t first, std::size_t count) const {
  if (!hasField(field)) throw h5::Error("'" + m_path + "': no /fields/" + fieldName(field));
  if (first + count > m_field_times.size()) throw h5::Error("field frames out of range");
  return reading([&] {
    return h5::readFrames(m_file.id(), std::string("fields/") + fieldName(field), first, count).data;
  });
}

ParcelFrame RunFile::readParcels(std::size_t k) const {
  return reading([&] { return readSnapshot(k); });
}

ParcelFrame RunFile::readSnapshot(std::size_t k) const {
  const std::string& g = m_parcel_groups.at(k);
  const hid_t f = m_file.id();
  ParcelFrame p;
  p.time = m_parcel_times[k];
  p.x = h5::readArray(f, g + "/x").data;
  p.y = h5::readArray(f, g + "/y").data;
  p.u = h5::readArray(f, g + "/u").data;
  p.v = h5::readArray(f, g + "/v").data;
  p.w = h5::readArray(f, g + "/w").data;
  p.diameter = h5::readArray(f, g + "/diameter").data;
  p.agglomerate = h5::readArray(f, g + "/agglomerate").data;
  return p;
}

std::vector<double> RunFile::readSeries(const std::string& name) const {
  const std::string path = "time_series/" + name;
  if (!h5::exists(m_file.id(), path)) return {};
  return reading([&] { return h5::readFrames(m_file.id(), path, 0, m_series_samples).data; });
}

}  // namespace riser::postproc
