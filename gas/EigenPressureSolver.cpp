#include "gas/EigenPressureSolver.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace riser::gas {

void EigenPressureSolver::setCoefficients(const PressureSystem& s) {
  const int n = s.nx * s.ny;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(5 * n));
  // The matrix is assembled by applying the operator to unit vectors' stencils: each face
  // (c, nb, coefficient) adds c to both diagonals and -c off-diagonal; Dirichlet faces only the diagonal.
  std::vector<double> diag(static_cast<std::size_t>(n), 0.0);
  const auto face = [&](int a, int b, double c) {
    if (c == 0.0) return;
    diag[a] += c;
    if (b >= 0) {
      diag[b] += c;
      t.emplace_back(a, b, -c);
      t.emplace_back(b, a, -c);
    }
  };
  const std::size_t sx = static_cast<std::size_t>(s.nx) + 1, nx = static_cast<std::size_t>(s.nx);
  for (int j = 0; j < s.ny; ++j) {
    for (int i = 0; i <= s.nx; ++i) {
      const double c = s.cx[i + sx * j];
      const int left = i - 1, right = i;
      if (s.periodic_x) {
        if (i == s.nx) continue;
        face(j * s.nx + (i == 0 ? s.nx - 1 : left), j * s.nx + right, c);
      } else if (i == 0) face(j * s.nx, -1, c);
      else if (i == s.nx) face(j * s.nx + s.nx - 1, -1, c);
      else face(j * s.nx + left, j * s.nx + right, c);
    }
  }
  for (int j = 0; j <= s.ny; ++j) {
    for (int i = 0; i < s.nx; ++i) {
      const double c = s.cy[i + nx * j];
      if (s.periodic_y) {
        if (j == s.ny) continue;
        face((j == 0 ? s.ny - 1 : j - 1) * s.nx + i, j * s.nx + i, c);
      } else if (j == 0) face(i, -1, c);
      else if (j == s.ny) face((s.ny - 1) * s.nx + i, -1, c);
      else face((j - 1) * s.nx + i, j * s.nx + i, c);
    }
  }
  m_singular = s.singular();
  // A cell without any face coefficient (enclosed by an obstacle's solid faces) is outside the
  // system: an identity row keeps the matrix regular, and solve() gives it x = 0.
  m_coupled.assign(static_cast<std::size_t>(n), 1);
  m_coupled_count = n;
  int pin = -1;  // the first coupled cell
  for (int k = 0; k < n; ++k) {
    if (diag[k] == 0.0) {
      m_coupled[k] = 0;
      --m_coupled_count;
      t.emplace_back(k, k, 1.0);
      continue;
    }
    if (pin < 0) pin = k;
    t.emplace_back(k, k, diag[k]);
  }
  // Singular (pure Neumann/periodic) system: pin the first coupled cell by adding its diagonal
  // once more. For a compatible rhs (zero sum) summing the rows gives d_pin x_pin = 0, so
  // x_pin = 0 and the remaining equations are the original ones: the pin changes nothing but the constant.
  if (m_singular && pin >= 0) t.emplace_back(pin, pin, diag[pin]);
  m_matrix.resize(n, n);
  m_matrix.setFromTriplets(t.begin(), t.end());
  m_ldlt.compute(m_matrix);
  if (m_ldlt.info() != Eigen::Success) throw std::runtime_error("EigenPressureSolver: factorisation failed");
  m_rhs.resize(n);
  m_x.resize(n);
}

PressureSolveStats EigenPressureSolver::solve(std::span<const double> rhs, std::span<double> x, double) {
  const int n = static_cast<int>(rhs.size());
  // Means over the coupled cells (all of them without obstacles).
  const auto coupledMean = [&](const auto& a) {
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += m_coupled[k] ? a[k] : 0.0;
    return sum / std::max(m_coupled_count, 1);
  };
  const double m = m_singular ? coupledMean(rhs) : 0.0;  // enforce compatibility
  for (int k = 0; k < n; ++k) m_rhs[k] = m_coupled[k] ? rhs[k] - m : 0.0;
  m_x = m_ldlt.solve(m_rhs);
  const double mx = m_singular ? coupledMean(m_x) : 0.0;  // same gauge as the FFT solver: zero mean
  for (int k = 0; k < n; ++k) x[k] = m_coupled[k] ? m_x[k] - mx : 0.0;
  return {1, 0.0};
}

}  // namespace riser::gas
