#include "gas/GasSolver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Simd.hpp"
#include "gas/GasSolverDetail.hpp"
#include "gas/PressureSolvers.hpp"
#include "gas/SubgridModels.hpp"

namespace riser::gas {
namespace {

using core::BoundaryKind;
using detail::Tangential;
using detail::tangential;

// max |a_k|; four running maxima so that the comparisons overlap (max is exact in any order).
double maxAbs(const std::vector<double>& a) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t k = 0;
  for (; k + 4 <= a.size(); k += 4)
    for (int l = 0; l < 4; ++l) m[l] = std::max(m[l], std::abs(a[k + l]));
  for (; k < a.size(); ++k) m[0] = std::max(m[0], std::abs(a[k]));
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

}  // namespace

void GasSolver::Coefficients::resize(std::size_t n) {
  for (auto* a : {&ap, &ae, &aw, &an, &as, &b, &rest}) a->assign(n, 0.0);
}

GasSolver::GasSolver(const core::Grid& grid, const core::Boundaries& bc, const GasParams& params)
    : m_grid(grid),
      m_bc(bc),
      m_params(params),
      m_periodic_x(bc.periodicX()),
      m_periodic_y(bc.periodicY()),
      m_outlet(bc.top.kind == BoundaryKind::Outlet) {
  if (bc.left.kind == BoundaryKind::Inlet || bc.left.kind == BoundaryKind::Outlet ||
      bc.right.kind == BoundaryKind::Inlet || bc.right.kind == BoundaryKind::Outlet) {
    throw std::invalid_argument("GasSolver: inlets and outlets are only supported at the bottom and top");
  }
  if ((bc.left.kind == BoundaryKind::Periodic) != (bc.right.kind == BoundaryKind::Periodic) ||
      (bc.bottom.kind == BoundaryKind::Periodic) != (bc.top.kind == BoundaryKind::Periodic)) {
    throw std::invalid_argument("GasSolver: periodic sides come in pairs");
  }
  if (bc.bottom.kind == BoundaryKind::Outlet || bc.top.kind == BoundaryKind::Inlet) {
    throw std::invalid_argument("GasSolver: the inlet must be at the bottom and the outlet at the top");
  }
  const int nx = grid.nx, ny = grid.ny;
  m_iu_lo = m_periodic_x ? 0 : 1;
  m_iu_hi = nx;
  m_jv_lo = m_periodic_y ? 0 : 1;
  m_jv_hi = m_outlet ? ny + 1 : ny;
  m_ax = grid.dy * grid.depth;
  m_ay = grid.dx * grid.depth;
  m_vol = grid.cellVolume();
  const std::size_t nu = static_cast<std::size_t>(nx + 1) * ny, nv = static_cast<std::size_t>(nx) * (ny + 1);
  const std::size_t nc = grid.cells();
  m_u.assign(nu, 0.0);
  m_v.assign(nv, 0.0);
  m_u_old.assign(nu, 0.0);
  m_v_old.assign(nv, 0.0);
  m_p.assign(nc, 0.0);
  m_eps.assign(nc, 1.0);
  m_eps_old.assign(nc, 1.0);
  m_mu.assign(nc, params.viscosity);
  m_em.assign(nc, params.viscosity);
  const std::size_t ncorner = static_cast<std::size_t>(nx + 1) * (ny + 1);
  m_corner_em.assign(ncorner, params.viscosity);
  for (auto* a : {&m_dudy, &m_dvdx, &m_qx, &m_qy}) a->assign(ncorner, 0.0);
  m_tx.assign(nc, 0.0);
  m_ty.assign(nc, 0.0);
  m_line_stride = static_cast<std::size_t>(nx) + 2;
  m_lines.assign(9 * m_line_stride, 0.0);
  m_eps_u.assign(nu, 1.0);
  m_eps_u_old.assign(nu, 1.0);
  m_eps_v.assign(nv, 1.0);
  m_eps_v_old.assign(nv, 1.0);
  m_upad_stride = static_cast<std::size_t>(nx + 1 + 2 * GHOSTS);
  m_vpad_stride = static_cast<std::size_t>(nx + 2 * GHOSTS);
  m_upad.assign(m_upad_stride * (ny + 2 * GHOSTS), 0.0);
  m_vpad.assign(m_vpad_stride * (ny + 1 + 2 * GHOSTS), 0.0);
  m_strain.assign(nc, 0.0);
  m_beta.assign(nc, 0.0);
  m_sx.assign(nc, 0.0);
  m_sy.assign(nc, 0.0);
  m_gx.assign(nu, 0.0);
  m_gy.assign(nv, 0.0);
  m_du.assign(nu, 0.0);
  m_dv.assign(nv, 0.0);
  m_rhs.assign(nc, 0.0);
  m_pc.assign(nc, 0.0);
  m_cu.resize(nu);
  m_cv.resize(nv);
  m_system.resize(nx, ny, m_periodic_x, m_periodic_y);
  m_subgrid = subgridModels().create(params.subgrid_model, params);
  m_ib = ImmersedBoundary(grid, m_iu_lo, m_iu_hi, m_jv_lo, m_jv_hi);
  m_obstacle_force.assign(m_ib.obstacles(), Eigen::Vector2d::Zero());
  const PressureSolverChoice choice = choosePressureSolver(params.solver.pressure_solver, !m_ib.empty());
  m_pressure_solver_name = choice.name;
  m_pressure_solver_reason = choice.reason;
  m_pressure_solver = pressureSolvers().create(m_pressure_solver_name);
  // Initial field: uniform (default zero, seed 000 sec. 2.4) or plug flow from the inlet.
  const double u0 = params.initial.velocity_x;
  // The inlet's profile, integrated over each bottom face (core::Boundary::inletVelocity).
  m_inlet_v.assign(static_cast<std::size_t>(nx), 0.0);
  if (bc.bottom.kind == BoundaryKind::Inlet)
    for (int i = 0; i < nx; ++i)
      m_inlet_v[static_cast<std::size_t>(i)] =
          bc.bottom.inletVelocity(i * grid.dx, (i + 1) * grid.dx, nx * grid.dx);
  // Plug flow copies the inlet's profile into every row (divergence-free: v depends on x only).
  const bool from_inlet = params.initial.from_inlet && bc.bottom.kind == BoundaryKind::Inlet;
  for (int j = 0; j < ny; ++j)
    for (int i = m_iu_lo; i < m_iu_hi; ++i) m_u[iu(i, j)] = u0;
  for (int j = m_jv_lo; j < m_jv_hi; ++j)
    for (int i = 0; i < nx; ++i)
      m_v[iv(i, j)] = from_inlet ? m_inlet_v[static_cast<std::size_t>(i)] : params.initial.velocity_y;
  applyBoundaryValues();
  m_p.assign(nc, bc.top.kind == BoundaryKind::Outlet ? bc.top.pressure : 0.0);
  updateFacePorosity();
  computeFluxes();
  refreshDerived();
}

GasSolver::~GasSolver() = default;

GasFieldView GasSolver::view() const {
  GasFieldView view;
  view.grid = &m_grid;
  view.u = m_u;
  view.v = m_v;
  view.pressure = m_p;
  view.porosity = m_eps;
  view.density = m_params.density;
  view.viscosity = m_params.viscosity;
  view.periodic_x = m_periodic_x;
  view.periodic_y = m_periodic_y;
  view.left = tangential(m_bc.left);  // the ghosts of fillGhostsU/V, so samples match the solver's walls
  view.right = tangential(m_bc.right);
  view.bottom = tangential(m_bc.bottom);
  view.top = tangential(m_bc.top);
  view.inlet_bottom = m_bc.bottom.kind == BoundaryKind::Inlet;
  return view;
}

void GasSolver::setPorosity(std::span<const double> eps_g) {
  if (eps_g.size() != m_eps.size()) throw std::invalid_argument("GasSolver::setPorosity: size is not nx*ny");
  for (std::size_t c = 0; c < eps_g.size(); ++c) {
    if (!(eps_g[c] > 0.0 && eps_g[c] <= 1.0)) throw std::invalid_argument("GasSolver::setPorosity: porosity outside (0, 1]");
  }
  std::copy(eps_g.begin(), eps_g.end(), m_eps.begin());
  if (m_step == 0) std::copy(eps_g.begin(), eps_g.end(), m_eps_old.begin());  // the initial field
  updateFacePorosity();
  m_porosity_set = true;
  m_coefficients_dirty = true;
  m_assembly_current = false;
}

void GasSolver::setInterphaseCoupling(std::span<const double> beta, std::span<const double> source_x,
                                      std::span<const double> source_y) {
  if (beta.size() != m_beta.size() || source_x.size() != m_sx.size() || source_y.size() != m_sy.size()) {
    throw std::invalid_argument("GasSolver::setInterphaseCoupling: arrays must have nx*ny entries");
  }
  bool beta_changed = false, source_changed = false;
  for (std::size_t c = 0; c < beta.size(); ++c) {
    if (!(beta[c] >= 0.0)) throw std::invalid_argument("GasSolver::setInterphaseCoupling: beta must be >= 0");
    beta_changed = beta_changed || beta[c] != m_beta[c];
    source_changed = source_changed || source_x[c] != m_sx[c] || source_y[c] != m_sy[c];
  }
  if (beta_changed || source_changed) m_assembly_current = false;
  std::copy(beta.begin(), beta.end(), m_beta.begin());
  std::copy(source_x.begin(), source_x.end(), m_sx.begin());
  std::copy(source_y.begin(), source_y.end(), m_sy.begin());
  m_source_max = 0.0;  // max |s_x| + |s_y|, for the reference velocity
  for (std::size_t c = 0; c < m_sx.size(); ++c) m_source_max = std::max(m_source_max, std::abs(m_sx[c]) + std::abs(m_sy[c]));
  if (beta_changed) m_coefficients_dirty = true;
}

// ---------------------------------------------------------------------------------------
// Face and corner values.

// Face porosity: mean of the two cells sharing the face; a boundary face takes its cell's.
double GasSolver::facePorosityU(const std::vector<double>& eps, int i, int j) const {
  if (!m_periodic_x && i == 0) return eps[ic(0, j)];
  if (!m_periodic_x && i == m_grid.nx) return eps[ic(m_grid.nx - 1, j)];
  return 0.5 * (eps[ic(wrapX(i - 1), j)] + eps[ic(wrapX(i), j)]);
}
double GasSolver::facePorosityV(const std::vector<double>& eps, int i, int j) const {
  if (!m_periodic_y && j == 0) return eps[ic(i, 0)];
  if (!m_periodic_y && j == m_grid.ny) return eps[ic(i, m_grid.ny - 1)];
  return 0.5 * (eps[ic(i, wrapY(j - 1))] + eps[ic(i, wrapY(j))]);
}

// Reads m_eps and m_eps_old, writes the face porosities (once per step or porosity change).
void GasSolver::updateFacePorosity() {
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i <= m_grid.nx; ++i) {
      m_eps_u[iu(i, j)] = facePorosityU(m_eps, i, j);
      m_eps_u_old[iu(i, j)] = facePorosityU(m_eps_old, i, j);
    }
  for (int j = 0; j <= m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) {
      m_eps_v[iv(i, j)] = facePorosityV(m_eps, i, j);
      m_eps_v_old[iv(i, j)] = facePorosityV(m_eps_old, i, j);
    }
}

