#pragma once
/// \file K-FIX-style porosity-weighted gas solver on a staggered (MAC) grid, seed 000 sec. 2.1.
///
/// Solves, with constant density ρ_g and porosity ε_g(x, t) given per cell,
///   ∂(ε ρ)/∂t + ∇·(ε ρ u) = 0                                               seed 000 Eq. (1)
///   ∂(ε ρ u)/∂t + ∇·(ε ρ u u) = −ε ∇p + ∇·(ε τ) + ε ρ g + ε b + (s − β u)   seed 000 Eq. (2)
/// with τ from seed 000 Eq. (4) and μ_g from Eq. (5) (the subgrid model), implicit Euler in
/// time, SIMPLEC outer iterations per step, upwind + deferred correction convection, and a
/// pressure correction solved by a PressureSolver (FFT/DCT by default). See docs/gas.md.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "gas/GasField.hpp"
#include "gas/GasParams.hpp"
#include "gas/ImmersedBoundary.hpp"
#include "gas/PressureSolver.hpp"
#include "gas/SubgridModel.hpp"

namespace riser::gas {

/// What one time step did.
struct StepReport {
  int iterations = 0;              ///< SIMPLEC outer iterations (momentum predictor + pressure correction)
  double residual = 0.0;           ///< max cell mass imbalance at the end of the step / (ρ u_ref A)
  double momentum_residual = 0.0;  ///< max |aP u − Σ a_nb u_nb − b| / aP / u_ref of the final field
  bool converged = false;          ///< both residuals ≤ tolerance within max_iterations
  int pressure_iterations = 0;     ///< pressure-solver iterations summed over the step (1 per direct solve)
  double pressure_time_share = 0.0;  ///< fraction of the step's wall time spent in the pressure solver
  double wall_time = 0.0;          ///< s
};

/// The gas phase: state, boundary conditions, one implicit SIMPLEC step at a time.
class GasSolver {
 public:
  /// Sets up arrays, models and the pressure solver (FFT plans are made here, once).
  GasSolver(const core::Grid& grid, const core::Boundaries& boundaries, const GasParams& params);
  ~GasSolver();
  GasSolver(const GasSolver&) = delete;
  GasSolver& operator=(const GasSolver&) = delete;

  /// Read-only view of the current state (valid while the solver lives).
  GasFieldView view() const;

  /// Porosity ε_g per cell (nx*ny) at the end of the coming step; the step's continuity
  /// equation includes (ε − ε_previous)/Δt.
  void setPorosity(std::span<const double> eps_g);
  /// Interphase coupling per cell: force per unit volume on the gas f = s − β u_g, with
  /// β ≥ 0 (kg m^-3 s^-1, implicit) and s (N/m^3, explicit); face values are the mean of the
  /// two cells sharing the face. Stays in effect until set again.
  void setInterphaseCoupling(std::span<const double> beta, std::span<const double> source_x,
                             std::span<const double> source_y);

  /// One implicit step of length dt; throws std::runtime_error (cell, step) on NaN or divergence.
  StepReport advance(double dt);
  /// One step of the configured time step.
  StepReport advance() { return advance(m_params.time_step); }

  /// Interstitial x-velocity at cell centres (mean of the two faces), nx*ny.
  void cellVelocityX(std::span<double> out) const;
  /// Interstitial y-velocity at cell centres, nx*ny.
  void cellVelocityY(std::span<double> out) const;
  /// Pressure at cell centres, Pa.
  std::span<const double> pressure() const { return m_p; }
  /// Effective viscosity μ_lam + μ_t per cell, Pa s (of the last iteration).
  std::span<const double> effectiveViscosity() const { return m_mu; }
  /// Strain-rate magnitude |S| = √(2 S:S) per cell, 1/s.
  std::span<const double> strainRate() const { return m_strain; }
  /// |S| at a point, bilinear between cell centres, 1/s.
  double strainRateAt(double x, double y) const;
  /// Vorticity ∂v/∂x − ∂u/∂y at cell centres (mean of the four corner values), 1/s, nx*ny.
  void cellVorticity(std::span<double> out) const;
  /// Force of the gas on each obstacle of the grid (core::Grid::obstacles order), N: pressure
  /// and viscous stress over its surface, as the momentum the discrete equations exchange
  /// with its faces (GasObstacles.cpp). From the step's last momentum assembly, which is that
  /// of the final field when the step converged.
  std::span<const Eigen::Vector2d> obstacleForces() const { return m_obstacle_force; }
  /// The obstacles' faces (empty without obstacles).
  const ImmersedBoundary& immersedBoundary() const { return m_ib; }
  /// Cells whose faces are all solid or closed sides: no flux to balance, so they are outside
  /// the pressure-correction system (every coefficient of their row is zero) and keep p' = 0.
  const std::vector<std::size_t>& enclosedCells() const { return m_enclosed; }
  /// Registry name of the pressure solver in use, and why it was chosen ("auto" resolved).
  const std::string& pressureSolverName() const { return m_pressure_solver_name; }
  const std::string& pressureSolverReason() const { return m_pressure_solver_reason; }
  /// Total gas momentum Σ ρ ε_f u_f V_f, kg m/s (boundary faces count half).
  Eigen::Vector2d totalMomentum() const;
  /// Net mass outflow of a cell divided by ρ: Σ_faces ε_f u_f·n A_f, m^3/s (continuity check).
  double volumeOutflow(int i, int j) const;

