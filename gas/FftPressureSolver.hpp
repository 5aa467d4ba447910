#pragma once
/// \file Fast pressure solver: FFTW real-to-real transforms diagonalise the constant-coefficient
/// operator exactly (direct solve); for variable coefficients (porosity, drag) the same
/// transform solve of the mean-coefficient operator preconditions a conjugate-gradient
/// iteration.
///
/// Per direction: periodic → R2HC/HC2R (real DFT), Neumann–Neumann → REDFT10/REDFT01
/// (DCT-II/III), Neumann below and Dirichlet above (the outlet) → REDFT11 (DCT-IV). The
/// eigenvalues of the 1D three-point operator in those bases are 2 − 2cos(2πk/n),
/// 2 − 2cos(πk/n) and 2 − 2cos(π(k+½)/n) (Strang, SIAM Review 41 (1999) 135, Table 1).
///
/// With the riser's Neumann inlet and Dirichlet outlet in y, only x is transformed: each x
/// mode then leaves a tridiagonal system in y, solved by the Thomas algorithm with factors
/// computed once per set of coefficients (Hockney's FACR(0); Swarztrauber, SIAM Review 19
/// (1977) 490). That is the same inverse with half the transforms.

#include <fftw3.h>

#include <vector>

#include "gas/PressureSolver.hpp"

namespace riser::gas {

/// FFT/DCT direct solve, or PCG preconditioned by it when the coefficients vary.
class FftPressureSolver final : public PressureSolver {
 public:
  FftPressureSolver() = default;
  ~FftPressureSolver() override;
  FftPressureSolver(const FftPressureSolver&) = delete;
  FftPressureSolver& operator=(const FftPressureSolver&) = delete;

  std::string name() const override { return "fft"; }
  void setCoefficients(const PressureSystem& system) override;
  PressureSolveStats solve(std::span<const double> rhs, std::span<double> x, double tolerance) override;

  /// True when the last coefficients were uniform, so solve() is a single direct transform solve.
  bool direct() const { return m_direct; }

 private:
  enum class Kind { Periodic, NeumannNeumann, NeumannDirichlet };
  void plan(Kind kx, Kind ky);
  /// x = M^{-1} r with the mean-coefficient operator (exact inverse when direct).
  void transformSolve(std::span<const double> r, std::span<double> x);
  /// Thomas factors of the y systems, one per x mode (m_tridiagonal_y).
  void thomasFactors(double cx, double cy);
  static std::vector<double> eigenvalues(Kind kind, int n);

  PressureSystem m_system;
  int m_nx = 0, m_ny = 0;
  Kind m_kx = Kind::Periodic, m_ky = Kind::Periodic;
  bool m_planned = false, m_direct = false, m_singular = false;
  bool m_tridiagonal_y = false;       // x transforms + Thomas in y (ky = NeumannDirichlet)
  double m_scale = 1.0;               // 1 / (normalisation of forward+backward transforms)
  std::vector<double> m_thomas_c, m_thomas_inv;  // per (x mode i, row j), i + nx j: c'_j and 1/denominator
  double m_thomas_cy = 0.0;                       // the y coefficient the factors were built for
  std::vector<double> m_lambda_x, m_lambda_y;
  std::vector<double> m_inv_eig;      // 1 / (cx λx + cy λy), 0 for the null mode (2D transform path only)
  double* m_buf = nullptr;            // fftw_malloc'ed work array, nx*ny
  fftw_plan m_forward = nullptr, m_backward = nullptr;
  std::vector<double> m_r, m_z, m_p, m_q;  // PCG work vectors
  std::vector<double> m_ix, m_iy, m_bx_lo, m_bx_hi, m_by_lo, m_by_hi;  // face classification scratch
};

}  // namespace riser::gas