// Padded copies of u and v with two ghost layers (read by the stencils through uAt/vAt):
// periodic sides wrap; along the normal of a wall the face values are reflected oddly
// about the wall face (linear extrapolation); across a side for the tangential component
// the ghost mirrors the interior about the side: 2 U_b − φ for a Dirichlet side (no-slip
// wall, inlet), φ for a zero-gradient one (free-slip wall, outlet).
void GasSolver::fillGhostsU() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const auto at = [&](int i, int j) -> double& { return m_upad[static_cast<std::size_t>(i + GHOSTS) + m_upad_stride * static_cast<std::size_t>(j + GHOSTS)]; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i <= nx; ++i) at(i, j) = m_u[iu(i, j)];
    for (int k = 1; k <= GHOSTS; ++k) {
      if (m_periodic_x) {
        at(-k, j) = m_u[iu(nx - k, j)];
        at(nx + k, j) = m_u[iu(k, j)];
      } else {
        at(-k, j) = 2.0 * m_u[iu(0, j)] - m_u[iu(k, j)];
        at(nx + k, j) = 2.0 * m_u[iu(nx, j)] - m_u[iu(nx - k, j)];
      }
    }
  }
  const Tangential bottom = tangential(m_bc.bottom), top = tangential(m_bc.top);
  for (int i = -GHOSTS; i <= nx + GHOSTS; ++i) {
    for (int k = 1; k <= GHOSTS; ++k) {
      if (m_periodic_y) {
        at(i, -k) = at(i, ny - k);
        at(i, ny - 1 + k) = at(i, k - 1);
      } else {
        at(i, -k) = bottom.dirichlet ? 2.0 * bottom.value - at(i, k - 1) : at(i, k - 1);
        at(i, ny - 1 + k) = top.dirichlet ? 2.0 * top.value - at(i, ny - k) : at(i, ny - k);
      }
    }
  }
}

