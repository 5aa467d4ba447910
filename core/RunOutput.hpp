#pragma once
/// \file The run directory: `run.h5` (HDF5, layout in docs/output-format.md), the XDMF
/// sidecar `run.xmf` for ParaView, `config.yaml` and the writer's lock `run.lock`.
///
/// Never lose a user's work: the HDF5 file is written as `run.h5.partial` and flushed at
/// every sample, so a crash keeps everything up to the last sample; finish() records the
/// final status and renames it to `run.h5` (rename is atomic on POSIX). Text files are
/// written to a temporary name and renamed the same way.
///
/// Let users watch the run: every object of the file is declared before the first sample,
/// which switches the file to HDF5's SWMR mode (core/Hdf5.hpp). From then on the file only
/// grows, and any number of readers (h5py with swmr=True, `riser post`, `riser status`) may
/// open it at any moment and see it as of the last sample, without disturbing the run.
/// Parcel snapshots, whose sizes are known only when they are taken, are declared as empty
/// groups (planParcelSnapshots) and filled as the run reaches them; the groups are created a
/// batch at a time, each batch in a moment out of SWMR mode (as is the final status).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/Grid.hpp"
#include "core/Hdf5.hpp"
#include "core/RunLock.hpp"
#include "core/SpaceReserve.hpp"

namespace riser::core {

/// `format_version` of the run.h5 this code writes (docs/output-format.md); readers refuse a
/// newer one, whose layout they cannot know.
inline constexpr std::int64_t RUN_FORMAT_VERSION = 1;

/// Writes `text` to `path` atomically (temporary file in the same directory, then rename).
/// On failure (disk full) `path` keeps what it held, no temporary is left, and
/// core::WriteError names the file.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// Creates `dir` (and its parents) if needed and checks that a file can be made in it, so
/// that a run or sweep that could not save its results is refused before it computes
/// anything. Throws core::BadFile naming the directory and the system's reason.
void prepareOutputDirectory(const std::filesystem::path& dir);

/// Name and units of one column of a parcel snapshot.
struct ColumnSpec {
  std::string name;
  std::string units;
  /// One value per parcel (shown on the parcels in run.xmf); false for a column of another
  /// length, such as a size distribution. The parcels' positions are the columns x and y.
  bool per_parcel = true;
};

/// One named column of a parcel snapshot, with its values.
struct ParcelColumn {
  std::string name;
  std::string units;
  std::span<const double> values;
};

enum class RunStatus { Running, Completed, Failed, Interrupted };

/// How many samples of each kind a checkpoint had written: a restarted run truncates the
/// file to these and appends from there.
struct ResumePoint {
  hsize_t series = 0;   ///< time-series samples
  hsize_t fields = 0;   ///< field frames
  hsize_t parcels = 0;  ///< parcel snapshots
};

class RunOutput {
 public:
  /// Creates `dir` and `run.h5.partial` in it, and takes the directory's lock. Refuses
  /// (std::runtime_error) a directory that already holds a run unless `overwrite`, and one
  /// that another process is writing in any case.
  RunOutput(const std::filesystem::path& dir, const Grid& grid, bool overwrite);
  /// Reopens the run in `dir` (run.h5 or run.h5.partial, also one left by a killed process)
  /// to continue it from a checkpoint: every dataset is truncated to `at`, the parcel
  /// snapshots after it are dropped, the status is set back to running.
  RunOutput(const std::filesystem::path& dir, const Grid& grid, const ResumePoint& at);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  // Declarations: before the first sample (they throw std::logic_error after it).

  /// Stores the resolved and original configuration (and writes config.yaml).
  void writeConfig(const std::string& resolved_yaml, const std::string& input_text,
                   const std::string& source);
  /// Scalar attributes of a group, e.g. particle properties: attributes("particles", {{"diameter", 1e-6}}).
  void attributes(const std::string& group, const std::map<std::string, double>& values);
  /// String attributes of a group: textAttributes("collision", {{"radial_distribution", "one"}}).
  void textAttributes(const std::string& group, const std::map<std::string, std::string>& values);

  /// Declares a time series (before its first sample).
  void addSeries(const std::string& name, const std::string& units);
  /// Declares a cell field [ny, nx].
  void addField(const std::string& name, const std::string& units);
  /// Declares the parcel snapshots still to come, at `times`, each with `columns`: their
  /// groups /parcels/frame_<k> are created empty ahead of the samples, because SWMR allows no
  /// new object while readers may watch. finish() deletes those the run did not reach.
  void planParcelSnapshots(const std::vector<double>& times, const std::vector<ColumnSpec>& columns);

  // Samples: the first one ends the declarations. Each one first reserves the room it needs
  // in the file (core/SpaceReserve.hpp): on a full disk or at the file-size limit it throws
  // core::WriteError, naming the file, before writing anything, and the file stays complete
  // as of the last flush, with room left for finish() to record that the run failed.

  /// Appends one sample of every declared series; a missing or unknown name throws.
  void appendSeries(double time, const std::map<std::string, double>& values);
  /// Appends one frame of every declared field (each of grid.cells() values).
  void appendFields(double time, const std::map<std::string, std::span<const double>>& fields);
  /// Fills the next planned parcel snapshot; `time` and the columns must be the planned ones.
  void appendParcels(double time, const std::vector<ParcelColumn>& columns);

  /// Flushes HDF5 to disk (called after each sample): what readers see from now on.
  /// Rewrites run.xmf with the frames written so far, at most every 30 s.
  void flush();
  /// Records the final status, closes and renames run.h5.partial to run.h5, releases the
  /// lock. Idempotent. After a write that failed (core::WriteError from a sample or flush)
  /// it only releases the lock: run.h5.partial stays as it is, and no run.h5 appears.
  void finish(RunStatus status, const std::string& message);

