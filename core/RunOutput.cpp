#include "core/RunOutput.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>

namespace riser::core {
namespace fs = std::filesystem;
namespace {

constexpr const char* PARTIAL = "run.h5.partial";
constexpr const char* FINAL = "run.h5";
/// Parcel snapshot groups created at a time. Creating objects needs the file out of SWMR mode,
/// so the groups are made ahead, but not all of them: a long run with frequent snapshots would
/// spend minutes and tens of MB on thousands of empty groups (10 000 took 95 s in h5py).
constexpr std::size_t SNAPSHOT_BATCH = 32;

std::string isoNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

}  // namespace

std::string toString(RunStatus status) {
  switch (status) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

void writeFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

RunOutput::RunOutput(const fs::path& dir, const Grid& grid, bool overwrite) : m_dir(dir), m_grid(grid) {
  fs::create_directories(m_dir);
  m_lock = std::make_unique<RunLock>(m_dir);  // before anything is replaced: never under a live run
  if (!overwrite && (fs::exists(m_dir / FINAL) || fs::exists(m_dir / PARTIAL))) {
    throw std::runtime_error(fmt::format(
        "{} already holds a run; choose another --out, pass --overwrite, or --restart it", m_dir.string()));
  }
  fs::remove(m_dir / FINAL);
  m_file = std::make_unique<h5::File>((m_dir / PARTIAL).string(), h5::Mode::CreateSwmr);
  const hid_t root = m_file->id();
  h5::setAttribute(root, "format", std::string_view("riser-dsmc run"));
  h5::setAttribute(root, "format_version", std::int64_t{1});
  h5::setAttribute(root, "code_version", std::string_view(RISER_VERSION));
  h5::setAttribute(root, "status", std::string_view("running"));
  h5::setAttribute(root, "status_message", std::string_view(""));
  h5::setAttribute(root, "created", std::string_view(isoNow()));
  writeGrid();
  m_series.emplace_back("time", h5::Appendable(root, "time_series/time", {}, "s"));
  m_fields.emplace_back("time", h5::Appendable(root, "fields/time", {}, "s"));
}

RunOutput::RunOutput(const fs::path& dir, const Grid& grid, const ResumePoint& at)
    : m_dir(dir), m_grid(grid) {
  m_lock = std::make_unique<RunLock>(m_dir);
  if (fs::exists(m_dir / FINAL)) fs::rename(m_dir / FINAL, m_dir / PARTIAL);
  if (!fs::exists(m_dir / PARTIAL)) throw std::runtime_error(m_dir.string() + " holds no run.h5 to continue");
  m_file = std::make_unique<h5::File>((m_dir / PARTIAL).string(), h5::Mode::WriteSwmr);
  const hid_t root = m_file->id();
  h5::setAttribute(root, "status", std::string_view("running"));
  h5::setAttribute(root, "status_message", std::string_view("restarted from a checkpoint"));
  auto reopen = [&](const std::string& group, hsize_t frames, auto& list) {
    for (const auto& name : h5::members(root, group)) {
      auto set = h5::Appendable::open(root, group + "/" + name);
      if (set.frames() < frames)
        throw std::runtime_error(group + "/" + name + " is shorter than the checkpoint");
      set.truncate(frames);
      list.emplace_back(name, std::move(set));
    }
  };
  reopen("time_series", at.series, m_series);
  reopen("fields", at.fields, m_fields);
  // "time" first, as the constructor of a new run orders them.
  for (auto* list : {&m_series, &m_fields}) {
    std::stable_partition(list->begin(), list->end(), [](const auto& e) { return e.first == "time"; });
  }
  for (const auto& [name, set] : m_fields) {
    if (name != "time") m_field_names.push_back(name);
  }
  const auto times = h5::readArray(root, "fields/time");
  m_frame_times.assign(times.data.begin(), times.data.end());
  if (h5::exists(root, "parcels/time")) {
    m_parcel_times = h5::Appendable::open(root, "parcels/time");
    m_parcel_times.truncate(at.parcels);
    // Snapshots after the checkpoint, and those planned but not reached, go: the run
    // plans the ones still to come again.
    for (const auto& name : h5::members(root, "parcels")) {
      if (name.starts_with("frame_") && std::stoull(name.substr(6)) >= at.parcels) {
        H5Ldelete(root, ("parcels/" + name).c_str(), H5P_DEFAULT);
      }
    }
  }
  m_parcel_frames = at.parcels;
  m_plan_first = at.parcels;
  m_snapshot_groups = at.parcels;
  m_resumed = true;
}

ResumePoint RunOutput::written() const {
  return {m_series.empty() ? 0 : m_series.front().second.frames(), m_frame_times.size(), m_parcel_frames};
}

RunOutput::~RunOutput() {
  // An output destroyed without finish() belongs to a run that was unwound by an
  // exception the driver did not catch: keep the data, mark it failed.
  if (!m_finished) {
    try {
      finish(RunStatus::Failed, "the run ended without recording a status");
    } catch (...) {
    }
  }
}

fs::path RunOutput::h5Path() const { return m_dir / (m_finished ? FINAL : PARTIAL); }
std::size_t RunOutput::fieldFrames() const { return m_frame_times.size(); }

void RunOutput::writeGrid() {
  auto g = h5::group(m_file->id(), "grid");
  std::vector<double> x(m_grid.nx), y(m_grid.ny), xf(m_grid.nx + 1), yf(m_grid.ny + 1);
  for (int i = 0; i < m_grid.nx; ++i) x[i] = m_grid.xCentre(i);
  for (int j = 0; j < m_grid.ny; ++j) y[j] = m_grid.yCentre(j);
  for (int i = 0; i <= m_grid.nx; ++i) xf[i] = i * m_grid.dx;
  for (int j = 0; j <= m_grid.ny; ++j) yf[j] = j * m_grid.dy;
  h5::writeArray(g.id(), "x", x, {x.size()}, "m");
  h5::writeArray(g.id(), "y", y, {y.size()}, "m");
  h5::writeArray(g.id(), "x_faces", xf, {xf.size()}, "m");
  h5::writeArray(g.id(), "y_faces", yf, {yf.size()}, "m");
  h5::setAttribute(g.id(), "nx", std::int64_t{m_grid.nx});
  h5::setAttribute(g.id(), "ny", std::int64_t{m_grid.ny});
  for (auto [name, value] : {std::pair{"width", m_grid.width},
                             {"height", m_grid.height},
                             {"depth", m_grid.depth},
                             {"dx", m_grid.dx},
                             {"dy", m_grid.dy}}) {
    h5::setAttribute(g.id(), name, value);
  }
}

void RunOutput::requireDeclaring(const std::string& what) const {
  if (m_sealed)
    throw std::logic_error(what + " declared after the first sample (readers may be watching the file)");
}

void RunOutput::seal() {
  if (m_sealed) return;
  m_sealed = true;
  // Every object exists now; from here on the file only grows, and readers may open it.
  if (m_file->swmrCapable()) {
    m_file->startSwmr();
    m_swmr = true;
  }
}

void RunOutput::writeConfig(const std::string& resolved_yaml, const std::string& input_text,
                            const std::string& source) {
  requireDeclaring("the configuration");
  auto g = h5::group(m_file->id(), "config");
  h5::setAttribute(g.id(), "resolved", std::string_view(resolved_yaml));
  h5::setAttribute(g.id(), "input", std::string_view(input_text));
  h5::setAttribute(g.id(), "source", std::string_view(source));
  writeFileAtomically(m_dir / "config.yaml",
                      "# Resolved configuration of this run (SI units).\n" + resolved_yaml);
}

void RunOutput::attributes(const std::string& group, const std::map<std::string, double>& values) {
  requireDeclaring("attributes of '" + group + "'");
  auto g = h5::group(m_file->id(), group);
  for (const auto& [name, value] : values) h5::setAttribute(g.id(), name, value);
}

void RunOutput::textAttributes(const std::string& group, const std::map<std::string, std::string>& values) {
  auto g = h5::group(m_file->id(), group);
  for (const auto& [name, value] : values) h5::setAttribute(g.id(), name, std::string_view(value));
}

void RunOutput::addSeries(const std::string& name, const std::string& units) {
  requireDeclaring("series '" + name + "'");
  m_series.emplace_back(name, h5::Appendable(m_file->id(), "time_series/" + name, {}, units));
}

void RunOutput::addField(const std::string& name, const std::string& units) {
  requireDeclaring("field '" + name + "'");
  const std::vector<hsize_t> frame{static_cast<hsize_t>(m_grid.ny), static_cast<hsize_t>(m_grid.nx)};
  m_fields.emplace_back(name, h5::Appendable(m_file->id(), "fields/" + name, frame, units));
  m_field_names.push_back(name);
}

void RunOutput::planParcelSnapshots(const std::vector<double>& times,
                                    const std::vector<ColumnSpec>& columns) {
  requireDeclaring("parcel snapshots");
  if (!m_parcel_columns.empty()) throw std::logic_error("parcel snapshots planned twice");
  if (times.empty()) return;
  if (!m_parcel_times.valid()) m_parcel_times = h5::Appendable(m_file->id(), "parcels/time", {}, "s");
  m_planned_times = times;
  m_parcel_columns = columns;
  createSnapshotGroups();
}

void RunOutput::createSnapshotGroups() {
  const hid_t root = m_file->id();
  const std::size_t end = std::min(m_snapshot_groups + SNAPSHOT_BATCH, m_plan_first + m_planned_times.size());
  for (; m_snapshot_groups < end; ++m_snapshot_groups) {
    auto g = h5::group(root, fmt::format("parcels/frame_{}", m_snapshot_groups));
    h5::setAttribute(g.id(), "time", m_planned_times[m_snapshot_groups - m_plan_first]);
    for (const auto& c : m_parcel_columns) h5::Appendable(g.id(), c.name, {}, c.units);
  }
}

void RunOutput::reopenAsPlainWriter() {
  for (auto& [name, set] : m_series) set = h5::Appendable();
  for (auto& [name, set] : m_fields) set = h5::Appendable();
  const bool parcels = m_parcel_times.valid();
  m_parcel_times = h5::Appendable();
  m_file->close();
  m_file = std::make_unique<h5::File>((m_dir / PARTIAL).string(), h5::Mode::WriteSwmr);
  m_swmr = false;
  const hid_t root = m_file->id();
  for (auto& [name, set] : m_series) set = h5::Appendable::open(root, "time_series/" + name);
  for (auto& [name, set] : m_fields) set = h5::Appendable::open(root, "fields/" + name);
  if (parcels) m_parcel_times = h5::Appendable::open(root, "parcels/time");
}

void RunOutput::appendSeries(double time, const std::map<std::string, double>& values) {
  seal();
  if (values.size() != m_series.size() - 1) throw std::logic_error("appendSeries: wrong number of series");
  for (auto& [name, set] : m_series) {
    if (name == "time") {
      set.append(time);
      continue;
    }
    const auto it = values.find(name);
    if (it == values.end()) throw std::logic_error("appendSeries: missing series '" + name + "'");
    set.append(it->second);
  }
}

void RunOutput::appendFields(double time, const std::map<std::string, std::span<const double>>& fields) {
  seal();
  if (fields.size() != m_fields.size() - 1) throw std::logic_error("appendFields: wrong number of fields");
  for (auto& [name, set] : m_fields) {
    if (name == "time") {
      set.append(time);
      continue;
    }
    const auto it = fields.find(name);
    if (it == fields.end()) throw std::logic_error("appendFields: missing field '" + name + "'");
    set.append(it->second);
  }
  m_frame_times.push_back(time);
}

void RunOutput::requirePlanned(double time, const std::vector<ParcelColumn>& columns) const {
  const std::size_t k = m_parcel_frames - m_plan_first;
  if (m_parcel_frames < m_plan_first || k >= m_planned_times.size() || time != m_planned_times[k]) {
    throw std::logic_error(fmt::format("appendParcels: no parcel snapshot planned at t = {} s", time));
  }
  if (columns.size() != m_parcel_columns.size())
    throw std::logic_error("appendParcels: wrong number of columns");
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name != m_parcel_columns[c].name || columns[c].units != m_parcel_columns[c].units) {
      throw std::logic_error("appendParcels: column '" + columns[c].name + "' was not planned here");
    }
  }
}

