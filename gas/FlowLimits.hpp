#pragma once
/// \file Where the gas model holds: the Mach number of an incompressible gas and the Courant
/// number the SIMPLEC step converges at. Case validation compares every configured velocity
/// with these before a run starts (app/CaseChecks.cpp).

namespace riser::gas {

/// Largest Mach number of the constant-density model. At M = 0.3 the isentropic density
/// change rho_0/rho - 1 = (1 + (gamma - 1)/2 M^2)^(1/(gamma - 1)) - 1 is 4.6 % for air
/// (Anderson, Modern Compressible Flow, 3rd ed., sec. 3.5, isentropic relations), the usual
/// bound of incompressible flow.
inline constexpr double MAX_MACH = 0.3;

/// Largest Courant number |u| dt / dx of one gas step. Measured on tests/data/tiny_riser.yaml
/// with the default solver (20 outer iterations, tolerance 1e-6): every step converged up to
/// CFL 0.69 with longer gas steps and 0.85 with faster inlets; the first non-converged steps
/// came at 0.75 and 0.90 (docs/gas.md, "Limits").
inline constexpr double MAX_CFL = 0.7;

/// Speed of sound of dry air as an ideal gas, c = sqrt(gamma R T / M) (m/s), with gamma = 1.4
/// and M = 28.9644 g/mol (core/Constants.hpp); 343.2 m/s at 293.15 K.
double speedOfSound(double temperature);

}  // namespace riser::gas
