#include "gas/PressureSolver.hpp"

#include <cstddef>

namespace riser::gas {

void PressureSystem::resize(int nx_, int ny_, bool px, bool py) {
  nx = nx_;
  ny = ny_;
  periodic_x = px;
  periodic_y = py;
  cx.assign(static_cast<std::size_t>(nx + 1) * ny, 0.0);
  cy.assign(static_cast<std::size_t>(nx) * (ny + 1), 0.0);
}

// Reads x and the face coefficients, writes y; each face couples the two cells it separates.
void PressureSystem::apply(std::span<const double> x, std::span<double> y) const {
  const std::size_t sx = static_cast<std::size_t>(nx) + 1;
  for (int j = 0; j < ny; ++j) {
    const std::size_t row = static_cast<std::size_t>(nx) * j;
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = row + i;
      const double xc = x[c];
      double sum = 0.0;
      // west face i, east face i+1
      const double cw = cx[i + sx * j];
      const double ce = periodic_x && i == nx - 1 ? cx[sx * j] : cx[i + 1 + sx * j];
      if (i > 0) sum += cw * (xc - x[c - 1]);
      else sum += periodic_x ? cw * (xc - x[row + nx - 1]) : cw * xc;
      if (i < nx - 1) sum += ce * (xc - x[c + 1]);
      else sum += periodic_x ? ce * (xc - x[row]) : ce * xc;
      // south face j, north face j+1
      const double cs = cy[i + static_cast<std::size_t>(nx) * j];
      const double cn = periodic_y && j == ny - 1 ? cy[i] : cy[i + static_cast<std::size_t>(nx) * (j + 1)];
      if (j > 0) sum += cs * (xc - x[c - nx]);
      else sum += periodic_y ? cs * (xc - x[i + static_cast<std::size_t>(nx) * (ny - 1)]) : cs * xc;
      if (j < ny - 1) sum += cn * (xc - x[c + nx]);
      else sum += periodic_y ? cn * (xc - x[i]) : cn * xc;
      y[c] = sum;
    }
  }
}

bool PressureSystem::singular() const {
  const std::size_t sx = static_cast<std::size_t>(nx) + 1;
  if (!periodic_x) {
    for (int j = 0; j < ny; ++j) {
      if (cx[sx * j] > 0.0 || cx[nx + sx * j] > 0.0) return false;
    }
  }
  if (!periodic_y) {
    for (int i = 0; i < nx; ++i) {
      if (cy[i] > 0.0 || cy[i + static_cast<std::size_t>(nx) * ny] > 0.0) return false;
    }
  }
  return true;
}

}  // namespace riser::gas