void GasSolver::fillGhostsV() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const auto at = [&](int i, int j) -> double& { return m_vpad[static_cast<std::size_t>(i + GHOSTS) + m_vpad_stride * static_cast<std::size_t>(j + GHOSTS)]; };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j <= ny; ++j) at(i, j) = m_v[iv(i, j)];
    for (int k = 1; k <= GHOSTS; ++k) {
      if (m_periodic_y) {
        at(i, -k) = m_v[iv(i, ny - k)];
        at(i, ny + k) = m_v[iv(i, k)];
      } else {
        at(i, -k) = 2.0 * m_v[iv(i, 0)] - m_v[iv(i, k)];
        at(i, ny + k) = 2.0 * m_v[iv(i, ny)] - m_v[iv(i, ny - k)];
      }
    }
  }
  const Tangential left = tangential(m_bc.left), right = tangential(m_bc.right);
  for (int j = -GHOSTS; j <= ny + GHOSTS; ++j) {
    for (int k = 1; k <= GHOSTS; ++k) {
      if (m_periodic_x) {
        at(-k, j) = at(nx - k, j);
        at(nx - 1 + k, j) = at(k - 1, j);
      } else {
        at(-k, j) = left.dirichlet ? 2.0 * left.value - at(k - 1, j) : at(k - 1, j);
        at(nx - 1 + k, j) = right.dirichlet ? 2.0 * right.value - at(nx - k, j) : at(nx - k, j);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Boundary values, fluxes, viscosity.

// Writes the fixed boundary faces: walls (zero normal velocity), inlet (v = U / ε, the
// superficial inlet velocity made interstitial), periodic copies.
void GasSolver::applyBoundaryValues() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  for (int j = 0; j < ny; ++j) {
    if (m_periodic_x) m_u[iu(nx, j)] = m_u[iu(0, j)];
    else m_u[iu(0, j)] = m_u[iu(nx, j)] = 0.0;
  }
  for (int i = 0; i < nx; ++i) {
    if (m_periodic_y) {
      m_v[iv(i, ny)] = m_v[iv(i, 0)];
      continue;
    }
    m_v[iv(i, 0)] = m_bc.bottom.kind == BoundaryKind::Inlet
                        ? m_inlet_v[static_cast<std::size_t>(i)] / m_eps[ic(i, 0)]
                        : 0.0;
    if (!m_outlet) m_v[iv(i, ny)] = 0.0;
  }
  zeroSolidFaces();
}

// Mass fluxes ρ ε_f u_f A through every face (kg/s), from the current velocities.
RISER_SIMD_CLONES void GasSolver::computeFluxes() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double rho = m_params.density, ax = m_ax, ay = m_ay;
  const double *eu = m_eps_u.data(), *u = m_u.data(), *ev = m_eps_v.data(), *v = m_v.data();
  double *gx = m_gx.data(), *gy = m_gy.data();
  const std::size_t nu = static_cast<std::size_t>(nx + 1) * ny, nv = static_cast<std::size_t>(nx) * (ny + 1);
#pragma GCC ivdep  // gx, gy are written only, and overlap nothing read
  for (std::size_t f = 0; f < nu; ++f) gx[f] = rho * eu[f] * u[f] * ax;
#pragma GCC ivdep
  for (std::size_t f = 0; f < nv; ++f) gy[f] = rho * ev[f] * v[f] * ay;
}

void GasSolver::refreshDerived() {
  fillGhostsU();
  fillGhostsV();
  updateViscosity();
}

// |S| = √(2 S:S) per cell (normal strains exact at the centre, shear strain the mean of the
// four corner values), then μ_eff = μ_lam + μ_t from the subgrid model (seed 000 Eq. 5).
RISER_SIMD_CLONES void GasSolver::updateViscosity() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double dx = m_grid.dx, dy = m_grid.dy;
  const std::size_t sc = static_cast<std::size_t>(nx) + 1;  // corner stride
  // Shear derivatives at the corners (i dx, j dy), where the MAC grid has them exactly.
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m_dudy[i + sc * j] = (uAt(i, j) - uAt(i, j - 1)) / dy;
      m_dvdx[i + sc * j] = (vAt(i, j) - vAt(i - 1, j)) / dx;
    }
  }
  // Row pointers (the per-row loops then vectorise: GCC is told that the rows written, |S| and
  // μ, do not overlap the rows read).
  for (int j = 0; j < ny; ++j) {
    const double *u = m_u.data() + iu(0, j), *vs = m_v.data() + iv(0, j), *vn = vs + nx;
    const double *dudy = m_dudy.data() + sc * j, *dvdx = m_dvdx.data() + sc * j;
    double *strain = m_strain.data() + ic(0, j), *mu = m_mu.data() + ic(0, j);
    const double mu_lam = m_params.viscosity;
#pragma GCC ivdep
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = i;
      const double sxx = (u[i + 1] - u[i]) / dx;
      const double syy = (vn[i] - vs[i]) / dy;
      const double sxy = 0.125 * (dudy[k] + dvdx[k] + dudy[k + 1] + dvdx[k + 1] + dudy[k + sc] + dvdx[k + sc] +
                                  dudy[k + sc + 1] + dvdx[k + sc + 1]);
      strain[i] = std::sqrt(2.0 * (sxx * sxx + syy * syy + 2.0 * sxy * sxy));
      mu[i] = mu_lam;
    }
  }
  m_subgrid->addEddyViscosity(m_strain, m_params.density, std::sqrt(dx * dy), m_mu);  // seed 000 Eq. (5)
  // ε μ per cell and at the corners (mean of the up to four cells touching the corner).
  for (std::size_t c = 0; c < m_mu.size(); ++c) m_em[c] = m_eps[c] * m_mu[c];
  // Columns i0 = i - 1, i1 = i of the corner's cells, wrapped (periodic) or clamped (walls):
  // only the two end corners of a row differ from that, so they are set apart from the loop.
  const int first_i0 = m_periodic_x ? nx - 1 : 0, last_i1 = m_periodic_x ? 0 : nx - 1;
  for (int j = 0; j <= ny; ++j) {
    int j0 = j - 1, j1 = j;
    if (m_periodic_y) { j0 = wrapY(j0); j1 = wrapY(j1); }
    else { j0 = std::max(j0, 0); j1 = std::min(j1, ny - 1); }
    const double *e0 = m_em.data() + ic(0, j0), *e1 = m_em.data() + ic(0, j1);
    double* ce = m_corner_em.data() + sc * j;
    ce[0] = 0.25 * (e0[first_i0] + e0[0] + e1[first_i0] + e1[0]);
    for (int i = 1; i < nx; ++i) ce[i] = 0.25 * (e0[i - 1] + e0[i] + e1[i - 1] + e1[i]);
    ce[nx] = 0.25 * (e0[nx - 1] + e0[last_i1] + e1[nx - 1] + e1[last_i1]);
  }
  // the parts of ε τ_xy (seed 000 Eq. 4) not treated implicitly by each component
  for (std::size_t k = 0; k < m_corner_em.size(); ++k) {
    m_qx[k] = m_corner_em[k] * m_dvdx[k];
    m_qy[k] = m_corner_em[k] * m_dudy[k];
  }
  // the parts of ε τ_xx and ε τ_yy not treated implicitly: ε μ (∂u/∂x − ⅔ ∇·u), ε μ (∂v/∂y − ⅔ ∇·u)
  for (int j = 0; j < ny; ++j) {
    const double *u = m_u.data() + iu(0, j), *vs = m_v.data() + iv(0, j), *vn = vs + nx, *em = m_em.data() + ic(0, j);
    double *tx = m_tx.data() + ic(0, j), *ty = m_ty.data() + ic(0, j);
#pragma GCC ivdep
    for (int i = 0; i < nx; ++i) {
      const double sxx = (u[i + 1] - u[i]) / dx;
      const double syy = (vn[i] - vs[i]) / dy;
      const double div = sxx + syy;
      tx[i] = em[i] * (sxx - 2.0 / 3.0 * div);
      ty[i] = em[i] * (syy - 2.0 / 3.0 * div);
    }
  }
}

