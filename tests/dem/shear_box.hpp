#pragma once
// Simple shear of the 3D DEM cube (issue #19): Lees-Edwards images across the y faces
// (particles/LeesEdwards.hpp, DemStepSetup::shear_rate), frictionless linear contacts.
//
// Theory. The DEM is a fluid of soft inelastic spheres, which at t_c nu0 = 0.01 is the
// Enskog fluid of hard spheres (pair structure and collisional transfer included). The steady
// uniform shear flow (USF) is compared with
//   theta_E = theta_Grad(e, phi, chi) * R_NS(e, phi, chi)                           (SB1)
// theta_Grad: the Grad solution of the Boltzmann USF with the rate times chi, the theory the
// DSMC box meets (dsmc/ShearTheory.hpp, docs/dsmc.md S1-S5). R_NS: the factor by which
// collisional transfer raises theta at Navier-Stokes order, theta ~ eta*/zeta* at fixed gamma
// and zeta* unchanged by transfer, so R_NS = eta*_Enskog / eta*_Boltzmann with Garzo & Dufty
// (1999, PRE 59:5895, the shear viscosity of their Sec. IV, a2 = 0), in their units (nu0
// without chi):
//   eta*_E = eta*_k [1 + (4/5) phi chi (1 + e)] + (3/5) kappa*,
//   eta*_k = [1 - (2/5)(1 + e)(1 - 3e) phi chi] / (chi (nu' - zeta'/2)),
//   kappa* = (128/(5 pi)) phi^2 chi (1 + e),  eta*_B = 1 / (chi (nu' - zeta'/2)),
// with nu' = (3 - e)(1 + e)/4 and zeta' = (5/12)(1 - e^2) (dsmc/ShearTheory.hpp S2); at e = 1
// eta*_E is Enskog's (1/chi)(1 + (8/5) phi chi)^2 + (768/(25 pi)) phi^2 chi.
//   R_NS = [1 - (2/5)(1 + e)(1 - 3e) phi chi][1 + (4/5) phi chi (1 + e)]
//          + (3/5) kappa* chi (nu' - zeta'/2)                                       (SB2)
// R_NS = 1.030 at phi = 0.01 and 1.195 at phi = 0.05 (e = 0.9). Its own error is that of the
// Navier-Stokes order in USF applied to the transfer part: |R - 1| |theta_NS/theta_Grad - 1|
// (13 % at e = 0.9), added to the tolerance with the Grad solution's accuracy (1.6 % Sonine
// truncation + the measured |P_zz - P_yy|/p, docs/dsmc.md).

#include <cmath>
#include <memory>
#include <vector>

#include "cube_box.hpp"
#include "dsmc/ShearTheory.hpp"

