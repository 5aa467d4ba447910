#pragma once
/// \file Physical constants, SI. The only place constants live (CONVENTIONS.md, pattern 5),
/// and the sphere volume and mass every module uses.

namespace riser::core {

inline constexpr double PI = 3.14159265358979323846;
inline constexpr double BOLTZMANN = 1.380649e-23;     ///< J/K (CODATA 2018, exact)
inline constexpr double PLANCK = 6.62607015e-34;      ///< J s (CODATA 2018, exact)
inline constexpr double PLANCK_REDUCED = PLANCK / (2.0 * PI);  ///< hbar, J s
inline constexpr double STANDARD_GRAVITY = 9.80665;  ///< m/s^2
inline constexpr double MOLAR_GAS_CONSTANT = 8.314462618;  ///< J/(mol K) (CODATA 2018, exact: N_A k)
/// Dry air: molar mass (U.S. Standard Atmosphere 1976, M_0) and the heat-capacity ratio
/// of a diatomic ideal gas, 7/5; for the speed of sound of the Mach-number check.
inline constexpr double AIR_MOLAR_MASS = 28.9644e-3;  ///< kg/mol
inline constexpr double AIR_HEAT_CAPACITY_RATIO = 1.4;

/// Volume of `count` spheres of diameter d, count pi d^3 / 6 (m^3; one sphere by default).
/// Evaluated left to right in this order: results are bit-identical to the code before the
/// helper only because every caller multiplied in this order (pi/6 d^3 rounds differently).
inline constexpr double sphereVolume(double d, double count = 1.0) { return count * PI * d * d * d / 6.0; }

/// Mass of `count` spheres of diameter d and density rho, count rho pi d^3 / 6 (kg), in the
/// same order as sphereVolume (so rho * sphereVolume(d) is a different rounding, kept apart).
inline constexpr double sphereMass(double d, double density, double count = 1.0) {
  return count * density * PI * d * d * d / 6.0;
}

}  // namespace riser::core