// SIMPLEC: u'_f = d_f (p'_L − p'_R) with d_f = ε_f A_f / ã_f and ã_f = ρ ε_f V/Δt + β_f V,
// the part of a_P left after subtracting Σ a_nb (Van Doormaal & Raithby 1984). The
// converged solution does not depend on d, only the convergence rate does; this choice keeps
// the pressure operator constant-coefficient (FFT-direct) whenever ε and β are uniform.
void GasSolver::updatePressureSystem(double dt) {
  if (!m_coefficients_dirty && dt == m_coefficients_dt) return;
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double rho = m_params.density;
  std::fill(m_system.cx.begin(), m_system.cx.end(), 0.0);
  std::fill(m_system.cy.begin(), m_system.cy.end(), 0.0);
  for (int j = 0; j < ny; ++j) {
    for (int i = m_iu_lo; i < m_iu_hi; ++i) {
      const double e = epsU(i, j);
      const double beta = 0.5 * (m_beta[ic(wrapX(i - 1), j)] + m_beta[ic(wrapX(i), j)]);
      const double d = e * m_ax / (rho * e * m_vol / dt + beta * m_vol);
      m_du[iu(i, j)] = d;
      m_system.cx[iu(i, j)] = rho * e * m_ax * d;
    }
  }
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double e = epsV(i, j);
      const int jl = wrapY(j - 1), jh = j == ny ? ny - 1 : wrapY(j);
      const double beta = 0.5 * (m_beta[ic(i, jl)] + m_beta[ic(i, jh)]);
      const double d = e * m_ay / (rho * e * m_vol / dt + beta * m_vol);
      m_dv[iv(i, j)] = d;
      // The outlet face sits half a cell from the last centre, with p' = 0 on it: twice the coefficient.
      m_system.cy[iv(i, j)] = (j == ny ? 2.0 : 1.0) * rho * e * m_ay * d;
    }
  }
  immersePressureSystem();
  m_pressure_solver->setCoefficients(m_system);
  m_coefficients_dirty = false;
  m_coefficients_dt = dt;
}