  /// State access for checkpoint/restore and initial fields: u on x-faces, v on y-faces, p.
  std::span<const double> u() const { return m_u; }
  std::span<const double> v() const { return m_v; }
  /// Replaces the state; boundary faces are then reset from the boundary conditions and the
  /// diagnostics (|S|, μ_eff) recomputed.
  void setState(std::span<const double> u, std::span<const double> v, std::span<const double> p);

  double time() const { return m_time; }
  /// Continues a checkpointed run: sets the solver's time and step count, after setState()
  /// and setPorosity() have restored the fields (the step count decides whether a porosity
  /// update also sets the previous porosity, which only the very first one does).
  void setClock(double time, long step) {
    m_time = time;
    m_step = step;
  }
  long step() const { return m_step; }
  const GasParams& params() const { return m_params; }
  const core::Grid& grid() const { return m_grid; }

 private:
  struct Coefficients {  // one linear equation per face: aP φ = Σ a_nb φ_nb + b
    std::vector<double> ap, ae, aw, an, as, b;  // ap holds 1/aP
    std::vector<double> rest;                   // b without the previous step's term ρ ε_old V u_old/Δt
    void resize(std::size_t n);
  };
  std::size_t iu(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(m_grid.nx + 1) * j; }
  std::size_t iv(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(m_grid.nx) * j; }
  std::size_t ic(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(m_grid.nx) * j; }
  int wrapX(int i) const { return m_periodic_x ? (i + m_grid.nx) % m_grid.nx : i; }
  int wrapY(int j) const { return m_periodic_y ? (j + m_grid.ny) % m_grid.ny : j; }
  static constexpr int GHOSTS = 2;  // ghost layers of the padded velocity copies
  double epsU(int i, int j) const { return m_eps_u[iu(i, j)]; }  // porosity at x-face
  double epsV(int i, int j) const { return m_eps_v[iv(i, j)]; }  // porosity at y-face
  double epsOldU(int i, int j) const { return m_eps_u_old[iu(i, j)]; }
  double epsOldV(int i, int j) const { return m_eps_v_old[iv(i, j)]; }
  /// ε μ at the corner (i dx, j dy).
  double cornerEpsMu(int i, int j) const { return m_corner_em[static_cast<std::size_t>(i) + static_cast<std::size_t>(m_grid.nx + 1) * j]; }
  /// u at any face index with ghosts, i in [-2, nx+2], j in [-2, ny+1] (padded copy).
  double uAt(int i, int j) const { return m_upad[static_cast<std::size_t>(i + GHOSTS) + m_upad_stride * static_cast<std::size_t>(j + GHOSTS)]; }
  /// v at any face index with ghosts, i in [-2, nx+1], j in [-2, ny+2].
  double vAt(int i, int j) const { return m_vpad[static_cast<std::size_t>(i + GHOSTS) + m_vpad_stride * static_cast<std::size_t>(j + GHOSTS)]; }
  double facePorosityU(const std::vector<double>& eps, int i, int j) const;
  double facePorosityV(const std::vector<double>& eps, int i, int j) const;
  void updateFacePorosity();
  void fillGhostsU();
  void fillGhostsV();

