#pragma once
/// \file The pressure-correction system of the SIMPLEC loop and the interface of its solvers.
///
/// The system is  Σ_faces c_f (x_c − x_nb) = rhs_c  over the cells of the staggered grid:
/// a symmetric, diagonally dominant M-matrix with one coefficient per face (c_f ≥ 0; the
/// gas solver uses c_f = ρ ε_f² A_f² / ã_f, in m s). A boundary face
/// with c_f > 0 is a Dirichlet face (x = 0 on the far side, already folded into c_f by the
/// caller), c_f = 0 a Neumann face. Without Dirichlet faces the matrix is singular (constants
/// are its null space): rhs must sum to zero and the solution returned has zero mean.

#include <span>
#include <string>
#include <vector>

namespace riser::gas {

/// Face coefficients of the pressure-correction equation.
struct PressureSystem {
  int nx = 0, ny = 0;
  bool periodic_x = false, periodic_y = false;
  /// x-face coefficients, (nx+1)*ny, face i between cells i-1 and i (index i + (nx+1) j).
  /// Periodic in x: face 0 couples cells nx-1 and 0 and face nx is unused.
  std::vector<double> cx;
  /// y-face coefficients, nx*(ny+1), face j between cells j-1 and j (index i + nx j).
  std::vector<double> cy;

  /// Sizes the arrays for an nx x ny grid, all coefficients zero.
  void resize(int nx, int ny, bool periodic_x, bool periodic_y);
  /// y = A x (no allocation).
  void apply(std::span<const double> x, std::span<double> y) const;
  /// True when no boundary face carries a Dirichlet coefficient.
  bool singular() const;
};

/// Iteration count and final relative residual of one solve.
struct PressureSolveStats {
  int iterations = 0;
  double relative_residual = 0.0;
};

/// Solves the pressure-correction system; one implementation = one file pair (PressureSolvers.hpp).
class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  /// Registry name of the solver ("fft", "eigen").
  virtual std::string name() const = 0;
  /// Takes new coefficients (called only when they changed: new porosity, drag or time step).
  virtual void setCoefficients(const PressureSystem& system) = 0;
  /// Solves A x = rhs to relative residual `tolerance` (direct solvers ignore it).
  virtual PressureSolveStats solve(std::span<const double> rhs, std::span<double> x, double tolerance) = 0;
};

}  // namespace riser::gas