void RunOutput::makeRoomForSnapshot() {
  if (m_parcel_frames < m_snapshot_groups) return;
  // The groups made ahead are used up, and SWMR allows no new object: take the file back as
  // a plain writer for the few milliseconds the next groups take (a reader opening it just
  // then is refused, and retries).
  const bool swmr = m_swmr;
  if (swmr) reopenAsPlainWriter();
  createSnapshotGroups();
  if (swmr) {
    m_file->startSwmr();
    m_swmr = true;
  }
}

void RunOutput::appendParcels(double time, const std::vector<ParcelColumn>& columns) {
  seal();
  requirePlanned(time, columns);
  makeRoomForSnapshot();
  const std::string group = fmt::format("parcels/frame_{}", m_parcel_frames);
  for (const auto& c : columns) h5::Appendable::open(m_file->id(), group + "/" + c.name).append(c.values);
  // A reader takes /parcels/time as the list of complete snapshots, so the columns reach
  // the disk before the time that announces them.
  m_file->flush();
  m_parcel_times.append(time);
  ++m_parcel_frames;
}

void RunOutput::flush() {
  seal();
  m_file->flush();
  // The sidecar lists every frame, so rewriting it is O(frames): at most every 30 s of
  // wall time while running (ParaView users re-open it), and always at finish().
  const auto now = std::chrono::steady_clock::now();
  if (m_frame_times.size() != m_xdmf_frames && now - m_xdmf_written > std::chrono::seconds(30)) {
    if (m_swmr) locateFrames();
    writeXdmf(PARTIAL);
    m_xdmf_written = now;
    m_xdmf_frames = m_frame_times.size();
  }
}

