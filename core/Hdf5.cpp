#include "core/Hdf5.hpp"

#include <algorithm>
#include <numeric>

namespace riser::core::h5 {
namespace {

// HDF5 closes the files still open when the program exits. A file whose writes failed (disk
// full) cannot be closed, and closing it again at exit crashed riser (SIGSEGV in
// H5F__close_cb, HDF5 1.10.8) after it had reported the error. Every file riser writes is
// closed by its owner, so the library's cleanup at exit is not needed; it must be switched
// off before any other HDF5 call, hence at static initialisation.
[[maybe_unused]] const herr_t NO_CLEANUP_AT_EXIT = H5dont_atexit();

constexpr unsigned SWMR_READ_ATTEMPTS = 27;

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: cannot " + what + ": " + lastError());
  return id;
}

void checkStatus(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: cannot " + what + ": " + lastError());
}

hsize_t product(const std::vector<hsize_t>& dims) {
  return std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
}

/// Creation properties of a fixed-size array: chunked with a Fletcher32 checksum, which HDF5
/// verifies at every read, so a flipped bit in the values is an error instead of a wrong
/// number (the metadata around them carries checksums of its own in the 1.10 format). One
/// chunk holds up to 32 MiB; an empty array has nothing to check and stays contiguous.
Handle checkedLayout(const std::vector<hsize_t>& dims, std::size_t element_size) {
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (dims.empty() || product(dims) == 0) return dcpl;
  constexpr hsize_t CHUNK_BYTES = hsize_t{32} << 20;
  const hsize_t row_bytes = product(std::vector<hsize_t>(dims.begin() + 1, dims.end())) * element_size;
  std::vector<hsize_t> chunk = dims;
  chunk[0] = std::clamp<hsize_t>(CHUNK_BYTES / std::max<hsize_t>(row_bytes, 1), 1, dims[0]);
  H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_fletcher32(dcpl.id());
  return dcpl;
}

void writeTyped(hid_t loc, const std::string& name, const void* data, hid_t type,
                const std::vector<hsize_t>& dims, std::string_view units) {
  Handle space(
      check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "create dataspace"));
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, name.c_str(), H5P_DEFAULT);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  const Handle dcpl = checkedLayout(dims, H5Tget_size(type));
  Handle set(check(H5Dcreate2(loc, name.c_str(), type, space.id(), lcpl.id(), dcpl.id(), H5P_DEFAULT),
                   "create dataset '" + name + "'"));
  checkStatus(H5Dwrite(set.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write '" + name + "'");
  setAttribute(set.id(), "units", units);
}

/// File access of a new file that only this process writes (a checkpoint, post.h5): the 1.10
/// format, in which every piece of metadata (superblock, object headers, chunk indexes)
/// carries a checksum that HDF5 checks when it reads it.
Handle checkedAccess() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
  return fapl;
}

/// File access of the single writer of a file that readers may watch: the latest format
/// (SWMR needs superblock 3 and the 1.10 object formats) and no file lock (readers hold shared
/// locks, which must not stop the writer from reopening the file to record how the run ended).
Handle writerAccess(bool clear_stale_flags) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  H5Pset_file_locking(fapl.id(), false, true);
  // HDF5 refuses to open for writing a file whose superblock says that a writer has it open,
  // which is what a writer killed in SWMR mode leaves behind. h5clear clears those flags with
  // this property of every file access list (H5Fint.c, H5F_open); we do the same, since our
  // callers know no writer is alive (core/RunOutput holds the run directory's lock).
  if (clear_stale_flags && H5Pexist(fapl.id(), "clear_status_flags") > 0) {
    hbool_t clear = true;
    H5Pset(fapl.id(), "clear_status_flags", &clear);
  }
  return fapl;
}

}  // namespace

std::string lastError() {
  // The innermost message says what went wrong (not where); a failed read or write of the
  // file carries the system's reason in it ("..., error message = 'No space left on device',
  // ..."), which is what a user can act on.
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        auto* text = static_cast<std::string*>(out);
        if (text->empty() && e->desc) *text = e->desc;
        return 0;
      },
      &message);
  constexpr std::string_view SYSTEM = "error message = '";
  if (const auto at = message.find(SYSTEM); at != std::string::npos) {
    const auto from = at + SYSTEM.size();
    return message.substr(from, message.find('\'', from) - from);
  }
  return message.empty() ? "unknown HDF5 error" : message;
}