// ---------------------------------------------------------------------------------------
// Pressure correction.

// rhs_c = −(ρ V (ε − ε_old)/Δt + Σ outflow), seed 000 Eq. (1) per cell; returns max |imbalance|.
// A non-finite imbalance anywhere makes `poison` non-finite (0 · ±inf and 0 · NaN are NaN), so
// the loop needs no per-cell test; the cell is looked up only on that error path.
RISER_SIMD_CLONES double GasSolver::massImbalance(double dt) {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double k = m_params.density * m_vol / dt;
  double worst = 0.0, poison = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double *gx = m_gx.data() + iu(0, j), *gs = m_gy.data() + iv(0, j), *gn = gs + nx;
    const double *e = m_eps.data() + ic(0, j), *e_old = m_eps_old.data() + ic(0, j);
    double* rhs = m_rhs.data() + ic(0, j);
    for (int i = 0; i < nx; ++i) {
      const double m = k * (e[i] - e_old[i]) + gx[i + 1] - gx[i] + gn[i] - gs[i];
      rhs[i] = -m;
      worst = std::max(worst, std::abs(m));
      poison += 0.0 * m;
    }
  }
  if (!std::isfinite(poison)) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        if (!std::isfinite(m_rhs[ic(i, j)])) {
          std::ostringstream msg;
          msg << "gas solver diverged: non-finite mass imbalance in cell (" << i << ", " << j << ") at step "
              << m_step + 1;
          throw std::runtime_error(msg.str());
        }
      }
    }
  }
  return worst;
}

