#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "core/Hdf5.hpp"

namespace h5 = riser::core::h5;

TEST(Hdf5, ArraysAttributesAndAppendablesRoundTrip) {
  const std::string path = (std::filesystem::temp_directory_path() / "riser_hdf5_test.h5").string();
  {
    h5::File f(path, h5::Mode::Create);
    h5::setAttribute(f.id(), "format", std::string_view("riser-dsmc run"));
    h5::setAttribute(f.id(), "format_version", std::int64_t{1});
    auto g = h5::group(f.id(), "grid");
    const std::vector<double> x{0.5, 1.5, 2.5};
    h5::writeArray(g.id(), "x", x, {3}, "m");
    h5::setAttribute(g.id(), "dx", 1.0);
    h5::Appendable series(f.id(), "time_series/time", {}, "s");
    h5::Appendable field(f.id(), "fields/solids_fraction", {2, 3}, "1");
    for (int k = 0; k < 2000; ++k) series.append(0.001 * k);
    const std::vector<double> frame{1, 2, 3, 4, 5, 6};
    field.append(frame);
    field.append(frame);
    f.flush();
  }
  h5::File f(path, h5::Mode::Read);
  EXPECT_EQ(h5::stringAttribute(f.id(), ".", "format"), "riser-dsmc run");
  EXPECT_DOUBLE_EQ(h5::numberAttribute(f.id(), ".", "format_version"), 1.0);
  EXPECT_DOUBLE_EQ(h5::numberAttribute(f.id(), "grid", "dx"), 1.0);
  const auto x = h5::readArray(f.id(), "grid/x");
  EXPECT_EQ(x.data, (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_EQ(h5::stringAttribute(f.id(), "grid/x", "units"), "m");
  const auto t = h5::readArray(f.id(), "time_series/time");
  ASSERT_EQ(t.size(), 2000u);
  EXPECT_DOUBLE_EQ(t.data[1999], 1.999);
  const auto field = h5::readArray(f.id(), "fields/solids_fraction");
  EXPECT_EQ(field.dims, (std::vector<hsize_t>{2, 2, 3}));
  const auto second = h5::readFrames(f.id(), "fields/solids_fraction", 1, 1);
  EXPECT_EQ(second.data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(h5::members(f.id(), "/"), (std::vector<std::string>{"grid", "time_series", "fields"}));
  EXPECT_TRUE(h5::exists(f.id(), "fields/solids_fraction"));
  EXPECT_FALSE(h5::exists(f.id(), "nothing/here"));
  std::remove(path.c_str());
}

TEST(Hdf5, AppendableReopensAndTruncates) {
  const std::string path = (std::filesystem::temp_directory_path() / "riser_hdf5_reopen.h5").string();
  {
    h5::File f(path, h5::Mode::Create);
    h5::Appendable s(f.id(), "s", {}, "1");
    for (int k = 0; k < 10; ++k) s.append(k);
  }
  {
    h5::File f(path, h5::Mode::ReadWrite);
    auto s = h5::Appendable::open(f.id(), "s");
    EXPECT_EQ(s.frames(), 10u);
    s.truncate(4);
    s.append(42.0);
  }
  h5::File f(path, h5::Mode::Read);
  EXPECT_EQ(h5::readArray(f.id(), "s").data, (std::vector<double>{0, 1, 2, 3, 42}));
  std::remove(path.c_str());
}

TEST(Hdf5, OpeningAMissingFileThrows) {
  EXPECT_THROW(h5::File("/nonexistent/x.h5", h5::Mode::Read), h5::Error);
}

TEST(Hdf5, AppendableTakesSeveralScalarFramesAtOnce) {
  const std::string path = (std::filesystem::temp_directory_path() / "riser_hdf5_column.h5").string();
  {
    h5::File f(path, h5::Mode::Create);
    h5::Appendable column(f.id(), "x", {}, "m");
    column.append(std::vector<double>{1, 2, 3});
    column.append(std::vector<double>{});  // an empty snapshot adds nothing
    column.append(4.0);
    EXPECT_EQ(column.frames(), 4u);
    h5::Appendable field(f.id(), "f", {2}, "1");
    field.append(std::vector<double>{1, 2, 3, 4});  // two frames
    EXPECT_EQ(field.frames(), 2u);
    EXPECT_THROW(field.append(std::vector<double>{1, 2, 3}), h5::Error);
  }
  h5::File f(path, h5::Mode::Read);
  EXPECT_EQ(h5::readArray(f.id(), "x").data, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(h5::readArray(f.id(), "f").dims, (std::vector<hsize_t>{2, 2}));
  std::remove(path.c_str());
}

namespace {

/// Blocks until the other process writes one byte to `fd` (returns false if it died first).
bool waitFor(int fd) {
  char byte = 0;
  return ::read(fd, &byte, 1) == 1;
}
void notify(int fd) {
  const char byte = 1;
  if (::write(fd, &byte, 1) != 1) ::_exit(9);
}

/// Frame k of the test field: six values that differ from every other frame's.
std::vector<double> frameValues(int k) { return {k + 0.1, k + 0.2, k + 0.3, k + 0.4, k + 0.5, k + 0.6}; }

/// An SWMR writer in a child process: 3 frames, a signal, 2 more, a signal, then it dies
/// without closing the file (as under SIGKILL) when told to.
[[noreturn]] void swmrWriter(const std::string& path, int ready, int go) {
  h5::File f(path, h5::Mode::CreateSwmr);
  h5::setAttribute(f.id(), "status", std::string_view("running"));
  h5::Appendable field(f.id(), "fields/f", {2, 3}, "1");
  h5::Appendable time(f.id(), "fields/time", {}, "s");
  f.startSwmr();
  for (int k = 0; k < 5; ++k) {
    field.append(frameValues(k));
    time.append(0.1 * k);
    f.flush();
    if (k == 2 || k == 4) {
      notify(ready);
      if (!waitFor(go)) ::_exit(8);
    }
  }
  ::_exit(0);
}

/// What a reader sees: the frames, each checked, also read as raw bytes at frameOffset()
/// (how run.xmf lets ParaView read a file HDF5 would refuse it while the writer holds it).
void expectFrames(const std::string& path, int frames) {
  h5::File f(path, h5::Mode::Read);
  const auto field = h5::readArray(f.id(), "fields/f");
  ASSERT_EQ(field.dims, (std::vector<hsize_t>{static_cast<hsize_t>(frames), 2, 3}));
  EXPECT_EQ(h5::readArray(f.id(), "fields/time").size(), static_cast<std::size_t>(frames));
  const auto set = h5::Appendable::open(f.id(), "fields/f");
  std::ifstream raw(path, std::ios::binary);
  for (int k = 0; k < frames; ++k) {
    EXPECT_EQ(std::vector<double>(field.data.begin() + 6 * k, field.data.begin() + 6 * k + 6),
              frameValues(k));
    std::vector<double> bytes(6);
    raw.seekg(static_cast<std::streamoff>(set.frameOffset(k)));
    raw.read(reinterpret_cast<char*>(bytes.data()), 6 * sizeof(double));
    EXPECT_EQ(bytes, frameValues(k)) << "frame " << k;
  }
}

/// Whether HDF5 opens the file with plain flags (no SWMR), as ParaView's HDF5 and h5py's default do.
bool plainOpenWorks(const std::string& path, unsigned flags) {
  const hid_t id = H5Fopen(path.c_str(), flags, H5P_DEFAULT);
  if (id >= 0) H5Fclose(id);
  return id >= 0;
}

}  // namespace

// The writer holds the file in SWMR mode: a reader opens it at any moment and sees every
// flushed frame, also after the writer died without closing it; the next writer reopens it.
TEST(Hdf5, SwmrReadersSeeAConsistentFileWhileItIsWrittenAndAfterTheWriterDies) {
  const std::string path = (std::filesystem::temp_directory_path() / "riser_hdf5_swmr.h5").string();
  std::remove(path.c_str());
  int ready[2], go[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) swmrWriter(path, ready[1], go[0]);
  ASSERT_TRUE(waitFor(ready[0]));
  expectFrames(path, 3);
  EXPECT_FALSE(plainOpenWorks(path, H5F_ACC_RDONLY));  // why Mode::Read is an SWMR reader
  notify(go[1]);
  ASSERT_TRUE(waitFor(ready[0]));
  expectFrames(path, 5);  // a second reader, after more frames
  notify(go[1]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Dead without closing: the superblock still says "open for SWMR writing".
  expectFrames(path, 5);
  EXPECT_FALSE(plainOpenWorks(path, H5F_ACC_RDWR));
  {
    h5::File f(path, h5::Mode::WriteSwmr);  // clears the dead writer's flags
    EXPECT_TRUE(f.swmrCapable());
    h5::Appendable::open(f.id(), "fields/f").append(frameValues(5));
    h5::Appendable::open(f.id(), "fields/time").append(0.5);
  }
  EXPECT_TRUE(plainOpenWorks(path, H5F_ACC_RDONLY));  // closed cleanly: any reader gets in
  expectFrames(path, 6);
  std::remove(path.c_str());
}

TEST(Hdf5, FilesOfTheOldFormatAreNotSwmrCapable) {
  const std::string path = (std::filesystem::temp_directory_path() / "riser_hdf5_old.h5").string();
  // HDF5's default format, as riser wrote before it used SWMR.
  h5::Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  h5::File f(path, h5::Mode::WriteSwmr);
  EXPECT_FALSE(f.swmrCapable());
  EXPECT_THROW(f.startSwmr(), h5::Error);
}
