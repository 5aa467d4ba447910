#pragma once
/// \file The steady state of a sheared periodic box (PeriodicBox with box.shear_rate):
/// granular temperature of the peculiar velocities, the pressure tensor (kinetic part, and
/// the collisional transfer collected at collisions) and the binned mean-velocity profile,
/// each averaged over time in blocks whose scatter gives the standard errors.

#include <cstddef>
#include <vector>

namespace riser::dsmc {

class PeriodicBox;

/// Durations in collision times 1/nu at a reference temperature (the theory's steady theta).
struct ShearRunParams {
  double transient = 100.0;  ///< collisions per particle before averaging
  double block = 30.0;       ///< collisions per particle per block
  long blocks = 10;          ///< blocks (the standard errors come from their scatter)
  long profile_bins = 8;     ///< bins across y for the mean velocity profile
};

/// Time averages with their block standard errors (sd of the block means / sqrt(blocks)).
struct ShearMeasurement {
  double theta = 0.0, theta_se = 0.0;                        ///< m^2/s^2
  double p_xy_kinetic = 0.0, p_xy_kinetic_se = 0.0;          ///< Pa
  double p_xy_collisional = 0.0, p_xy_collisional_se = 0.0;  ///< Pa
  double p_xx = 0.0, p_yy = 0.0, p_zz = 0.0;                 ///< kinetic, Pa
  double pressure = 0.0;                                     ///< (P_xx + P_yy + P_zz)/3, Pa
  /// Per y bin: centre, time-mean peculiar x-velocity <u - u_x(y)>, and its standard error.
  std::vector<double> bin_y, bin_slip, bin_slip_se;
  std::vector<double> block_theta;  ///< each block's mean theta
};

/// Runs `box` for params.transient, then params.blocks blocks of params.block collision
/// times `collision_time` (s) each, sampling after every step (weighted by its dt).
ShearMeasurement measureShear(PeriodicBox& box, const ShearRunParams& params, double collision_time);

}  // namespace riser::dsmc