Handle::Handle(hid_t id) : m_id(id) {}
Handle::~Handle() {
  if (m_id < 0) return;
  switch (H5Iget_type(m_id)) {
    case H5I_FILE:
      H5Fclose(m_id);
      break;
    case H5I_GROUP:
      H5Gclose(m_id);
      break;
    case H5I_DATASET:
      H5Dclose(m_id);
      break;
    case H5I_DATASPACE:
      H5Sclose(m_id);
      break;
    case H5I_DATATYPE:
      H5Tclose(m_id);
      break;
    case H5I_ATTR:
      H5Aclose(m_id);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(m_id);
      break;
    default:
      H5Oclose(m_id);
      break;
  }
}
void Handle::release() { m_id = -1; }
Handle::Handle(Handle&& other) noexcept : m_id(other.m_id) { other.m_id = -1; }
Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    Handle discard(m_id);
    m_id = other.m_id;
    other.m_id = -1;
  }
  return *this;
}

File::File(const std::string& path, Mode mode) : m_path(path) {
  // Silence HDF5's own error printing: every failure is reported through h5::Error.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (mode == Mode::Read) {
    m_handle = openForReading(path);
    return;
  }
  hid_t id = -1;
  if (mode == Mode::Create || mode == Mode::CreateSwmr) {
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
    H5Pset_link_creation_order(fcpl.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    const Handle fapl = mode == Mode::CreateSwmr ? writerAccess(false) : checkedAccess();
    id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id());
  } else {
    const Handle fapl = mode == Mode::WriteSwmr ? writerAccess(true) : Handle(H5Pcreate(H5P_FILE_ACCESS));
    id = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id());
  }
  if (id < 0) throw Error("HDF5: cannot open file '" + path + "': " + lastError());
  m_handle = Handle(id);
}

void File::flush() { checkStatus(H5Fflush(m_handle.id(), H5F_SCOPE_GLOBAL), "flush '" + m_path + "'"); }

bool File::swmrCapable() const {
  H5F_info2_t info;
  checkStatus(H5Fget_info2(m_handle.id(), &info), "inspect '" + m_path + "'");
  return info.super.version >= 3;
}

void File::startSwmr() {
  if (H5Fstart_swmr_write(m_handle.id()) < 0) {
    throw Error("HDF5: cannot start SWMR writing of '" + m_path + "': " + lastError());
  }
}

Handle openForReading(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // No lock: a reader must never stand in the writer's way (the writer takes none either).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_file_locking(fapl.id(), false, true);
  // An SWMR reader retries a piece of metadata whose checksum fails, in case it caught the
  // writer halfway through writing it, sleeping 1, 2, 4, ... ns in between. HDF5's 100 tries
  // would sleep for 2^100 ns on a damaged file (riser hung on a flipped bit); 27 tries retry
  // for 0.13 s, far longer than one metadata write takes, and then report the damage.
  H5Pset_metadata_read_attempts(fapl.id(), SWMR_READ_ATTEMPTS);
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.id());
  if (id < 0) throw Error("HDF5: cannot open '" + path + "' for reading: " + lastError());
  return Handle(id);
}
void File::close() {
  if (!m_handle.valid()) return;
  // Closing writes what HDF5 still holds; a failure here (disk full) must not pass unseen.
  // A file that failed to close stays open inside HDF5, so the handle is let go either way.
  const herr_t status = H5Fclose(m_handle.id());
  m_handle.release();
  checkStatus(status, "close '" + m_path + "'");
}

std::uint64_t File::allocatedEnd() const {
  haddr_t eoa = 0;
  checkStatus(H5Fget_eoa(m_handle.id(), &eoa), "inspect '" + m_path + "'");
  return eoa;
}

Handle group(hid_t loc, const std::string& path) {
  if (path.empty() || path == ".") return Handle(H5Oopen(loc, ".", H5P_DEFAULT));
  if (H5Lexists(loc, path.c_str(), H5P_DEFAULT) > 0 || exists(loc, path)) return openGroup(loc, path);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_link_creation_order(gcpl.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  return Handle(
      check(H5Gcreate2(loc, path.c_str(), lcpl.id(), gcpl.id(), H5P_DEFAULT), "create group '" + path + "'"));
}

Handle openGroup(hid_t loc, const std::string& path) {
  return Handle(check(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), "open group '" + path + "'"));
}

