#pragma once
/// \file Read-only view of the gas state, and a quiescent gas for particle-only tests.
///
/// The gas lives on a staggered (MAC) grid over core::Grid: u on x-faces (face i at
/// x = i dx, cell row j), v on y-faces (face j at y = j dy, cell column i), pressure and
/// porosity at cell centres. Velocities are interstitial (superficial = ε_g u).
/// Interpolation is bilinear between the nearest stored values; outside the band of
/// stored values (e.g. between the first u row and a wall) the nearest row or column is
/// used (constant extrapolation) unless the direction is periodic, where indices wrap.

#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/Grid.hpp"

namespace riser::gas {

/// Read-only view of the gas state on the staggered grid; what the particle phase samples.
struct GasFieldView {
  const core::Grid* grid = nullptr;
  std::span<const double> u;         ///< x-velocity (interstitial) on x-faces, size (nx+1)*ny, index i + (nx+1)*j, face i at x = i*dx
  std::span<const double> v;         ///< y-velocity (interstitial) on y-faces, size nx*(ny+1), index i + nx*j, face j at y = j*dy
  std::span<const double> pressure;  ///< cell centres, nx*ny, Pa
  std::span<const double> porosity;  ///< ε_g per cell, nx*ny
  double density = 1.2;              ///< kg/m^3
  double viscosity = 1.5e-5;         ///< laminar, Pa s
  bool periodic_x = false, periodic_y = false;

  /// Gas velocity at (x, y), bilinear on the staggered grid (hot: inline, no allocation).
  Eigen::Vector2d velocityAt(double x, double y) const {
    const int nx = grid->nx, ny = grid->ny;
    // u: nodes at (i dx, (j + 1/2) dy), i = 0..nx, j = 0..ny-1.
    const double ux = bilinear(u, nx + 1, ny, x / grid->dx, y / grid->dy - 0.5, periodic_x ? nx : 0,
                               periodic_y ? ny : 0);
    // v: nodes at ((i + 1/2) dx, j dy), i = 0..nx-1, j = 0..ny.
    const double vy = bilinear(v, nx, ny + 1, x / grid->dx - 0.5, y / grid->dy, periodic_x ? nx : 0,
                               periodic_y ? ny : 0);
    return {ux, vy};
  }

  /// Pressure gradient at (x, y), Pa/m: face differences interpolated bilinearly. On a
  /// non-periodic side the gradient of the first interior face is used up to the wall.
  Eigen::Vector2d pressureGradientAt(double x, double y) const {
    const int nx = grid->nx, ny = grid->ny;
    // dp/dx lives on interior x-faces i = 1..nx-1 at (i dx, (j+1/2) dy); periodic: all nx faces.
    const double gx = gradientX(x / grid->dx, y / grid->dy - 0.5, nx, ny);
    const double gy = gradientY(x / grid->dx - 0.5, y / grid->dy, nx, ny);
    return {gx, gy};
  }

