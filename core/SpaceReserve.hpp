#pragma once
/// \file Room in a file before writing to it.
///
/// HDF5 does not survive a write that fails halfway: after a full disk (ENOSPC) or a
/// file-size limit (EFBIG) interrupted a flush, it had written a superblock that names an end
/// of file beyond the data that reached the disk, and every later open refused the file as
/// "truncated". A writer that knows how much it is about to add therefore asks for the room
/// first: the disk blocks are allocated ahead (fallocate, keeping the file's size, so HDF5's
/// view of the file does not change) and the file-size limit is checked. When either says
/// no, nothing has been written yet, and the file is intact as of its last flush.

#include <cstdint>
#include <filesystem>

namespace riser::core {

class SpaceReserve {
 public:
  /// Opens its own descriptor of the file at `path` (which must exist).
  explicit SpaceReserve(const std::filesystem::path& path);
  ~SpaceReserve();
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;

  /// Makes sure that `bytes` can be written from byte `end` on: allocates the disk blocks
  /// from the file's size (or `end`, if less) to end + bytes and checks that end + bytes is within the
  /// file-size limit (RLIMIT_FSIZE). Throws core::WriteError naming the file and the reason. On a file system
  /// that cannot allocate ahead, only the limit is checked.
  void ensure(std::uint64_t end, std::uint64_t bytes);

 private:
  std::filesystem::path m_path;
  int m_fd = -1;
  bool m_can_allocate = true;
};

}  // namespace riser::core
