#pragma once
/// \file Physical quantities with units at the edge of the code (CONVENTIONS.md, pattern 5).
///
/// Input may say `diameter: 1 um` or `viscosity: 1.8e-5 Pa s`; parseQuantity() turns the
/// text into an SI value and its dimension, and the configuration checks that dimension
/// against the one the key expects. Inside the code everything is SI.

#include <array>
#include <string>
#include <string_view>

namespace riser::core {

/// Exponents of the SI base dimensions: mass, length, time, temperature.
struct Dimension {
  std::array<int, 4> exponent{0, 0, 0, 0};
  bool operator==(const Dimension&) const = default;
  /// Human-readable form in base units, e.g. "kg m^-1 s^-1".
  std::string str() const;
};

/// An SI value with its dimension.
struct Quantity {
  double value = 0.0;
  Dimension dimension;
};

/// Parses a unit expression such as "m/s", "kg m^-2 s^-1", "Pa s", "1/s", "um", "g/cm^3".
/// Throws std::invalid_argument naming the part it does not understand.
Quantity parseUnit(std::string_view unit);

/// Parses "<number> [unit]" (e.g. "46 cm/s", "1e-19 J", "0.6"). A bare number is dimensionless.
Quantity parseQuantity(std::string_view text);

}  // namespace riser::core