bool exists(hid_t loc, const std::string& path) {
  // Check every prefix: H5Lexists fails on a path whose parent is missing.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (!prefix.empty() && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

std::vector<std::string> members(hid_t loc, const std::string& path) {
  Handle g = openGroup(loc, path);
  H5G_info_t info;
  checkStatus(H5Gget_info(g.id(), &info), "inspect group '" + path + "'");
  // Creation order where it is tracked (our files), name order otherwise.
  Handle gcpl(H5Gget_create_plist(g.id()));
  unsigned flags = 0;
  H5Pget_link_creation_order(gcpl.id(), &flags);
  const H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(g.id(), ".", index, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(g.id(), ".", index, H5_ITER_INC, k, name.data(), static_cast<std::size_t>(n) + 1,
                       H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

void setAttribute(hid_t loc, const std::string& name, std::string_view value) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), value.empty() ? 1 : value.size());
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  Handle attr(check(H5Acreate2(loc, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    "create attribute " + name));
  const std::string buffer = value.empty() ? std::string(1, '\0') : std::string(value);
  checkStatus(H5Awrite(attr.id(), type.id(), buffer.data()), "write attribute " + name);
}

void setAttribute(hid_t loc, const std::string& name, double value) {
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  Handle attr(check(H5Acreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    "create attribute " + name));
  checkStatus(H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

void setAttribute(hid_t loc, const std::string& name, std::int64_t value) {
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  Handle attr(check(H5Acreate2(loc, name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    "create attribute " + name));
  checkStatus(H5Awrite(attr.id(), H5T_NATIVE_INT64, &value), "write attribute " + name);
}

bool hasAttribute(hid_t loc, const std::string& path, const std::string& name) {
  if (path != "." && !exists(loc, path)) return false;
  return H5Aexists_by_name(loc, path.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string stringAttribute(hid_t loc, const std::string& path, const std::string& name) {
  Handle attr(check(H5Aopen_by_name(loc, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                    "open attribute " + name));
  Handle type(H5Aget_type(attr.id()));
  if (H5Tis_variable_str(type.id()) > 0) {
    char* text = nullptr;
    Handle mem(H5Tcopy(type.id()));  // same size and character set (h5py writes UTF-8)
    checkStatus(H5Aread(attr.id(), mem.id(), &text), "read attribute " + name);
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  std::string out(H5Tget_size(type.id()), '\0');
  checkStatus(H5Aread(attr.id(), type.id(), out.data()), "read attribute " + name);
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

double numberAttribute(hid_t loc, const std::string& path, const std::string& name) {
  Handle attr(check(H5Aopen_by_name(loc, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                    "open attribute " + name));
  double value = 0.0;
  checkStatus(H5Aread(attr.id(), H5T_NATIVE_DOUBLE, &value), "read attribute " + name);
  return value;
}

void writeArray(hid_t loc, const std::string& name, std::span<const double> data,
                const std::vector<hsize_t>& dims, std::string_view units) {
  if (product(dims) != data.size())
    throw Error("HDF5: '" + name + "': data size does not match its dimensions");
  writeTyped(loc, name, data.data(), H5T_IEEE_F64LE, dims, units);
}

void writeArray(hid_t loc, const std::string& name, std::span<const std::int64_t> data,
                const std::vector<hsize_t>& dims, std::string_view units) {
  if (product(dims) != data.size())
    throw Error("HDF5: '" + name + "': data size does not match its dimensions");
  writeTyped(loc, name, data.data(), H5T_STD_I64LE, dims, units);
}

Array readArray(hid_t loc, const std::string& path) {
  Handle set(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "open dataset '" + path + "'"));
  Handle space(H5Dget_space(set.id()));
  Array out;
  out.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id())));
  H5Sget_simple_extent_dims(space.id(), out.dims.data(), nullptr);
  out.data.resize(product(out.dims));
  if (!out.data.empty()) {
    checkStatus(H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()),
                "read '" + path + "'");
  }
  return out;
}

Array readFrames(hid_t loc, const std::string& path, hsize_t first, hsize_t count) {
  Handle set(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "open dataset '" + path + "'"));
  Handle space(H5Dget_space(set.id()));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  if (rank == 0 || first + count > dims[0]) throw Error("HDF5: '" + path + "': frames out of range");
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = first;
  extent[0] = count;
  H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
  Handle memory(H5Screate_simple(rank, extent.data(), nullptr));
  Array out{std::vector<double>(product(extent)), extent};
  if (!out.data.empty()) {
    checkStatus(H5Dread(set.id(), H5T_NATIVE_DOUBLE, memory.id(), space.id(), H5P_DEFAULT, out.data.data()),
                "read '" + path + "'");
  }
  return out;
}

Appendable::Appendable(hid_t loc, const std::string& name, const std::vector<hsize_t>& frame_dims,
                       std::string_view units)
    : m_name(name), m_frame_dims(frame_dims), m_frame_size(product(frame_dims)) {
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{1};
  for (hsize_t d : frame_dims) {
    dims.push_back(d);
    max_dims.push_back(d);
    chunk.push_back(d);
  }
  // Scalar frames (time series) and short rows (positions x, y) are chunked by about 1024
  // values; fields frame by frame, each frame one chunk (frameOffset).
  if (frame_dims.size() < 2) chunk[0] = std::max<hsize_t>(1, 1024 / m_frame_size);
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()),
                     "create dataspace"));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  m_dataset = Handle(
      check(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.id(), lcpl.id(), dcpl.id(), H5P_DEFAULT),
            "create dataset '" + name + "'"));
  setAttribute(m_dataset.id(), "units", units);
}

Appendable Appendable::open(hid_t loc, const std::string& name) {
  Appendable a;
  a.m_name = name;
  a.m_dataset = Handle(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'"));
  Handle space(H5Dget_space(a.m_dataset.id()));
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id())));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  a.m_frames = dims[0];
  a.m_frame_dims.assign(dims.begin() + 1, dims.end());
  a.m_frame_size = product(a.m_frame_dims);
  return a;
}