  const std::filesystem::path& directory() const { return m_dir; }
  std::filesystem::path h5Path() const;
  std::size_t fieldFrames() const;
  /// Samples written so far (what a checkpoint records).
  ResumePoint written() const;
  /// True once a write failed inside HDF5 (not merely refused for want of room): the file is
  /// then left as it is and never renamed to run.h5.
  bool damaged() const { return m_damaged; }
  /// True for an output reopened to continue a run (its datasets are already declared).
  bool resumed() const { return m_resumed; }
  /// True once the file is in SWMR mode (after the first sample). A run continued from a
  /// file written before riser used SWMR stays out of it: readers then need the writer gone.
  bool watchable() const { return m_swmr; }

 private:
  void writeGrid();
  /// Starts reserving room in the file just opened (and checks there is room to finish).
  void startReserving();
  /// Reserves room for `bytes` of samples more, and the metadata margin beyond them.
  void room(std::uint64_t bytes);
  /// Flushes HDF5 and learns how much metadata the flush added beyond the samples.
  void flushFile();
  /// Runs `write`; an h5::Error in it marks the file damaged and becomes core::WriteError.
  template <class Write>
  void guarded(Write&& write);
  void writeSeries(double time, const std::map<std::string, double>& values);
  void writeFields(double time, const std::map<std::string, std::span<const double>>& fields);
  /// The status attributes, the unreached snapshots dropped, the file closed.
  void recordStatus(RunStatus status, const std::string& message);
  void requireDeclaring(const std::string& what) const;
  /// Ends the declarations: the file switches to SWMR mode if its format allows.
  void seal();
  /// Creates the next batch of empty snapshot groups (the file must be out of SWMR mode).
  void createSnapshotGroups();
  /// Throws std::logic_error unless the next planned snapshot has this time and these columns.
  void requirePlanned(double time, const std::vector<ParcelColumn>& columns) const;
  /// Makes the next batch of snapshot groups when the next snapshot has none.
  void makeRoomForSnapshot();
  /// Leaves SWMR mode: closes the file and reopens it as a plain writer, datasets included.
  void reopenAsPlainWriter();
  void dropUnreachedSnapshots();
  /// File offsets of the field frames not located yet (for run.xmf).
  void locateFrames();
  /// run.xmf for the frames written: the fields as raw bytes of `h5_name` at their chunks'
  /// offsets (frameOffset); when the file is out of SWMR mode, the parcel snapshots too, as
  /// HDF5 datasets.
  void writeXdmf(const std::string& h5_name) const;
  /// Column `name` of a snapshot, or nullptr.
  static const ParcelColumn* column(const std::vector<ParcelColumn>& columns, const std::string& name);
  /// True if the planned snapshots have columns x and y: their parcels are drawn in run.xmf.
  bool snapshotsHavePositions() const;
  /// 3 when the snapshots have a z column (parcels in a slab), else 2: the components of the
  /// point rows run.xmf draws, stored as frame_k/xyz or frame_k/xy.
  hsize_t pointDimensions() const;
  const char* pointsName() const;
  /// A snapshot's positions as rows (x, y) and the point numbers they need, for run.xmf.
  void writePoints(const std::string& group, std::span<const double> x, std::span<const double> y,
                   std::span<const double> z);
  /// The temporal collection of field frames of run.xmf.
  std::string fieldsXdmf(const std::string& h5_name) const;
  /// The temporal collection of parcel snapshots of run.xmf (points with their columns).
  std::string parcelsXdmf(const std::string& h5_name) const;

  std::filesystem::path m_dir;
  Grid m_grid;
  std::unique_ptr<RunLock> m_lock;
  std::unique_ptr<h5::File> m_file;
  std::unique_ptr<SpaceReserve> m_reserve;
  std::uint64_t m_unflushed = 0;    // bytes of samples written since the last flush
  std::uint64_t m_flushed_end = 0;  // end of the file's allocated space at the last flush
  std::uint64_t m_overhead = 0;     // the most metadata one flush has added, bytes
  std::vector<std::pair<std::string, h5::Appendable>> m_series;  // "time" first
  std::vector<std::pair<std::string, h5::Appendable>> m_fields;  // "time" first, then fields
  std::vector<std::string> m_field_names;
  std::vector<double> m_frame_times;  // kept for the XDMF sidecar after the file is closed
  std::vector<double> m_snapshot_times;          // of the parcel snapshots written, for the sidecar
  std::vector<std::uint64_t> m_snapshot_points;  // parcels drawn in run.xmf (0: none, or no xy)
  std::vector<std::vector<std::uint64_t>> m_frame_offsets;  // [frame][field], for run.xmf
  std::chrono::steady_clock::time_point m_xdmf_written{};
  std::size_t m_xdmf_frames = 0;
  h5::Appendable m_parcel_times;
  std::size_t m_parcel_frames = 0;      // snapshots written
  std::vector<double> m_planned_times;  // of snapshots m_plan_first, m_plan_first + 1, ...
  std::size_t m_plan_first = 0;
  std::size_t m_snapshot_groups = 0;  // snapshot groups in the file, written or empty
  std::vector<ColumnSpec> m_parcel_columns;
  bool m_sealed = false;
  bool m_swmr = false;
  bool m_finished = false;
  bool m_renamed = false;  // run.h5.partial became run.h5
  bool m_damaged = false;  // a write failed inside HDF5: the file is left as it is
  bool m_resumed = false;
};

std::string toString(RunStatus status);

}  // namespace riser::core
