#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <vector>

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
