#include "dsmc/ShearMeasurement.hpp"

#include <algorithm>
#include <cmath>

#include "dsmc/PeriodicBox.hpp"

namespace riser::dsmc {
namespace {

/// Mean and standard error of the mean of independent block values.
std::pair<double, double> meanAndError(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  double m = 0.0, s2 = 0.0;
  for (const double x : v) m += x;
  m /= n;
  for (const double x : v) s2 += (x - m) * (x - m);
  return {m, n > 1.0 ? std::sqrt(s2 / (n - 1.0) / n) : 0.0};
}

/// The time integrals of one block.
struct BlockSums {
  double time = 0.0, theta = 0.0, p_xx = 0.0, p_yy = 0.0, p_zz = 0.0, p_xy = 0.0;
  std::vector<double> slip, count;  ///< per y bin: integral of sum c_x and of the parcel count
};

void sample(const PeriodicBox& box, double dt, BlockSums& b) {
  const auto s = box.kineticStress();
  b.time += dt;
  b.theta += dt * s.theta;
  b.p_xx += dt * s.p_xx;
  b.p_yy += dt * s.p_yy;
  b.p_zz += dt * s.p_zz;
  b.p_xy += dt * s.p_xy;
  const auto& p = box.phase().parcels();
  const auto y = p.y(), u = p.u();
  const double height = box.phase().grid().height, bins = static_cast<double>(b.slip.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto bin = std::min(static_cast<std::size_t>(y[k] / height * bins), b.slip.size() - 1);
    b.slip[bin] += dt * (u[k] - box.meanVelocity(y[k]));
    b.count[bin] += dt;
  }
}

}  // namespace

ShearMeasurement measureShear(PeriodicBox& box, const ShearRunParams& params, double collision_time) {
  box.runUntil(box.time() + params.transient * collision_time);
  const auto bins = static_cast<std::size_t>(params.profile_bins);
  const double volume = box.volume();
  std::vector<double> theta, pxy_k, pxy_c, pxx, pyy, pzz;
  std::vector<std::vector<double>> slip(bins);
  for (long k = 0; k < params.blocks; ++k) {
    BlockSums b;
    b.slip.assign(bins, 0.0);
    b.count.assign(bins, 0.0);
    const double virial0 = box.phase().collisions().shearVirial();
    const double t_end = box.time() + params.block * collision_time;
    while (box.time() < t_end) {  // the last step may overshoot: every sample is weighted by its dt
      const double t0 = box.time();
      box.step();
      sample(box, box.time() - t0, b);
    }
    theta.push_back(b.theta / b.time);
    pxy_k.push_back(b.p_xy / b.time);
    pxx.push_back(b.p_xx / b.time);
    pyy.push_back(b.p_yy / b.time);
    pzz.push_back(b.p_zz / b.time);
    // (S7): the impulses' virial over the block, per volume and time.
    pxy_c.push_back((box.phase().collisions().shearVirial() - virial0) / (volume * b.time));
    for (std::size_t j = 0; j < bins; ++j) slip[j].push_back(b.slip[j] / b.count[j]);
  }
  ShearMeasurement m;
  std::tie(m.theta, m.theta_se) = meanAndError(theta);
  std::tie(m.p_xy_kinetic, m.p_xy_kinetic_se) = meanAndError(pxy_k);
  std::tie(m.p_xy_collisional, m.p_xy_collisional_se) = meanAndError(pxy_c);
  m.p_xx = meanAndError(pxx).first;
  m.p_yy = meanAndError(pyy).first;
  m.p_zz = meanAndError(pzz).first;
  m.pressure = (m.p_xx + m.p_yy + m.p_zz) / 3.0;
  m.block_theta = theta;
  const double height = box.phase().grid().height;
  for (std::size_t j = 0; j < bins; ++j) {
    const auto [mean, se] = meanAndError(slip[j]);
    m.bin_y.push_back((static_cast<double>(j) + 0.5) * height / static_cast<double>(bins));
    m.bin_slip.push_back(mean);
    m.bin_slip_se.push_back(se);
  }
  return m;
}

}  // namespace riser::dsmc
