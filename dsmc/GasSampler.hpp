#pragma once
/// \file The gas as the parcels sample it during one (frozen-gas) particle step: the
/// staggered velocities and the face pressure gradients of a gas::GasFieldView copied into
/// arrays padded with one ghost layer that encodes the view's periodic / clamped edges, so
/// that each sample is a branch-free bilinear interpolation. It reproduces
/// GasFieldView::velocityAt and pressureGradientAt (same stencil, same formula; tested to
/// round-off) at a fraction of the cost; rebuilt by bind() in O(cells) per step.

#include <Eigen/Core>

#include <vector>

#include "gas/GasField.hpp"

namespace riser::dsmc {

class GasSampler {
 public:
  /// Copies the view's fields into the padded arrays (allocation only when the grid grows).
  void bind(const gas::GasFieldView& view);

  /// Interstitial gas velocity at (x, y) inside the domain, m/s.
  Eigen::Vector2d velocityAt(double x, double y) const {
    return {sample(m_u, m_u_stride, x * m_inv_dx, y * m_inv_dy + 0.5),
            sample(m_v, m_v_stride, x * m_inv_dx + 0.5, y * m_inv_dy)};
  }
  /// Pressure gradient at (x, y), Pa/m.
  Eigen::Vector2d pressureGradientAt(double x, double y) const {
    return {sample(m_gx, m_u_stride, x * m_inv_dx, y * m_inv_dy + 0.5),
            sample(m_gy, m_v_stride, x * m_inv_dx + 0.5, y * m_inv_dy)};
  }
  double porosity(std::size_t cell) const { return m_porosity[cell]; }
  double density() const { return m_density; }
  double viscosity() const { return m_viscosity; }

 private:
  /// Bilinear in a padded array at padded fractional index (s, t) >= 0.
  static double sample(const std::vector<double>& a, std::size_t stride, double s, double t) {
    const auto i = static_cast<std::size_t>(s), j = static_cast<std::size_t>(t);
    const double ws = s - static_cast<double>(i), wt = t - static_cast<double>(j);
    const double* p = a.data() + i + stride * j;
    return (1.0 - wt) * ((1.0 - ws) * p[0] + ws * p[1]) + wt * ((1.0 - ws) * p[stride] + ws * p[stride + 1]);
  }
  // u and dp/dx: x-faces i = 0..nx (+1 ghost column), rows j = -1..ny (padded index j + 1).
  // v and dp/dy: columns i = -1..nx (padded i + 1), y-faces j = 0..ny (+1 ghost row).
  std::vector<double> m_u, m_v, m_gx, m_gy;
  std::vector<double> m_porosity;
  std::size_t m_u_stride = 0, m_v_stride = 0;
  double m_inv_dx = 0.0, m_inv_dy = 0.0, m_density = 0.0, m_viscosity = 0.0;
};

}  // namespace riser::dsmc
