#pragma once
/// \file Kinetic theory of the steady uniform shear flow (USF) of smooth inelastic hard
/// spheres (d = 3), for the sheared DSMC box: the reduced shear rate a* = gamma/nu0 that
/// balances viscous heating against collisional cooling, and from it theta/(gamma d)^2 and
/// the pressure tensor. The DSMC solves the Boltzmann equation with the collision rate
/// multiplied by chi (collision.enskog; no excluded volume, no collisional transfer), so
/// these are dilute-gas results with n -> n chi in every collision frequency
/// (docs/dsmc.md, "Simple shear", Eqs. S1-S7).

namespace riser::dsmc {

/// Steady USF in units of p = n m theta (stresses) and of (gamma d)^2 (temperature).
struct UniformShear {
  double reduced_shear = 0.0;                             ///< a* = gamma / nu0, nu0 = p/eta0 (S1)
  double theta = 0.0;                                     ///< theta / (gamma d)^2
  double p_xx = 0.0, p_yy = 0.0, p_zz = 0.0, p_xy = 0.0;  ///< P_ij / p
};

/// Garzo & Dufty (1999, PRE 59:5895) collision frequencies in the first Sonine approximation
/// with a2 = 0, dilute and per chi (S2): zeta* = (5/12)(1 - e^2), nu_eta* = (3 - e)(1 + e)/4.
double coolingRate(double restitution);
double viscosityFrequency(double restitution);

/// The Grad (13-moment) solution of the Boltzmann USF with those frequencies (S3-S5; Santos,
/// Garzo & Dufty 2004, PRE 69:061303): a*^2 = (3/2) zeta* nu_eta*^2 / (nu_eta* - zeta*),
/// P_yy = P_zz = p (1 - zeta*/nu_eta*), P_xx = p (1 + 2 zeta*/nu_eta*), P_xy = -a* P_yy/nu_eta*.
UniformShear gradUniformShear(double restitution, double solids_fraction, double chi);

/// Navier-Stokes order (first-order Chapman-Enskog, Garzo & Dufty 1999 with their transfer
/// terms dropped; S6): eta* = 1/(nu_eta* - zeta*/2), a*^2 = (3/2) zeta*/eta*, isotropic P_ii.
UniformShear navierStokesUniformShear(double restitution, double solids_fraction, double chi);

/// nu0 / sqrt(theta) = (16/5) sqrt(pi) n chi d^2 = (96/(5 sqrt(pi))) phi chi / d (S1), 1/m.
double shearFrequencyPerSqrtTheta(double solids_fraction, double chi, double diameter);

}  // namespace riser::dsmc