void Appendable::append(std::span<const double> frames) {
  if (frames.size() % m_frame_size != 0) throw Error("HDF5: appended frame has the wrong size");
  const hsize_t n = frames.size() / m_frame_size;
  if (n == 0) return;
  std::vector<hsize_t> dims{m_frames + n}, start{m_frames}, count{n};
  for (hsize_t d : m_frame_dims) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  checkStatus(H5Dset_extent(m_dataset.id(), dims.data()), "extend '" + m_name + "'");
  Handle space(H5Dget_space(m_dataset.id()));
  H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle memory(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  checkStatus(
      H5Dwrite(m_dataset.id(), H5T_NATIVE_DOUBLE, memory.id(), space.id(), H5P_DEFAULT, frames.data()),
      "append to '" + m_name + "'");
  m_frames += n;
}

std::uint64_t Appendable::frameOffset(hsize_t k) const {
  if (m_frame_dims.empty() || k >= m_frames)
    throw Error("HDF5: frame " + std::to_string(k) + " has no chunk of its own");
  std::vector<hsize_t> offset(m_frame_dims.size() + 1, 0);
  offset[0] = k;
  unsigned filter_mask = 0;
  haddr_t address = HADDR_UNDEF;
  hsize_t bytes = 0;
  checkStatus(H5Dget_chunk_info_by_coord(m_dataset.id(), offset.data(), &filter_mask, &address, &bytes),
              "locate a frame of '" + m_name + "'");
  // Unflushed frames have no address yet; a chunk of another size is not one frame. The
  // address counts from the superblock, which is at byte 0 (our files have no user block).
  if (address == HADDR_UNDEF || bytes != m_frame_size * sizeof(double) || filter_mask != 0) {
    throw Error("HDF5: frame " + std::to_string(k) + " is not stored as one chunk yet");
  }
  return address;
}

void Appendable::truncate(hsize_t frames) {
  if (frames >= m_frames) return;
  std::vector<hsize_t> dims{frames};
  for (hsize_t d : m_frame_dims) dims.push_back(d);
  checkStatus(H5Dset_extent(m_dataset.id(), dims.data()), "truncate '" + m_name + "'");
  m_frames = frames;
}

void writeCounts(hid_t loc, const std::string& name, std::span<const std::uint64_t> counts) {
  const std::vector<std::int64_t> v(counts.begin(), counts.end());
  writeArray(loc, name, std::span<const std::int64_t>(v), {v.size()}, "count");
}

std::vector<std::uint64_t> readCounts(hid_t loc, const std::string& path) {
  // Read as int64, the type they are stored as, and converted modulo 2^64 (C++20): exact for
  // every value, also for keys above 2^63 that the file holds as negative numbers (DEM wall
  // and obstacle keys). Through double, those lost bits above 2^53 and a negative one cast
  // to uint64 was undefined (UBSan).
  Handle set(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "open dataset '" + path + "'"));
  Handle space(H5Dget_space(set.id()));
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id())));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  std::vector<std::int64_t> stored(product(dims));
  if (!stored.empty()) {
    checkStatus(H5Dread(set.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.data()),
                "read '" + path + "'");
  }
  return std::vector<std::uint64_t>(stored.begin(), stored.end());
}

void setCount(hid_t loc, const std::string& name, std::uint64_t value) {
  setAttribute(loc, name, static_cast<std::int64_t>(value));
}

std::uint64_t countAttribute(hid_t loc, const std::string& name) {
  return static_cast<std::uint64_t>(numberAttribute(loc, ".", name));
}

}  // namespace riser::core::h5