void RunOutput::locateFrames() {
  for (std::size_t k = m_frame_offsets.size(); k < m_frame_times.size(); ++k) {
    std::vector<std::uint64_t> offsets;
    for (const auto& [name, set] : m_fields) {
      if (name != "time") offsets.push_back(set.frameOffset(k));
    }
    m_frame_offsets.push_back(std::move(offsets));
  }
}

void RunOutput::dropUnreachedSnapshots() {
  const hid_t root = m_file->id();
  for (std::size_t k = m_parcel_frames; k < m_snapshot_groups; ++k) {
    H5Ldelete(root, fmt::format("parcels/frame_{}", k).c_str(), H5P_DEFAULT);
  }
}

void RunOutput::finish(RunStatus status, const std::string& message) {
  if (m_finished) return;
  // SWMR allows no attribute change or deletion: take the file back as a plain writer.
  if (m_swmr) reopenAsPlainWriter();
  m_series.clear();
  m_fields.clear();
  m_parcel_times = h5::Appendable();
  h5::setAttribute(m_file->id(), "status", std::string_view(toString(status)));
  h5::setAttribute(m_file->id(), "status_message", std::string_view(message));
  dropUnreachedSnapshots();
  m_file->close();
  m_file.reset();
  fs::rename(m_dir / PARTIAL, m_dir / FINAL);
  m_finished = true;
  writeXdmf(FINAL);
  m_lock.reset();
}