// u' = d (p'_L − p'_R) on unknown faces (outlet: p' = 0 on the face), p += p'.
void GasSolver::correct() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  for (int j = 0; j < ny; ++j)
    for (int i = m_iu_lo; i < m_iu_hi; ++i) m_u[iu(i, j)] += m_du[iu(i, j)] * (m_pc[ic(wrapX(i - 1), j)] - m_pc[ic(wrapX(i), j)]);
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double below = m_pc[ic(i, wrapY(j - 1))];
      const double above = j == ny ? -below : m_pc[ic(i, wrapY(j))];
      m_v[iv(i, j)] += m_dv[iv(i, j)] * (below - above);
    }
  }
  for (std::size_t c = 0; c < m_p.size(); ++c) m_p[c] += m_pc[c];
  applyBoundaryValues();
  computeFluxes();
}

// Velocity scale for the residuals: the largest face velocity or boundary speed, the
// velocity a porosity change drives, or what the body forces produce in one step from rest
// (so a quiescent start has a finite scale).
double GasSolver::referenceVelocity(double dt) const {
  double u_ref = std::max(maxAbs(m_u), maxAbs(m_v));
  for (const auto* b : {&m_bc.left, &m_bc.right, &m_bc.bottom, &m_bc.top}) u_ref = std::max(u_ref, std::abs(b->wall_velocity));
  // the velocity that carries the gas displaced by a porosity change through one face
  double deps = 0.0;  // ε = ε_old unless setPorosity() was called since the last step
  if (m_porosity_set)
    for (std::size_t c = 0; c < m_eps.size(); ++c) deps = std::max(deps, std::abs(m_eps[c] - m_eps_old[c]));
  u_ref = std::max(u_ref, deps * m_vol / (dt * std::min(m_ax, m_ay)));
  const double rho = m_params.density;
  const double force =
      std::abs(m_params.gravity) * rho + std::hypot(m_params.body_force_x, m_params.body_force_y) + m_source_max;
  return std::max({u_ref, force * dt / rho, 1e-30});
}

