#pragma once
/// \file Physical constants, SI. The only place constants live (CONVENTIONS.md, pattern 5).

namespace riser::core {

inline constexpr double PI = 3.14159265358979323846;
inline constexpr double BOLTZMANN = 1.380649e-23;     ///< J/K (CODATA 2018, exact)
inline constexpr double PLANCK = 6.62607015e-34;      ///< J s (CODATA 2018, exact)
inline constexpr double PLANCK_REDUCED = PLANCK / (2.0 * PI);  ///< hbar, J s
inline constexpr double STANDARD_GRAVITY = 9.80665;  ///< m/s^2

}  // namespace riser::core