void RunOutput::writeXdmf(const std::string& h5_name) const {
  // A temporal collection of uniform grids, one per frame. XDMF orders axes (y, x) and
  // counts nodes, which are cells + 1 in each direction.
  const int nx = m_grid.nx, ny = m_grid.ny;
  const bool raw = m_swmr;
  std::string xml = fmt::format(
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (std::size_t k = 0; k < m_frame_times.size(); ++k) {
    xml += fmt::format(
        "   <Grid Name=\"frame_{0}\" GridType=\"Uniform\">\n    <Time Value=\"{1}\"/>\n"
        "    <Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"{2} {3}\"/>\n"
        "    <Geometry GeometryType=\"ORIGIN_DXDY\">\n"
        "     <DataItem Format=\"XML\" Dimensions=\"2\">0 0</DataItem>\n"
        "     <DataItem Format=\"XML\" Dimensions=\"2\">{4} {5}</DataItem>\n    </Geometry>\n",
        k, m_frame_times[k], ny + 1, nx + 1, m_grid.dy, m_grid.dx);
    for (std::size_t f = 0; f < m_field_names.size(); ++f) {
      xml += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n",
                         m_field_names[f]);
      if (raw) {
        // Frame k of the field is one chunk of ny x nx doubles at a fixed place in the file.
        xml += fmt::format(
            "     <DataItem Format=\"Binary\" NumberType=\"Float\" Precision=\"8\" Endian=\"Little\" "
            "Seek=\"{}\" "
            "Dimensions=\"{} {}\">{}</DataItem>\n",
            m_frame_offsets[k][f], ny, nx, h5_name);
      } else {
        // The hyperslab [k, 0, 0] + [1, ny, nx] of the field's dataset.
        xml += fmt::format(
            "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"{1} {2}\" Type=\"HyperSlab\">\n"
            "      <DataItem Dimensions=\"3 3\" Format=\"XML\">{0} 0 0 1 1 1 1 {1} {2}</DataItem>\n"
            "      <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"{3} {1} "
            "{2}\">{4}:/fields/{5}</DataItem>\n"
            "     </DataItem>\n",
            k, ny, nx, m_frame_times.size(), h5_name, m_field_names[f]);
      }
      xml += "    </Attribute>\n";
    }
    xml += "   </Grid>\n";
  }
  xml += "  </Grid>\n </Domain>\n</Xdmf>\n";
  writeFileAtomically(m_dir / "run.xmf", xml);
}

}  // namespace riser::core