void GasSolver::throwDiverged(const std::string& what) const {
  double worst = -1.0;
  int wi = 0, wj = 0;
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) {
      const double m = std::abs(m_rhs[ic(i, j)]);
      if (!(m <= worst)) { worst = m; wi = i; wj = j; }
    }
  std::ostringstream msg;
  msg << "gas solver diverged at step " << m_step + 1 << " (" << what << "); worst cell (" << wi << ", " << wj << ")";
  throw std::runtime_error(msg.str());
}

void GasSolver::checkFinite() const {
  double poison[4] = {0.0, 0.0, 0.0, 0.0};  // non-finite iff some value is (see massImbalance)
  for (const auto* a : {&m_u, &m_v, &m_p}) {  // four sums: independent additions overlap
    const std::size_t n = a->size();
    std::size_t k = 0;
    for (; k + 4 <= n; k += 4)
      for (int l = 0; l < 4; ++l) poison[l] += 0.0 * (*a)[k + l];
    for (; k < n; ++k) poison[0] += 0.0 * (*a)[k];
  }
  if (std::isfinite(poison[0] + poison[1] + poison[2] + poison[3])) return;
  for (int j = 0; j < m_grid.ny; ++j) {
    for (int i = 0; i < m_grid.nx; ++i) {
      if (!std::isfinite(m_u[iu(i, j)]) || !std::isfinite(m_v[iv(i, j)]) || !std::isfinite(m_p[ic(i, j)])) {
        std::ostringstream msg;
        msg << "gas solver diverged: non-finite velocity or pressure in cell (" << i << ", " << j << ") at step "
            << m_step + 1;
        throw std::runtime_error(msg.str());
      }
    }
  }
}

StepReport GasSolver::advance(double dt) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  StepReport report;
  if (m_face_porosity_stale) updateFacePorosity();  // ε_old changed at the end of the last step
  m_face_porosity_stale = false;
  applyBoundaryValues();
  std::copy(m_u.begin(), m_u.end(), m_u_old.begin());
  std::copy(m_v.begin(), m_v.end(), m_v_old.begin());
  const auto tc = Clock::now();
  updatePressureSystem(dt);  // refactorises / re-plans only when ε, β or Δt changed
  double pressure_seconds = std::chrono::duration<double>(Clock::now() - tc).count();
  computeFluxes();
  const double u_ref = referenceVelocity(dt);
  const double m_ref = m_params.density * u_ref * std::max(m_ax, m_ay);
  // Outer iterations. Iteration k ≥ 2 starts by testing the fixed point: if the corrected
  // field already satisfies the freshly assembled momentum equations (the continuity
  // equation it satisfies after every correction, to the pressure solver's tolerance), stop.
  // The first predictor reuses the last step's convergence-check assembly when it is still
  // that of the current state (same field, ε, β, s and Δt): only the u_old term is new.
  for (int k = 1; k <= m_params.solver.max_iterations; ++k) {
    if (k == 1 && m_assembly_current && m_assembly_dt == dt) {
      refreshTimeTerm(dt);
    } else {
      refreshDerived();
      assembleU(dt);
      assembleV(dt);
    }
    m_assembly_current = false;
    if (k > 1) {  // the first field is the previous step's: no point testing it
      report.momentum_residual = std::max(momentumResidualU(), momentumResidualV()) / u_ref;
      if (!std::isfinite(report.momentum_residual)) throwDiverged("non-finite momentum residual");
      if (report.momentum_residual <= m_params.solver.tolerance) {
        report.converged = true;
        m_assembly_current = true;  // of the final field: the next step can start from it
        m_assembly_dt = dt;
        break;
      }
    }
    report.iterations = k;
    sweepU();
    sweepV();
    applyBoundaryValues();
    computeFluxes();
    const double predictor_imbalance = massImbalance(dt) / m_ref;
    if (predictor_imbalance > 1e12) throwDiverged("mass residual above 1e12");
    const auto tp = Clock::now();
    const PressureSolveStats stats = m_pressure_solver->solve(m_rhs, m_pc, m_params.solver.pressure_tolerance);
    pressure_seconds += std::chrono::duration<double>(Clock::now() - tp).count();
    report.pressure_iterations += stats.iterations;
    for (const std::size_t c : m_enclosed) m_pc[c] = 0.0;  // outside the system: any value solves their row
    correct();
  }
  report.residual = massImbalance(dt) / m_ref;  // after the last correction
  report.converged = report.converged && report.residual <= m_params.solver.tolerance;
  m_assembly_current = m_assembly_current && report.converged;
  if (!report.converged) refreshDerived();  // converged: |S| and μ_eff are already those of the final field
  checkFinite();
  if (m_porosity_set) {  // otherwise ε_old already equals ε (copied at the end of an earlier step)
    std::copy(m_eps.begin(), m_eps.end(), m_eps_old.begin());
    m_face_porosity_stale = true;
    m_porosity_set = false;
  }
  m_time += dt;
  ++m_step;
  report.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  report.pressure_time_share = report.wall_time > 0.0 ? pressure_seconds / report.wall_time : 0.0;
  return report;
}