  void applyBoundaryValues();
  void computeFluxes();
  void updateViscosity();
  void refreshDerived();  // ghost layers, then |S|, μ_eff and the ε μ arrays
  void updatePressureSystem(double dt);
  void assembleU(double dt);
  void assembleV(double dt);
  template <Convection S> void assembleUWith(double dt);
  template <Convection S> void assembleVWith(double dt);
  void refreshTimeTerm(double dt);
  void immerseRowsU();  // obstacles: solid rows u = 0, no-slip at the surface, forces (GasObstacles.cpp)
  void immerseRowsV();
  void zeroSolidFaces();
  void immersePressureSystem();  // solid faces out of the pressure correction, cut faces with their own ã
  [[noreturn]] void throwDiverged(const std::string& what) const;
  struct RowStencil {  // a row of n unknown faces from `first`; inside it the neighbours are at ±1
    std::ptrdiff_t first = 0;
    int n = 0;
    std::ptrdiff_t west0 = 0, east_last = 0;  // west of the first face, east of the last (wrap, wall or itself)
    std::ptrdiff_t north = 0, south = 0;      // offsets to the neighbouring rows (0: itself, zero coefficient)
  };
  RowStencil uRow(int j) const;
  RowStencil vRow(int j) const;
  double momentumResidualU() const;
  double momentumResidualV() const;
  void sweepU();
  void sweepV();
  double massImbalance(double dt);     // fills m_rhs, returns max |imbalance|
  void correct();
  double referenceVelocity(double dt) const;
  void checkFinite() const;

  core::Grid m_grid;
  core::Boundaries m_bc;
  GasParams m_params;
  bool m_periodic_x, m_periodic_y, m_outlet;
  int m_iu_lo, m_iu_hi, m_jv_lo, m_jv_hi;  // ranges of unknown faces [lo, hi)
  double m_ax, m_ay, m_vol;                // x-face area, y-face area, cell volume
  std::unique_ptr<SubgridModel> m_subgrid;
  ImmersedBoundary m_ib;
  std::vector<Eigen::Vector2d> m_obstacle_force;  // N, per obstacle, of the last assembly
  std::vector<std::size_t> m_enclosed;  // cells without any pressure-system coefficient (inside a body)
  std::string m_pressure_solver_name, m_pressure_solver_reason;
  std::unique_ptr<PressureSolver> m_pressure_solver;
  PressureSystem m_system;
  bool m_coefficients_dirty = true;
  // The momentum coefficients in m_cu/m_cv are those of the current field, ε, β, s and
  // m_assembly_dt (the convergence check that ended the last step assembled them), so the
  // next step's predictor needs only its new time term.
  bool m_assembly_current = false;
  bool m_porosity_set = false;         // setPorosity() since the last step: ε_old changes at its end
  bool m_face_porosity_stale = false;  // ε_old changed: face porosities to recompute
  double m_assembly_dt = -1.0;
  double m_coefficients_dt = -1.0;

  std::vector<double> m_u, m_v, m_p, m_eps, m_eps_old, m_u_old, m_v_old;
  std::vector<double> m_mu, m_strain, m_beta, m_sx, m_sy;
  double m_source_max = 0.0;  // max over cells of |s_x| + |s_y|, N/m^3
  std::vector<double> m_em, m_corner_em;  // ε μ per cell and per cell corner ((nx+1)*(ny+1))
  std::vector<double> m_dudy, m_dvdx;     // shear derivatives at the corners
  std::vector<double> m_tx, m_ty;         // explicit parts of ε τ_xx, ε τ_yy per cell
  std::vector<double> m_qx, m_qy;         // explicit parts of ε τ_xy per corner (for u, for v)
  std::vector<double> m_lines;            // assembly scratch: 9 lines of face values (see GasMomentum.cpp)
  std::size_t m_line_stride = 0;
  std::vector<double> m_eps_u, m_eps_v, m_eps_u_old, m_eps_v_old;  // face porosities
  std::vector<double> m_upad, m_vpad;     // velocities with ghost layers
  std::size_t m_upad_stride = 0, m_vpad_stride = 0;
  std::vector<double> m_gx, m_gy;    // mass fluxes through x- and y-faces, kg/s
  std::vector<double> m_du, m_dv;    // SIMPLEC velocity-correction coefficients
  std::vector<double> m_rhs, m_pc;   // pressure-correction rhs and solution
  std::vector<double> m_inlet_v;     // superficial inlet velocity per bottom face (the inlet's profile), m/s
  Coefficients m_cu, m_cv;
  double m_time = 0.0;
  long m_step = 0;
};

}  // namespace riser::gas
