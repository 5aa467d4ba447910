#include "particles/LeesEdwards.hpp"

#include <cmath>
#include <stdexcept>

namespace riser::particles {
namespace {

/// s mod length into [0, length), for |s| within a few periods.
double periodic(double s, double length) {
  double w = s - length * std::floor(s / length);
  if (w >= length) w = 0.0;  // round-off of a tiny negative s + length
  return w;
}

}  // namespace

LeesEdwards::LeesEdwards(double shear_rate, double width, double height)
    : m_rate(shear_rate), m_width(width), m_height(height) {
  if (!(width > 0.0) || !(height > 0.0) || !std::isfinite(shear_rate))
    throw std::invalid_argument("LeesEdwards: needs a positive box and a finite shear rate");
}

void LeesEdwards::advance(double dt) { m_offset = periodic(m_offset + imageVelocity() * dt, m_width); }

void LeesEdwards::setOffset(double offset) {
  if (!(offset >= 0.0 && offset < m_width))
    throw std::invalid_argument("LeesEdwards: offset outside [0, L_x)");
  m_offset = offset;
}

LeesEdwardsCrossings LeesEdwards::wrap(std::span<double> x, std::span<double> y, std::span<double> u) const {
  const double lx = m_width, ly = m_height, delta = m_offset, du = imageVelocity();
  std::uint64_t up = 0, down = 0;
  // Every parcel on its own; only integer counts are reduced, so threads do not matter.
#pragma omp parallel for schedule(static) reduction(+ : up, down)
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (y[k] >= ly) {  // into the image above: its copy in the box is delta behind and slower
      y[k] -= ly;
      x[k] = periodic(x[k] - delta, lx);
      u[k] -= du;
      ++up;
    } else if (y[k] < 0.0) {
      y[k] += ly;
      if (y[k] >= ly) y[k] = 0.0;  // round-off of a tiny negative y + L_y
      x[k] = periodic(x[k] + delta, lx);
      u[k] += du;
      ++down;
    }
  }
  return {up, down};
}

void LeesEdwards::toPeculiar(std::span<const double> y, std::span<double> u) const {
  const double rate = m_rate, mid = 0.5 * m_height;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < u.size(); ++k) u[k] -= rate * (y[k] - mid);
}

void LeesEdwards::toLab(std::span<const double> y, std::span<double> u) const {
  const double rate = m_rate, mid = 0.5 * m_height;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < u.size(); ++k) u[k] += rate * (y[k] - mid);
}

LeesEdwardsImage LeesEdwards::nearestImage(double y_a, double y_b) const {
  const double dy = y_a - y_b;
  if (dy > 0.5 * m_height) return {m_offset, m_height, imageVelocity()};      // b's image above
  if (dy < -0.5 * m_height) return {-m_offset, -m_height, -imageVelocity()};  // b's image below
  return {};
}

}  // namespace riser::particles