// ---------------------------------------------------------------------------------------
// Output and state.

void GasSolver::cellVelocityX(std::span<double> out) const {
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) out[ic(i, j)] = 0.5 * (m_u[iu(i, j)] + m_u[iu(i + 1, j)]);
}

void GasSolver::cellVelocityY(std::span<double> out) const {
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) out[ic(i, j)] = 0.5 * (m_v[iv(i, j)] + m_v[iv(i, j + 1)]);
}

double GasSolver::strainRateAt(double x, double y) const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  double s = x / m_grid.dx - 0.5, t = y / m_grid.dy - 0.5;
  if (!m_periodic_x) s = std::clamp(s, 0.0, nx - 1.0);
  if (!m_periodic_y) t = std::clamp(t, 0.0, ny - 1.0);
  const double fs = std::floor(s), ft = std::floor(t), ws = s - fs, wt = t - ft;
  const auto col = [&](int i) { return m_periodic_x ? ((i % nx) + nx) % nx : std::min(i, nx - 1); };
  const auto row = [&](int j) { return m_periodic_y ? ((j % ny) + ny) % ny : std::min(j, ny - 1); };
  const int i0 = col(static_cast<int>(fs)), i1 = col(static_cast<int>(fs) + 1);
  const int j0 = row(static_cast<int>(ft)), j1 = row(static_cast<int>(ft) + 1);
  const auto at = [&](int i, int j) { return m_strain[ic(i, j)]; };
  return (1 - wt) * ((1 - ws) * at(i0, j0) + ws * at(i1, j0)) + wt * ((1 - ws) * at(i0, j1) + ws * at(i1, j1));
}

Eigen::Vector2d GasSolver::totalMomentum() const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double k = m_params.density * m_vol;
  Eigen::Vector2d m(0.0, 0.0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < (m_periodic_x ? nx : nx + 1); ++i) {
      const double w = !m_periodic_x && (i == 0 || i == nx) ? 0.5 : 1.0;
      m.x() += w * k * epsU(i, j) * m_u[iu(i, j)];
    }
  }
  for (int j = 0; j < (m_periodic_y ? ny : ny + 1); ++j) {
    for (int i = 0; i < nx; ++i) {
      const double w = !m_periodic_y && (j == 0 || j == ny) ? 0.5 : 1.0;
      m.y() += w * k * epsV(i, j) * m_v[iv(i, j)];
    }
  }
  return m;
}

double GasSolver::volumeOutflow(int i, int j) const {
  return epsU(i + 1, j) * m_u[iu(i + 1, j)] * m_ax - epsU(i, j) * m_u[iu(i, j)] * m_ax +
         epsV(i, j + 1) * m_v[iv(i, j + 1)] * m_ay - epsV(i, j) * m_v[iv(i, j)] * m_ay;
}

void GasSolver::setState(std::span<const double> u, std::span<const double> v, std::span<const double> p) {
  if (u.size() != m_u.size() || v.size() != m_v.size() || p.size() != m_p.size()) {
    throw std::invalid_argument("GasSolver::setState: sizes must be (nx+1)*ny, nx*(ny+1), nx*ny");
  }
  std::copy(u.begin(), u.end(), m_u.begin());
  std::copy(v.begin(), v.end(), m_v.begin());
  std::copy(p.begin(), p.end(), m_p.begin());
  m_assembly_current = false;
  applyBoundaryValues();
  computeFluxes();
  refreshDerived();
}

}  // namespace riser::gas