namespace riser::dem::test {

/// (SB2).
inline double enskogTransferFactor(double e, double phi, double chi) {
  const double nu = (3.0 - e) * (1.0 + e) / 4.0, zeta = (5.0 / 12.0) * (1.0 - e * e);
  const double kappa = 128.0 / (5.0 * core::PI) * phi * phi * chi * (1.0 + e);
  return (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * phi * chi) * (1.0 + 0.8 * phi * chi * (1.0 + e)) +
         0.6 * kappa * chi * (nu - 0.5 * zeta);
}

/// The contact (collisional-transfer) share of the shear stress at the same order, P_xy^c /
/// P_xy^k = eta_c / eta_k: eta*_k (4/5) phi chi (1 + e) + (3/5) kappa* over eta*_k (SB2's terms).
inline double enskogCollisionalShare(double e, double phi, double chi) {
  const double nu = (3.0 - e) * (1.0 + e) / 4.0, zeta = (5.0 / 12.0) * (1.0 - e * e);
  const double kappa = 128.0 / (5.0 * core::PI) * phi * phi * chi * (1.0 + e);
  const double eta_k = (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * phi * chi) / (chi * (nu - 0.5 * zeta));
  return 0.8 * phi * chi * (1.0 + e) + 0.6 * kappa / eta_k;
}

/// gamma that makes the Grad USF temperature THETA3 (the lattice's start): theta = theta* (gamma d)^2.
inline double shearRateFor(double e, double phi) {
  const double chi = dsmc::carnahanStarling(phi);
  return std::sqrt(THETA3 / dsmc::gradUniformShear(e, phi, chi).theta) / D3;
}

/// The cube of b (b.shear_rate != 0) after an elastic warm-up without shear, with the linear
/// profile u_x = gamma (y - L/2) added to the velocities (LE1).
inline std::unique_ptr<DemStep> makeShearedCube(const Box3d& b) {
  Box3d still = b;
  still.e = 1.0;
  still.shear_rate = 0.0;
  auto warm = makeBox3d(still);
  const double side = warm->parcels().size() > 0 ? std::cbrt(warm->parcels().size() / numberDensity3(b.phi)) : 0.0;
  const double t_c = b.contact_fraction / enskogFrequency(b.phi, THETA3);
  auto dem = emptyBox3d(b, side, side, t_c);
  const particles::Parcels& p = warm->parcels();
  for (std::size_t k = 0; k < p.size(); ++k)
    dem->add({{.x = p.x()[k], .y = p.y()[k], .u = p.u()[k] + b.shear_rate * (p.y()[k] - 0.5 * side),
               .v = p.v()[k], .w = p.w()[k], .diameter = D3, .density = RHO3, .z = p.z()[k]}});
  return dem;
}

/// Block averages of the steady sheared cube, with standard errors over the blocks.
struct DemShearMeasurement {
  double theta = 0.0, theta_se = 0.0;                  ///< of the peculiar velocities, m^2/s^2
  double p_xy_kinetic = 0.0, p_xy_collisional = 0.0;   ///< Pa
  double p_xy_kinetic_se = 0.0, p_xy_collisional_se = 0.0;
  double p_xx = 0.0, p_yy = 0.0, p_zz = 0.0;          ///< kinetic + collisional, Pa
  double pressure = 0.0;                               ///< n m theta (the kinetic scale), Pa
  std::vector<double> bin_slip, bin_slip_se;           ///< <u - u_x(y)> per y bin, m/s
};

/// Runs `transient` collisions per particle, then `blocks` blocks of `block` collisions,
/// sampling every `every` steps.
inline DemShearMeasurement measureDemShear(DemStep& dem, double transient, double block, int blocks,
                                           int bins = 8, int every = 20) {
  const particles::Parcels& p = dem.parcels();
  const double n = static_cast<double>(p.size());
  const particles::LeesEdwards& le = *dem.leesEdwards();
  const double volume = le.width() * le.height() * le.width();  // a cube
  const double m = RHO3 * sphereVolume3();
  auto collisionsPerParticle = [&] { return 2.0 * static_cast<double>(dem.counters().total_collisions) / n; };
  const double start = collisionsPerParticle();
  while (collisionsPerParticle() - start < transient) dem.step(dem.timeStep());
  std::vector<double> theta, kin, col, xx, yy, zz;
  std::vector<std::vector<double>> slip(bins);
  for (int b = 0; b < blocks; ++b) {
    const double block_start = collisionsPerParticle();
    double s_theta = 0.0, s_kin = 0.0, s_col = 0.0, s_xx = 0.0, s_yy = 0.0, s_zz = 0.0, samples = 0.0;
    std::vector<double> s_slip(bins, 0.0), s_count(bins, 0.0);
    int k = 0;
    while (collisionsPerParticle() - block_start < block) {
      dem.step(dem.timeStep());
      if (++k % every) continue;
      double c2 = 0.0, cxcy = 0.0, cx2 = 0.0, cy2 = 0.0, cz2 = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double cx = p.u()[i] - le.meanVelocity(p.y()[i]), cy = p.v()[i], cz = p.w()[i];
        c2 += cx * cx + cy * cy + cz * cz, cxcy += cx * cy, cx2 += cx * cx, cy2 += cy * cy, cz2 += cz * cz;
        const int bin = std::min(bins - 1, static_cast<int>(p.y()[i] / le.height() * bins));
        s_slip[bin] += cx, s_count[bin] += 1.0;
      }
      const Eigen::Matrix3d w = dem.contactVirial();
      s_theta += c2 / (3.0 * n);
      s_kin += m * cxcy / volume, s_col += w(0, 1) / volume;
      s_xx += (m * cx2 + w(0, 0)) / volume, s_yy += (m * cy2 + w(1, 1)) / volume, s_zz += (m * cz2 + w(2, 2)) / volume;
      samples += 1.0;
    }
    theta.push_back(s_theta / samples), kin.push_back(s_kin / samples), col.push_back(s_col / samples);
    xx.push_back(s_xx / samples), yy.push_back(s_yy / samples), zz.push_back(s_zz / samples);
    for (int j = 0; j < bins; ++j) slip[j].push_back(s_slip[j] / std::max(1.0, s_count[j]));
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  auto blockSe = [&](const std::vector<double>& v) {
    const double mu = mean(v);
    double s = 0.0;
    for (double x : v) s += (x - mu) * (x - mu);
    return std::sqrt(s / (static_cast<double>(v.size()) * (static_cast<double>(v.size()) - 1.0)));
  };
  // Batch means (Flyvbjerg & Petersen 1989): blocks shorter than the fluctuations' correlation
  // time give too small an error, blocks twice as long then a larger one. The larger of the
  // two is used (the temperature of a sheared box of 10^3 spheres wanders over tens of
  // collisions per particle: with blocks of 10, two runs differed by 6 % at a stated 0.5 %).
  auto se = [&](const std::vector<double>& v) {
    std::vector<double> pairs;
    for (std::size_t k = 0; k + 1 < v.size(); k += 2) pairs.push_back(0.5 * (v[k] + v[k + 1]));
    return pairs.size() >= 2 ? std::max(blockSe(v), blockSe(pairs)) : blockSe(v);
  };
  DemShearMeasurement r;
  r.theta = mean(theta), r.theta_se = se(theta);
  r.p_xy_kinetic = mean(kin), r.p_xy_kinetic_se = se(kin);
  r.p_xy_collisional = mean(col), r.p_xy_collisional_se = se(col);
  r.p_xx = mean(xx), r.p_yy = mean(yy), r.p_zz = mean(zz);
  r.pressure = n / volume * m * r.theta;
  for (int j = 0; j < bins; ++j) r.bin_slip.push_back(mean(slip[j])), r.bin_slip_se.push_back(se(slip[j]));
  return r;
}

}  // namespace riser::dem::test
