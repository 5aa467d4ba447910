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

namespace {
// One row of y = A x: cells xc[0..n), their south/north rows xs/xn (nullptr: a Dirichlet side,
// the neighbour value is 0), west/east face coefficients cw[i]/cw[i + 1] (ce_last for the last
// cell), south/north face coefficients cs/cn. xw0/xe_last: the values west of the first and east
// of the last cell (the wrapped cell, or 0 at a Dirichlet side). The interior loop has no branch;
// every cell sums west, east, south, north in that order.
template <bool has_south, bool has_north>
void applyRow(int n, const double* xc, const double* xs, const double* xn, const double* cw, double ce_last,
              const double* cs, const double* cn, double xw0, double xe_last, double* y) {
  const auto cell = [&](int i, double xw, double ce, double xe) __attribute__((always_inline)) {
    double sum = 0.0;
    sum += cw[i] * (xc[i] - xw);
    sum += ce * (xc[i] - xe);
    if constexpr (has_south) sum += cs[i] * (xc[i] - xs[i]);
    else sum += cs[i] * xc[i];
    if constexpr (has_north) sum += cn[i] * (xc[i] - xn[i]);
    else sum += cn[i] * xc[i];
    y[i] = sum;
  };
  cell(0, xw0, cw[1], xc[1]);
  for (int i = 1; i < n - 1; ++i) cell(i, xc[i - 1], cw[i + 1], xc[i + 1]);
  cell(n - 1, xc[n - 2], ce_last, xe_last);
}
}  // namespace

// Reads x and the face coefficients, writes y; each face couples the two cells it separates
// (a boundary face with a coefficient is a Dirichlet face: p' = 0 outside).
void PressureSystem::apply(std::span<const double> x, std::span<double> y) const {
  const std::size_t sx = static_cast<std::size_t>(nx) + 1, n = static_cast<std::size_t>(nx);
  for (int j = 0; j < ny; ++j) {
    const double* xc = x.data() + n * j;
    const double* cw = cx.data() + sx * j;
    const double* cs = cy.data() + n * j;
    const double* cn = periodic_y && j == ny - 1 ? cy.data() : cy.data() + n * (j + 1);
    const double* xs = j > 0 ? xc - n : (periodic_y ? x.data() + n * (ny - 1) : nullptr);
    const double* xn = j < ny - 1 ? xc + n : (periodic_y ? x.data() : nullptr);
    const double ce_last = periodic_x ? cw[0] : cw[nx];
    const double xw0 = periodic_x ? xc[nx - 1] : 0.0, xe_last = periodic_x ? xc[0] : 0.0;
    double* yr = y.data() + n * j;
    if (xs && xn) applyRow<true, true>(nx, xc, xs, xn, cw, ce_last, cs, cn, xw0, xe_last, yr);
    else if (xs) applyRow<true, false>(nx, xc, xs, xn, cw, ce_last, cs, cn, xw0, xe_last, yr);
    else if (xn) applyRow<false, true>(nx, xc, xs, xn, cw, ce_last, cs, cn, xw0, xe_last, yr);
    else applyRow<false, false>(nx, xc, xs, xn, cw, ce_last, cs, cn, xw0, xe_last, yr);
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
