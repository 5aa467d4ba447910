#include "gas/FftPressureSolver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/Constants.hpp"

namespace riser::gas {
namespace {

double mean(const std::vector<double>& a) { return a.empty() ? 0.0 : std::accumulate(a.begin(), a.end(), 0.0) / a.size(); }

bool uniform(const std::vector<double>& a, double ref) {
  return std::all_of(a.begin(), a.end(), [&](double v) { return std::abs(v - ref) <= 1e-12 * std::abs(ref); });
}

// Four partial sums: the additions of one sum wait on each other, four chains overlap (the
// result differs from a single running sum by round-off only).
double dot(std::span<const double> a, std::span<const double> b) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::size_t k = 0;
  for (; k + 4 <= a.size(); k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < a.size(); ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

void removeMean(std::span<double> a) {
  const double m = std::accumulate(a.begin(), a.end(), 0.0) / static_cast<double>(a.size());
  for (double& v : a) v -= m;
}

}  // namespace

FftPressureSolver::~FftPressureSolver() {
  if (m_forward) fftw_destroy_plan(m_forward);
  if (m_backward) fftw_destroy_plan(m_backward);
  if (m_buf) fftw_free(m_buf);
}

std::vector<double> FftPressureSolver::eigenvalues(Kind kind, int n) {
  std::vector<double> l(static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) {
    double theta = 0.0;
    if (kind == Kind::Periodic) theta = 2.0 * core::PI * std::min(m, n - m) / n;  // halfcomplex slot m
    else if (kind == Kind::NeumannNeumann) theta = core::PI * m / n;
    else theta = core::PI * (m + 0.5) / n;
    l[static_cast<std::size_t>(m)] = 2.0 - 2.0 * std::cos(theta);
  }
  return l;
}

void FftPressureSolver::plan(Kind kx, Kind ky) {
  if (m_planned && kx == m_kx && ky == m_ky) return;
  if (m_forward) fftw_destroy_plan(m_forward);
  if (m_backward) fftw_destroy_plan(m_backward);
  if (!m_buf) m_buf = static_cast<double*>(fftw_malloc(sizeof(double) * m_nx * m_ny));
  const auto fwd = [](Kind k) { return k == Kind::Periodic ? FFTW_R2HC : k == Kind::NeumannNeumann ? FFTW_REDFT10 : FFTW_REDFT11; };
  const auto bwd = [](Kind k) { return k == Kind::Periodic ? FFTW_HC2R : k == Kind::NeumannNeumann ? FFTW_REDFT01 : FFTW_REDFT11; };
  const auto norm = [](Kind k, int n) { return k == Kind::Periodic ? double(n) : 2.0 * n; };
  // Row-major [ny][nx]: cell i + nx j. FFTW_MEASURE once; plans are reused for every solve.
  m_tridiagonal_y = ky == Kind::NeumannDirichlet;
  if (m_tridiagonal_y) {  // ny transforms of length nx, one per row
    const fftw_r2r_kind f = fwd(kx), b = bwd(kx);
    m_forward = fftw_plan_many_r2r(1, &m_nx, m_ny, m_buf, nullptr, 1, m_nx, m_buf, nullptr, 1, m_nx, &f, FFTW_MEASURE);
    m_backward = fftw_plan_many_r2r(1, &m_nx, m_ny, m_buf, nullptr, 1, m_nx, m_buf, nullptr, 1, m_nx, &b, FFTW_MEASURE);
    m_scale = 1.0 / norm(kx, m_nx);
  } else {
    m_forward = fftw_plan_r2r_2d(m_ny, m_nx, m_buf, m_buf, fwd(ky), fwd(kx), FFTW_MEASURE);
    m_backward = fftw_plan_r2r_2d(m_ny, m_nx, m_buf, m_buf, bwd(ky), bwd(kx), FFTW_MEASURE);
    m_scale = 1.0 / (norm(kx, m_nx) * norm(ky, m_ny));
  }
  if (!m_forward || !m_backward) throw std::runtime_error("FftPressureSolver: FFTW planning failed");
  m_lambda_x = eigenvalues(kx, m_nx);
  m_lambda_y = eigenvalues(ky, m_ny);
  m_kx = kx;
  m_ky = ky;
  m_planned = true;
}

void FftPressureSolver::setCoefficients(const PressureSystem& s) {
  m_system = s;
  m_nx = s.nx;
  m_ny = s.ny;
  const std::size_t sx = static_cast<std::size_t>(s.nx) + 1, nx = static_cast<std::size_t>(s.nx);
  // Split interior and boundary faces; classify each direction by its boundary faces.
  // Member scratch vectors: cleared, not freed, so repeated calls do not allocate.
  auto& ix = m_ix; auto& iy = m_iy; auto& bx_lo = m_bx_lo; auto& bx_hi = m_bx_hi; auto& by_lo = m_by_lo; auto& by_hi = m_by_hi;
  for (auto* v : {&ix, &iy, &bx_lo, &bx_hi, &by_lo, &by_hi}) v->clear();
  for (int j = 0; j < s.ny; ++j) {
    for (int i = 0; i <= s.nx; ++i) {
      const double c = s.cx[i + sx * j];
      if (s.periodic_x) { if (i < s.nx) ix.push_back(c); }
      else if (i == 0) bx_lo.push_back(c);
      else if (i == s.nx) bx_hi.push_back(c);
      else ix.push_back(c);
    }
  }
  for (int j = 0; j <= s.ny; ++j) {
    for (int i = 0; i < s.nx; ++i) {
      const double c = s.cy[i + nx * j];
      if (s.periodic_y) { if (j < s.ny) iy.push_back(c); }
      else if (j == 0) by_lo.push_back(c);
      else if (j == s.ny) by_hi.push_back(c);
      else iy.push_back(c);
    }
  }
  const auto kind = [](bool periodic, const std::vector<double>& lo, const std::vector<double>& hi) {
    if (periodic) return Kind::Periodic;
    const bool lo_d = std::any_of(lo.begin(), lo.end(), [](double c) { return c > 0.0; });
    const bool hi_d = std::any_of(hi.begin(), hi.end(), [](double c) { return c > 0.0; });
    if (lo_d) throw std::invalid_argument("FftPressureSolver: a Dirichlet face on the low side is not supported");
    return hi_d ? Kind::NeumannDirichlet : Kind::NeumannNeumann;
  };
  const Kind kx = kind(s.periodic_x, bx_lo, bx_hi), ky = kind(s.periodic_y, by_lo, by_hi);
  plan(kx, ky);
  const double cx = mean(ix), cy = mean(iy);
  m_direct = uniform(ix, cx) && uniform(iy, cy);
  if (kx == Kind::NeumannDirichlet) m_direct = m_direct && uniform(bx_hi, 2.0 * cx);
  if (ky == Kind::NeumannDirichlet) m_direct = m_direct && uniform(by_hi, 2.0 * cy);
  m_singular = kx != Kind::NeumannDirichlet && ky != Kind::NeumannDirichlet;
  if (m_tridiagonal_y) {
    thomasFactors(cx, cy);
  } else {
    m_inv_eig.resize(static_cast<std::size_t>(m_nx) * m_ny);
    for (int j = 0; j < m_ny; ++j) {
      for (int i = 0; i < m_nx; ++i) {
        const double e = cx * m_lambda_x[i] + cy * m_lambda_y[j];
        m_inv_eig[i + nx * j] = e > 0.0 ? m_scale / e : 0.0;  // the null mode (singular case) is dropped
      }
    }
  }
  const std::size_t n = static_cast<std::size_t>(m_nx) * m_ny;
  m_r.resize(n);
  m_z.resize(n);
  m_p.resize(n);
  m_q.resize(n);
}

// For x mode i the y operator is cy T + cx λx_i with T = tridiag(−1, 2, −1), except T_00 = 1
// (Neumann inlet: ghost p_−1 = p_0) and T_(n−1)(n−1) = 3 (Dirichlet face at half a cell: ghost
// p_n = −p_(n−1)), the operator whose DCT-IV eigenvalues are 2 − 2cos(π(k+½)/n).
void FftPressureSolver::thomasFactors(double cx, double cy) {
  const std::size_t nx = static_cast<std::size_t>(m_nx);
  m_thomas_cy = cy;
  m_thomas_c.resize(nx * m_ny);
  m_thomas_inv.resize(nx * m_ny);
  for (std::size_t i = 0; i < nx; ++i) {
    double c_prev = 0.0;
    for (int j = 0; j < m_ny; ++j) {
      const double t = (j > 0 ? 1.0 : 0.0) + (j + 1 < m_ny ? 1.0 : 0.0) + (j + 1 == m_ny ? 2.0 : 0.0);
      const double denominator = cy * t + cx * m_lambda_x[i] + cy * c_prev;  // b_j − a c'_(j−1), a = −cy
      const std::size_t k = i + nx * j;
      m_thomas_inv[k] = 1.0 / denominator;
      m_thomas_c[k] = -cy * m_thomas_inv[k];
      c_prev = m_thomas_c[k];
    }
  }
}

// Reads r, writes x: forward transform, divide by the eigenvalues (or solve the tridiagonal
// systems in y), backward transform.
void FftPressureSolver::transformSolve(std::span<const double> r, std::span<double> x) {
  const std::size_t n = r.size();
  std::copy(r.begin(), r.end(), m_buf);
  fftw_execute(m_forward);
  if (m_tridiagonal_y) {
    // All x modes at once, row by row (the inner loop runs over modes and vectorises).
    const std::size_t nx = static_cast<std::size_t>(m_nx);
    const double cy = m_thomas_cy;
    for (std::size_t i = 0; i < nx; ++i) m_buf[i] *= m_scale * m_thomas_inv[i];
    for (int j = 1; j < m_ny; ++j) {
      double* row = m_buf + nx * j;
      const double* below = row - nx;
      const double* inv = m_thomas_inv.data() + nx * j;
      for (std::size_t i = 0; i < nx; ++i) row[i] = (m_scale * row[i] + cy * below[i]) * inv[i];
    }
    for (int j = m_ny - 2; j >= 0; --j) {
      double* row = m_buf + nx * j;
      const double* above = row + nx;
      const double* c = m_thomas_c.data() + nx * j;
      for (std::size_t i = 0; i < nx; ++i) row[i] -= c[i] * above[i];
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) m_buf[k] *= m_inv_eig[k];
  }
  fftw_execute(m_backward);
  std::copy(m_buf, m_buf + n, x.begin());
}

PressureSolveStats FftPressureSolver::solve(std::span<const double> rhs, std::span<double> x, double tolerance) {
  if (!m_planned) throw std::logic_error("FftPressureSolver::solve before setCoefficients");
  PressureSolveStats stats;
  if (m_direct) {
    transformSolve(rhs, x);
    stats.iterations = 1;
    return stats;
  }
  // Preconditioned conjugate gradients (Saad, Iterative Methods, Alg. 9.1), start from x = 0.
  std::copy(rhs.begin(), rhs.end(), m_r.begin());
  if (m_singular) removeMean(m_r);
  const double norm_b = std::sqrt(dot(m_r, m_r));
  std::fill(x.begin(), x.end(), 0.0);
  if (norm_b == 0.0) return stats;
  transformSolve(m_r, m_z);
  std::copy(m_z.begin(), m_z.end(), m_p.begin());
  double rz = dot(m_r, m_z);
  const int max_iterations = 500;
  for (int it = 1; it <= max_iterations; ++it) {
    m_system.apply(m_p, m_q);
    const double alpha = rz / dot(m_p, m_q);
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] += alpha * m_p[k];
      m_r[k] -= alpha * m_q[k];
    }
    stats.iterations = it;
    stats.relative_residual = std::sqrt(dot(m_r, m_r)) / norm_b;
    if (stats.relative_residual <= tolerance) break;
    transformSolve(m_r, m_z);
    const double rz_new = dot(m_r, m_z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t k = 0; k < x.size(); ++k) m_p[k] = m_z[k] + beta * m_p[k];
  }
  if (m_singular) removeMean(x);
  return stats;
}

}  // namespace riser::gas