 private:
  /// Index along one direction: wraps with `period` > 0, else clamps to [0, n-1].
  static int wrapOrClamp(int k, int n, int period) {
    if (period > 0) {
      k %= period;
      return k < 0 ? k + period : k;
    }
    return k < 0 ? 0 : (k > n - 1 ? n - 1 : k);
  }
  /// Clamps the fractional coordinate into [0, n-1] for non-periodic directions.
  static double clampCoordinate(double s, int n, int period) {
    if (period > 0) return s;
    return s < 0.0 ? 0.0 : (s > n - 1 ? n - 1 : s);
  }
  /// Bilinear interpolation in an (n_i x n_j) array stored i-fastest, at fractional index (s, t).
  static double bilinear(std::span<const double> a, int n_i, int n_j, double s, double t, int period_i,
                         int period_j) {
    s = clampCoordinate(s, n_i, period_i);
    t = clampCoordinate(t, n_j, period_j);
    const double fs = std::floor(s), ft = std::floor(t);
    const double ws = s - fs, wt = t - ft;
    const int i0 = wrapOrClamp(static_cast<int>(fs), n_i, period_i);
    const int i1 = wrapOrClamp(static_cast<int>(fs) + 1, n_i, period_i);
    const int j0 = wrapOrClamp(static_cast<int>(ft), n_j, period_j);
    const int j1 = wrapOrClamp(static_cast<int>(ft) + 1, n_j, period_j);
    const auto at = [&](int i, int j) { return a[static_cast<std::size_t>(i) + static_cast<std::size_t>(n_i) * j]; };
    return (1.0 - wt) * ((1.0 - ws) * at(i0, j0) + ws * at(i1, j0)) + wt * ((1.0 - ws) * at(i0, j1) + ws * at(i1, j1));
  }
  /// dp/dx on x-face (i, j) = (p(i,j) - p(i-1,j)) / dx.
  double faceGradX(int i, int j) const {
    const int nx = grid->nx;
    const int im = periodic_x ? (i - 1 + nx) % nx : i - 1;
    const int ip = periodic_x ? i % nx : i;
    return (pressure[grid->index(ip, j)] - pressure[grid->index(im, j)]) / grid->dx;
  }
  double faceGradY(int i, int j) const {
    const int ny = grid->ny;
    const int jm = periodic_y ? (j - 1 + ny) % ny : j - 1;
    const int jp = periodic_y ? j % ny : j;
    return (pressure[grid->index(i, jp)] - pressure[grid->index(i, jm)]) / grid->dy;
  }
  double gradientX(double s, double t, int nx, int ny) const {
    // Faces i = 1..nx-1 carry a centred difference when not periodic.
    if (!periodic_x) s = s < 1.0 ? 1.0 : (s > nx - 1 ? nx - 1 : s);
    t = clampCoordinate(t, ny, periodic_y ? ny : 0);
    const double fs = std::floor(s), ft = std::floor(t);
    const double ws = s - fs, wt = t - ft;
    int i0 = static_cast<int>(fs), i1 = i0 + 1;
    if (!periodic_x && i1 > nx - 1) i1 = nx - 1;
    if (periodic_x) { i0 = wrapOrClamp(i0, nx, nx); i1 = wrapOrClamp(i1, nx, nx); }
    const int j0 = wrapOrClamp(static_cast<int>(ft), ny, periodic_y ? ny : 0);
    const int j1 = wrapOrClamp(static_cast<int>(ft) + 1, ny, periodic_y ? ny : 0);
    return (1.0 - wt) * ((1.0 - ws) * faceGradX(i0, j0) + ws * faceGradX(i1, j0)) +
           wt * ((1.0 - ws) * faceGradX(i0, j1) + ws * faceGradX(i1, j1));
  }
  double gradientY(double s, double t, int nx, int ny) const {
    if (!periodic_y) t = t < 1.0 ? 1.0 : (t > ny - 1 ? ny - 1 : t);
    s = clampCoordinate(s, nx, periodic_x ? nx : 0);
    const double fs = std::floor(s), ft = std::floor(t);
    const double ws = s - fs, wt = t - ft;
    int j0 = static_cast<int>(ft), j1 = j0 + 1;
    if (!periodic_y && j1 > ny - 1) j1 = ny - 1;
    if (periodic_y) { j0 = wrapOrClamp(j0, ny, ny); j1 = wrapOrClamp(j1, ny, ny); }
    const int i0 = wrapOrClamp(static_cast<int>(fs), nx, periodic_x ? nx : 0);
    const int i1 = wrapOrClamp(static_cast<int>(fs) + 1, nx, periodic_x ? nx : 0);
    return (1.0 - wt) * ((1.0 - ws) * faceGradY(i0, j0) + ws * faceGradY(i1, j0)) +
           wt * ((1.0 - ws) * faceGradY(i0, j1) + ws * faceGradY(i1, j1));
  }
};

/// Quiescent gas with zero velocity and uniform pressure, owning its arrays (verification boxes, settling tests).
class QuiescentGas {
 public:
  /// Zero velocity, zero (gauge) pressure, porosity 1 everywhere.
  QuiescentGas(const core::Grid& grid, double density, double viscosity, bool periodic_x, bool periodic_y);
  /// A view onto the owned arrays; valid while this object lives.
  GasFieldView view() const;
  /// Porosity per cell (nx*ny), e.g. from the particle phase; the velocity stays zero.
  void setPorosity(std::span<const double> eps_g);

 private:
  core::Grid m_grid;
  std::vector<double> m_u, m_v, m_p, m_eps;
  double m_density, m_viscosity;
  bool m_periodic_x, m_periodic_y;
};

}  // namespace riser::gas
