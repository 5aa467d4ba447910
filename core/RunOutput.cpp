#include "core/RunOutput.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include "core/FileErrors.hpp"

namespace riser::core {
namespace fs = std::filesystem;
namespace {

constexpr const char* PARTIAL = "run.h5.partial";
constexpr const char* FINAL = "run.h5";
/// Parcel snapshot groups created at a time. Creating objects needs the file out of SWMR mode,
/// so the groups are made ahead, but not all of them: a long run with frequent snapshots would
/// spend minutes and tens of MB on thousands of empty groups (10 000 took 95 s in h5py).
constexpr std::size_t SNAPSHOT_BATCH = 32;
/// Room kept free in run.h5.partial beyond every sample for finish() to record the status
/// of a run that could write no more: a few attributes, far less than this.
constexpr std::uint64_t FINISH_ROOM = 64 * 1024;
/// Point numbers 0, 1, ... of the largest parcel snapshot so far: the connectivity of the
/// snapshots' point sets in run.xmf, which ParaView's Xdmf3 reader needs.
constexpr const char* POINT_INDEX = "parcels/point_index";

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
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  std::error_code renamed;
  if (out) fs::rename(tmp, path, renamed);
  if (!out || renamed) {
    // Keep what `path` held, and leave no partial temporary beside it (a full disk has no
    // room for litter).
    const int error = errno;
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw WriteError(fmt::format("cannot write {}: {}", path.string(),
                                 renamed ? renamed.message() : std::strerror(error)));
  }
}

void prepareOutputDirectory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw BadFile(fmt::format("cannot create the output directory {}: {}", dir.string(), error.message()));
  const fs::path probe = dir / fmt::format(".riser-write-check.{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw BadFile(
        fmt::format("cannot write in the output directory {}: {}", dir.string(), std::strerror(errno)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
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
  startReserving();
  const hid_t root = m_file->id();
  h5::setAttribute(root, "format", std::string_view("riser-dsmc run"));
  h5::setAttribute(root, "format_version", RUN_FORMAT_VERSION);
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
  if (!fs::exists(m_dir / PARTIAL)) throw BadFile(m_dir.string() + " holds no run.h5 to continue");
  m_file = std::make_unique<h5::File>((m_dir / PARTIAL).string(), h5::Mode::WriteSwmr);
  startReserving();
  const hid_t root = m_file->id();
  h5::setAttribute(root, "status", std::string_view("running"));
  h5::setAttribute(root, "status_message", std::string_view("restarted from a checkpoint"));
  auto reopen = [&](const std::string& group, hsize_t frames, auto& list) {
    for (const auto& name : h5::members(root, group)) {
      auto set = h5::Appendable::open(root, group + "/" + name);
      if (set.frames() < frames)
        throw BadFile(h5Path().string() + ": " + group + "/" + name + " is shorter than the checkpoint");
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
    if (at.parcels > 0) m_snapshot_times = h5::readFrames(root, "parcels/time", 0, at.parcels).data;
    for (hsize_t k = 0; k < at.parcels; ++k) {
      // The point rows: xyz in a run with z, xy without, none in runs written before them.
      const std::string frame = fmt::format("parcels/frame_{}/", k);
      std::uint64_t points = 0;
      for (const char* rows : {"xyz", "xy"}) {
        if (points == 0 && h5::exists(root, frame + rows)) points = h5::Appendable::open(root, frame + rows).frames();
      }
      m_snapshot_points.push_back(points);
    }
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

fs::path RunOutput::h5Path() const { return m_dir / (m_renamed ? FINAL : PARTIAL); }

void RunOutput::startReserving() {
  m_reserve = std::make_unique<SpaceReserve>(m_dir / PARTIAL);
  m_flushed_end = m_file->allocatedEnd();
  m_reserve->ensure(m_flushed_end, FINISH_ROOM);  // a disk already full stops the run before it starts
}

void RunOutput::room(std::uint64_t bytes) {
  // Beyond the data, a flush adds metadata (chunk indexes grow by blocks that double in
  // size now and then): twice the most one flush has added so far, and room for finish().
  const std::uint64_t margin = FINISH_ROOM + 2 * m_overhead;
  m_reserve->ensure(m_file->allocatedEnd() + m_unflushed, bytes + margin);
  m_unflushed += bytes;
}

void RunOutput::flushFile() {
  m_file->flush();
  const std::uint64_t end = m_file->allocatedEnd();
  const std::uint64_t growth = end > m_flushed_end ? end - m_flushed_end : 0;
  m_overhead = std::max(m_overhead, growth > m_unflushed ? growth - m_unflushed : 0);
  m_flushed_end = end;
  m_unflushed = 0;
}

template <class Write>
void RunOutput::guarded(Write&& write) {
  if (m_damaged) throw WriteError("cannot write " + (m_dir / PARTIAL).string() + ": an earlier write failed");
  try {
    write();
  } catch (const h5::Error& e) {
    // A write HDF5 could not complete leaves the file in a state it may not reopen: it is
    // left as it is, never renamed to run.h5 (finish()).
    m_damaged = true;
    throw WriteError("cannot write " + (m_dir / PARTIAL).string() + ": " + e.what());
  }
}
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
  m_parcel_columns = columns;  // also for a continued run with none to come: run.xmf lists the earlier ones
  if (times.empty()) return;
  if (!m_parcel_times.valid()) m_parcel_times = h5::Appendable(m_file->id(), "parcels/time", {}, "s");
  if (snapshotsHavePositions() && !h5::exists(m_file->id(), POINT_INDEX)) {
    h5::Appendable(m_file->id(), POINT_INDEX, {}, "1");
  }
  m_planned_times = times;
  createSnapshotGroups();
}

void RunOutput::createSnapshotGroups() {
  const hid_t root = m_file->id();
  const std::size_t end = std::min(m_snapshot_groups + SNAPSHOT_BATCH, m_plan_first + m_planned_times.size());
  for (; m_snapshot_groups < end; ++m_snapshot_groups) {
    auto g = h5::group(root, fmt::format("parcels/frame_{}", m_snapshot_groups));
    h5::setAttribute(g.id(), "time", m_planned_times[m_snapshot_groups - m_plan_first]);
    for (const auto& c : m_parcel_columns) h5::Appendable(g.id(), c.name, {}, c.units);
    if (snapshotsHavePositions()) h5::Appendable(g.id(), pointsName(), {pointDimensions()}, "m");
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
  guarded([&] { seal(); });
  if (values.size() != m_series.size() - 1) throw std::logic_error("appendSeries: wrong number of series");
  room(m_series.size() * sizeof(double));
  guarded([&] { writeSeries(time, values); });
}

void RunOutput::writeSeries(double time, const std::map<std::string, double>& values) {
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
  guarded([&] { seal(); });
  if (fields.size() != m_fields.size() - 1) throw std::logic_error("appendFields: wrong number of fields");
  room(sizeof(double) * (1 + (m_fields.size() - 1) * m_grid.cells()));
  guarded([&] { writeFields(time, fields); });
}

void RunOutput::writeFields(double time, const std::map<std::string, std::span<const double>>& fields) {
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
  guarded([&] { seal(); });
  requirePlanned(time, columns);
  const ParcelColumn* x = column(columns, "x");
  const ParcelColumn* y = column(columns, "y");
  const ParcelColumn* z = column(columns, "z");
  const bool drawn = x && y;  // positions for run.xmf
  // time, the point rows, point numbers
  std::uint64_t bytes = sizeof(double) + (drawn ? (pointDimensions() + 1) * x->values.size_bytes() : 0);
  for (const auto& c : columns) bytes += c.values.size_bytes();
  room(bytes);
  guarded([&] {
    makeRoomForSnapshot();
    const std::string group = fmt::format("parcels/frame_{}", m_parcel_frames);
    for (const auto& c : columns) h5::Appendable::open(m_file->id(), group + "/" + c.name).append(c.values);
    if (drawn) writePoints(group, x->values, y->values, z ? z->values : std::span<const double>());
    // A reader takes /parcels/time as the list of complete snapshots, so the columns reach
    // the disk before the time that announces them.
    flushFile();
    m_parcel_times.append(time);
  });
  ++m_parcel_frames;
  m_snapshot_times.push_back(time);
  m_snapshot_points.push_back(drawn ? x->values.size() : 0);
}

const ParcelColumn* RunOutput::column(const std::vector<ParcelColumn>& columns, const std::string& name) {
  const auto it =
      std::find_if(columns.begin(), columns.end(), [&](const ParcelColumn& c) { return c.name == name; });
  return it == columns.end() ? nullptr : &*it;
}

bool RunOutput::snapshotsHavePositions() const {
  auto has = [&](const char* name) {
    return std::any_of(m_parcel_columns.begin(), m_parcel_columns.end(),
                       [&](const ColumnSpec& c) { return c.name == name; });
  };
  return has("x") && has("y");
}

hsize_t RunOutput::pointDimensions() const {
  const bool z = std::any_of(m_parcel_columns.begin(), m_parcel_columns.end(),
                             [](const ColumnSpec& c) { return c.name == "z"; });
  return z ? 3 : 2;
}

const char* RunOutput::pointsName() const { return pointDimensions() == 3 ? "xyz" : "xy"; }

void RunOutput::writePoints(const std::string& group, std::span<const double> x, std::span<const double> y,
                            std::span<const double> z) {
  // ParaView 5.11's Xdmf3 reader crashes on positions given as separate x and y (XDMF's X_Y
  // geometry), so they are stored once more as rows (x, y[, z]), and point numbers 0..n-1
  // name each point as one vertex.
  const std::size_t dims = pointDimensions();
  std::vector<double> rows(dims * x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    rows[dims * k] = x[k];
    rows[dims * k + 1] = y[k];
    if (dims == 3) rows[dims * k + 2] = z[k];
  }
  h5::Appendable::open(m_file->id(), group + "/" + pointsName()).append(rows);
  h5::Appendable index = h5::Appendable::open(m_file->id(), POINT_INDEX);
  std::vector<double> more;
  for (std::size_t k = index.frames(); k < x.size(); ++k) more.push_back(static_cast<double>(k));
  index.append(more);
}

void RunOutput::flush() {
  guarded([&] {
    seal();
    flushFile();
  });
  // The sidecar lists every frame, so rewriting it is O(frames): at most every 30 s of
  // wall time while running (ParaView users re-open it), and always at finish().
  const auto now = std::chrono::steady_clock::now();
  if (m_frame_times.size() != m_xdmf_frames && now - m_xdmf_written > std::chrono::seconds(30)) {
    locateFrames();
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
  m_finished = true;
  if (m_damaged) {
    // Nothing more goes into a file whose write failed, and it keeps its temporary name:
    // a run.h5 is always a file HDF5 reads. The last checkpoint is unaffected.
    m_file.reset();
    m_reserve.reset();
    m_lock.reset();
    return;
  }
  guarded([&] { recordStatus(status, message); });
  m_reserve.reset();  // gives back the room reserved beyond the end
  fs::rename(m_dir / PARTIAL, m_dir / FINAL);
  m_renamed = true;
  try {
    writeXdmf(FINAL);
  } catch (const WriteError&) {
    // A sidecar still naming run.h5.partial would point ParaView at a file that is gone.
    std::error_code ignored;
    fs::remove(m_dir / "run.xmf", ignored);
    m_lock.reset();
    throw;
  }
  m_lock.reset();
}

void RunOutput::recordStatus(RunStatus status, const std::string& message) {
  locateFrames();  // for run.xmf, while the datasets are open; chunks stay where they are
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
}

void RunOutput::writeXdmf(const std::string& h5_name) const {
  std::string xml = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n" + fieldsXdmf(h5_name);
  if (!m_swmr) xml += parcelsXdmf(h5_name);
  xml += " </Domain>\n</Xdmf>\n";
  writeFileAtomically(m_dir / "run.xmf", xml);
}

std::string RunOutput::fieldsXdmf(const std::string& h5_name) const {
  // A temporal collection of uniform grids, one per frame. XDMF orders axes (z, y, x) and
  // counts nodes, which are cells + 1 in each direction. A 3-D mesh one node thick puts the
  // cells in ParaView's x-y plane (x lateral, y up), where the parcels are; a 2-D mesh would
  // be read as the y-z plane.
  const int nx = m_grid.nx, ny = m_grid.ny;
  std::string xml = "  <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < m_frame_times.size(); ++k) {
    xml += fmt::format(
        "   <Grid Name=\"frame_{0}\" GridType=\"Uniform\">\n    <Time Value=\"{1}\"/>\n"
        "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"1 {2} {3}\"/>\n"
        "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        "     <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">0 0 "
        "0</DataItem>\n"
        "     <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">1 {4} "
        "{5}</DataItem>\n"
        "    </Geometry>\n",
        k, m_frame_times[k], ny + 1, nx + 1, m_grid.dy, m_grid.dx);
    for (std::size_t f = 0; f < m_field_names.size(); ++f) {
      // Frame k of the field is one chunk of ny x nx doubles at a fixed place in the file.
      // Named as raw bytes there, not as an HDF5 hyperslab: ParaView's HDF5 refuses a file in
      // SWMR mode, and its Xdmf3 reader drops attributes given as hyperslabs (5.11: "Skipping
      // unrecognized array type").
      xml += fmt::format(
          "    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
          "     <DataItem Format=\"Binary\" NumberType=\"Float\" Precision=\"8\" Endian=\"Little\" "
          "Seek=\"{}\" "
          "Dimensions=\"{} {}\">{}</DataItem>\n    </Attribute>\n",
          m_field_names[f], m_frame_offsets[k][f], ny, nx, h5_name);
    }
    xml += "   </Grid>\n";
  }
  return xml + "  </Grid>\n";
}

std::string RunOutput::parcelsXdmf(const std::string& h5_name) const {
  // One point set per snapshot, each parcel a vertex at (x, y, 0), every other per-parcel
  // column a point attribute. Parcel columns are chunked by 1024 values, so they cannot be
  // named as raw bytes as the fields are while the file is in SWMR mode: the snapshots
  // appear when the run ends. Empty snapshots are left out (nothing to draw).
  if (m_parcel_columns.empty() || m_snapshot_times.empty()) return "";
  auto item = [&](std::uint64_t n, const std::string& dims, const std::string& path) {
    return fmt::format(
        "     <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" "
        "Dimensions=\"{}\">{}:/{}</DataItem>\n",
        dims.empty() ? std::to_string(n) : dims, h5_name, path);
  };
  const std::uint64_t largest = *std::max_element(m_snapshot_points.begin(), m_snapshot_points.end());
  std::string xml = "  <Grid Name=\"parcels\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < m_snapshot_times.size(); ++k) {
    const std::uint64_t n = m_snapshot_points[k];
    if (n == 0) continue;
    const std::string frame = fmt::format("parcels/frame_{}/", k);
    xml += fmt::format(
        "   <Grid Name=\"snapshot_{0}\" GridType=\"Uniform\">\n    <Time Value=\"{1}\"/>\n"
        "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{2}\" NodesPerElement=\"1\">\n"
        "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"{2}\" Type=\"HyperSlab\">\n"
        "      <DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 {2}</DataItem>\n"
        " {3}     </DataItem>\n    </Topology>\n"
        "    <Geometry GeometryType=\"{5}\">\n{4}    </Geometry>\n",
        k, m_snapshot_times[k], n, item(largest, "", POINT_INDEX),
        item(n, fmt::format("{} {}", n, pointDimensions()), frame + pointsName()), pointDimensions() == 3 ? "XYZ" : "XY");
    for (const auto& c : m_parcel_columns) {
      if (!c.per_parcel || c.name == "x" || c.name == "y" || (c.name == "z" && pointDimensions() == 3)) continue;
      xml += fmt::format(
          "    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n{}    </Attribute>\n",
          c.name, item(n, "", frame + c.name));
    }
    xml += "   </Grid>\n";
  }
  return xml + "  </Grid>\n";
}

}  // namespace riser::core
