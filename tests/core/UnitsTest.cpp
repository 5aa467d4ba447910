#include <gtest/gtest.h>

#include <stdexcept>

#include "core/Units.hpp"

using riser::core::parseQuantity;
using riser::core::parseUnit;

TEST(Units, PrefixedLengths) {
  EXPECT_DOUBLE_EQ(parseQuantity("1 um").value, 1e-6);
  EXPECT_DOUBLE_EQ(parseQuantity("50 mm").value, 0.05);
  EXPECT_DOUBLE_EQ(parseQuantity("0.4 nm").value, 4e-10);
  EXPECT_DOUBLE_EQ(parseQuantity("75 cm").value, 0.75);
  EXPECT_EQ(parseQuantity("1 um").dimension.str(), "m");
}

TEST(Units, CompoundUnits) {
  EXPECT_DOUBLE_EQ(parseQuantity("46 cm/s").value, 0.46);
  EXPECT_EQ(parseQuantity("46 cm/s").dimension, parseUnit("m/s").dimension);
  EXPECT_DOUBLE_EQ(parseQuantity("1.6 g/cm^3").value, 1600.0);
  EXPECT_EQ(parseUnit("Pa s").dimension, parseUnit("kg m^-1 s^-1").dimension);
  EXPECT_EQ(parseUnit("kg/m^2/s").dimension, parseUnit("kg m^-2 s^-1").dimension);
  EXPECT_EQ(parseUnit("kg/m^2 s").dimension, parseUnit("kg m^-2 s^-1").dimension);
  EXPECT_DOUBLE_EQ(parseQuantity("1.8e-2 mPa s").value, 1.8e-5);
  EXPECT_DOUBLE_EQ(parseQuantity("3e15 Hz").value, 3e15);
  EXPECT_DOUBLE_EQ(parseQuantity("5 GPa").value, 5e9);
  EXPECT_EQ(parseUnit("1/s").dimension, parseUnit("Hz").dimension);
}

TEST(Units, BareNumberIsDimensionless) {
  const auto q = parseQuantity("1e-19");
  EXPECT_DOUBLE_EQ(q.value, 1e-19);
  EXPECT_EQ(q.dimension.str(), "1");
}

TEST(Units, RejectsUnknownUnitsAndGarbage) {
  EXPECT_THROW(parseQuantity("1 furlong"), std::invalid_argument);
  EXPECT_THROW(parseQuantity("abc"), std::invalid_argument);
  EXPECT_THROW(parseQuantity("2 m^x"), std::invalid_argument);
}

// Issue #24: "1/m^-2147483648" negated INT_MIN and large exponents overflowed the int
// dimension sums (undefined behaviour). No unit needs more than 12.
TEST(Units, RejectsExponentsBeyondTwelve) {
  EXPECT_EQ(parseUnit("m^12").dimension.exponent[1], 12);
  EXPECT_EQ(parseUnit("1/m^12").dimension.exponent[1], -12);
  EXPECT_THROW(parseUnit("m^13"), std::invalid_argument);
  EXPECT_THROW(parseUnit("1/m^-2147483648"), std::invalid_argument);
  EXPECT_THROW(parseUnit("L^2147483647"), std::invalid_argument);
}
