#pragma once
// Bit-for-bit comparison of two run files, group by group, for the restart tests (CliTest,
// CylinderWakeTest).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/Hdf5.hpp"

namespace riser::test {

/// Every dataset under `group` of two run files: the same names, shapes and bits.
inline void expectSameDatasets(const std::filesystem::path& a, const std::filesystem::path& b,
                               const std::string& group) {
  namespace h5 = riser::core::h5;
  h5::File fa(a.string(), h5::Mode::Read), fb(b.string(), h5::Mode::Read);
  const auto names = h5::members(fa.id(), group);
  ASSERT_FALSE(names.empty()) << group;
  EXPECT_EQ(names, h5::members(fb.id(), group));
  for (const auto& name : names) {
    const auto x = h5::readArray(fa.id(), group + "/" + name), y = h5::readArray(fb.id(), group + "/" + name);
    EXPECT_EQ(x.dims, y.dims) << group << "/" << name;
    EXPECT_TRUE(x.data == y.data) << group << "/" << name << " differs";
  }
}

}  // namespace riser::test
