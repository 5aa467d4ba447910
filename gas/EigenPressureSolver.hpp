#pragma once
/// \file General fallback pressure solver: Eigen sparse LDLT (Cholesky) factorisation,
/// refactorised whenever the coefficients change. Works for any coefficient field and any
/// combination of Neumann/Dirichlet/periodic sides; slower than the FFT solver for the
/// riser (see docs/gas.md, benchmarks).

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

#include "gas/PressureSolver.hpp"

namespace riser::gas {

/// Sparse direct solve of the pressure-correction system.
class EigenPressureSolver final : public PressureSolver {
 public:
  std::string name() const override { return "eigen"; }
  void setCoefficients(const PressureSystem& system) override;
  PressureSolveStats solve(std::span<const double> rhs, std::span<double> x, double tolerance) override;

 private:
  Eigen::SparseMatrix<double> m_matrix;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> m_ldlt;
  Eigen::VectorXd m_rhs, m_x;
  bool m_singular = false;
  std::vector<unsigned char> m_coupled;  // 0 for a cell without any face coefficient (inside an obstacle)
  int m_coupled_count = 0;
};

}  // namespace riser::gas
