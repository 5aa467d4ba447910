#pragma once
/// \file A thin RAII layer over the HDF5 C API: files, groups, arrays with a `units`
/// attribute, appendable (unlimited first dimension) datasets, attributes, and readers.
/// Used by the run output, by the checkpoint group each module saves and restores, and by
/// postproc/ (reading).
///
/// Files that other processes read while they are written use HDF5's single-writer /
/// multiple-reader mode (SWMR): the writer creates every object, then calls
/// File::startSwmr(); from then on it only appends, and a reader that opens the file with
/// Mode::Read sees a consistent file as of the writer's last flush, at any moment.

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace riser::core::h5 {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What HDF5 said about its last failure: the system's reason when a read or write of the
/// file failed ("No space left on device"), else HDF5's innermost message.
std::string lastError();

/// Owns one hid_t and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return m_id; }
  bool valid() const { return m_id >= 0; }
  /// Forgets the id without closing it (it was closed, or failed to close, already).
  void release();

 private:
  hid_t m_id = -1;
};

enum class Mode {
  /// A new file (truncates an existing one) in the 1.10 format, whose metadata carries
  /// checksums; its fixed-size arrays carry Fletcher32 checksums (writeArray).
  Create,
  Read,       ///< read-only, as an SWMR reader: also a file that another process is writing
  ReadWrite,  ///< an existing file
  /// A new file in the latest format (SWMR needs it), ready for startSwmr(). No file lock:
  /// the caller guarantees a single writer, and readers' shared locks must not stop it.
  CreateSwmr,
  /// An existing file this process is the only writer of, for changes before startSwmr()
  /// or after the SWMR phase (latest format for new objects, no file lock). The consistency
  /// flags a killed SWMR writer left in the superblock are cleared.
  WriteSwmr,
};

class File {
 public:
  /// Create truncates; the other modes open an existing file. Throws h5::Error.
  File(const std::string& path, Mode mode);
  hid_t id() const { return m_handle.id(); }
  /// Writes all buffers to disk (called at every sample so a crash loses nothing earlier).
  void flush();
  /// True if the file format allows SWMR (superblock version 3, written by HDF5 >= 1.10 in
  /// the latest format); files written before riser used SWMR do not.
  bool swmrCapable() const;
  /// Switches a file opened with CreateSwmr or WriteSwmr to SWMR writing: readers may open
  /// it from now on; no object or attribute may be created or deleted until it is closed.
  void startSwmr();
  /// Closes the file; throws h5::Error if HDF5 could not write what it still held.
  void close();
  /// End of the space HDF5 has allocated in the file, bytes (where the next new data goes).
  std::uint64_t allocatedEnd() const;
  const std::string& path() const { return m_path; }

 private:
  Handle m_handle;
  std::string m_path;
};

/// Opens the group at `path` (slash-separated, relative to loc), creating it and its parents.
Handle group(hid_t loc, const std::string& path);
/// Opens an existing group.
Handle openGroup(hid_t loc, const std::string& path);
bool exists(hid_t loc, const std::string& path);
/// Names of the members of a group, in creation order.
std::vector<std::string> members(hid_t loc, const std::string& path);

void setAttribute(hid_t loc, const std::string& name, std::string_view value);
void setAttribute(hid_t loc, const std::string& name, double value);
void setAttribute(hid_t loc, const std::string& name, std::int64_t value);
/// Attribute of the object at `path` (relative to loc; "." for loc itself).
std::string stringAttribute(hid_t loc, const std::string& path, const std::string& name);
double numberAttribute(hid_t loc, const std::string& path, const std::string& name);
bool hasAttribute(hid_t loc, const std::string& path, const std::string& name);

/// Writes a fixed-size array of doubles with dimensions `dims` and a `units` attribute. Its
/// values carry a Fletcher32 checksum, which every read verifies (a damaged value is an
/// h5::Error, never a wrong number).
void writeArray(hid_t loc, const std::string& name, std::span<const double> data,
                const std::vector<hsize_t>& dims, std::string_view units);
void writeArray(hid_t loc, const std::string& name, std::span<const std::int64_t> data,
                const std::vector<hsize_t>& dims, std::string_view units);

/// A one-dimensional array of counts (stored as int64, `units` = count), and its reader.
void writeCounts(hid_t loc, const std::string& name, std::span<const std::uint64_t> counts);
std::vector<std::uint64_t> readCounts(hid_t loc, const std::string& path);
/// An integer attribute of `loc` itself (checkpoints store step counts and totals this way).
void setCount(hid_t loc, const std::string& name, std::uint64_t value);
std::uint64_t countAttribute(hid_t loc, const std::string& name);

/// Opens `path` read-only as an SWMR reader without a file lock (Mode::Read): works on a
/// closed file, on one an SWMR writer holds (or held when it was killed), and on a file of the
/// old format. Throws h5::Error.
Handle openForReading(const std::string& path);

/// A whole dataset read as doubles, with its dimensions.
struct Array {
  std::vector<double> data;
  std::vector<hsize_t> dims;
  std::size_t size() const { return data.size(); }
};
Array readArray(hid_t loc, const std::string& path);
/// Frames [first, first + count) of a dataset along its first dimension.
Array readFrames(hid_t loc, const std::string& path, hsize_t first, hsize_t count);

/// A dataset of doubles that grows along its first dimension, one frame at a time.
/// A frame has `frame_dims` (empty for a scalar time series).
class Appendable {
 public:
  Appendable() = default;
  Appendable(hid_t loc, const std::string& name, const std::vector<hsize_t>& frame_dims,
             std::string_view units);
  /// Opens an existing appendable dataset (to continue a restarted run).
  static Appendable open(hid_t loc, const std::string& name);
  /// Appends one frame, or several whole frames at once (a column of values to a dataset
  /// of scalar frames).
  void append(std::span<const double> frames);
  void append(double value) { append(std::span<const double>(&value, 1)); }
  /// Drops frames beyond `frames` (restart from a checkpoint taken earlier).
  void truncate(hsize_t frames);
  hsize_t frames() const { return m_frames; }
  bool valid() const { return m_dataset.valid(); }
  /// Byte offset in the file of frame k, whose values (little-endian doubles, row-major) are
  /// stored contiguously there: each frame of a dataset of 2-D frames is one unfiltered
  /// chunk, which HDF5 never moves. Valid once the frame has been flushed; lets a reader
  /// that cannot use HDF5 (ParaView's XDMF reader on a file in SWMR mode) read the frame.
  std::uint64_t frameOffset(hsize_t k) const;

 private:
  std::string m_name;  // for messages
  Handle m_dataset;
  std::vector<hsize_t> m_frame_dims;
  hsize_t m_frame_size = 1;
  hsize_t m_frames = 0;
};

}  // namespace riser::core::h5
