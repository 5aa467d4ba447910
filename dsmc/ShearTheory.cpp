#include "dsmc/ShearTheory.hpp"

#include <cmath>

#include "core/Constants.hpp"

namespace riser::dsmc {
namespace {

/// theta/(gamma d)^2 = 1/(a* nu0 d/sqrt(theta))^2, from a* = gamma/nu0 and (S1).
double reducedTemperature(double a_star, double phi, double chi) {
  const double k = shearFrequencyPerSqrtTheta(phi, chi, 1.0);  // per unit diameter
  return 1.0 / (a_star * a_star * k * k);
}

}  // namespace

// (S1) eta0 = (5/16) sqrt(m T/pi)/d^2 (Chapman & Cowling, first Sonine), nu0 = n T/eta0, with
// n = 6 phi/(pi d^3) and n -> n chi in the rate.
double shearFrequencyPerSqrtTheta(double phi, double chi, double d) {
  return 96.0 / (5.0 * std::sqrt(core::PI)) * phi * chi / d;
}

// (S2) Garzo & Dufty (1999), first Sonine, a2 = 0, d = 3.
double coolingRate(double e) { return 5.0 / 12.0 * (1.0 - e * e); }
double viscosityFrequency(double e) { return 0.25 * (3.0 - e) * (1.0 + e); }

// (S3)-(S5): steady moment balance of P_ij with the Grad collision moment
// -nu0 [nu_eta* (P_ij - p delta_ij) + zeta* p delta_ij].
UniformShear gradUniformShear(double e, double phi, double chi) {
  const double zeta = coolingRate(e), nu = viscosityFrequency(e);
  UniformShear s;
  s.reduced_shear = std::sqrt(1.5 * zeta * nu * nu / (nu - zeta));
  s.theta = reducedTemperature(s.reduced_shear, phi, chi);
  s.p_yy = s.p_zz = 1.0 - zeta / nu;
  s.p_xx = 1.0 + 2.0 * zeta / nu;
  s.p_xy = -s.reduced_shear * s.p_yy / nu;
  return s;
}

// (S6): P_xy = -eta gamma with the inelastic Navier-Stokes viscosity, and gamma |P_xy| =
// (3/2) p zeta (the energy balance).
UniformShear navierStokesUniformShear(double e, double phi, double chi) {
  const double zeta = coolingRate(e), eta = 1.0 / (viscosityFrequency(e) - 0.5 * zeta);
  UniformShear s;
  s.reduced_shear = std::sqrt(1.5 * zeta / eta);
  s.theta = reducedTemperature(s.reduced_shear, phi, chi);
  s.p_xx = s.p_yy = s.p_zz = 1.0;
  s.p_xy = -eta * s.reduced_shear;
  return s;
}

}  // namespace riser::dsmc
