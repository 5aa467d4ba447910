// The momentum equations of the gas solver (seed 000 Eqs. 2 and 4 on the staggered grid):
// assembly with deferred-correction convection, stencils, residuals and Gauss-Seidel sweeps.
// Split from GasSolver.cpp, which holds the step loop, boundaries and diagnostics.
#include <algorithm>
#include <cmath>

#include "gas/GasSolver.hpp"
#include "gas/GasSolverDetail.hpp"

namespace riser::gas {
namespace {

using core::BoundaryKind;
using detail::Tangential;
using detail::tangential;

/// Deferred-correction increment φ_face − φ_upwind for upwind-side difference a = φ_U − φ_UU
/// and downwind difference b = φ_D − φ_U (written without r = a/b so that b = 0 is harmless).
template <Convection scheme>
inline double limitedIncrement(double a, double b) {
  switch (scheme) {
    case Convection::Upwind: return 0.0;
    case Convection::Central: return 0.5 * b;
    case Convection::VanLeer:  // ½ ψ(r) b with ψ = (r + |r|)/(1 + |r|) (van Leer 1974)
      return a * b > 0.0 ? a * b / (a + b) : 0.0;
    case Convection::Minmod:
      return a * b > 0.0 ? 0.5 * (a > 0.0 ? std::min(a, b) : std::max(a, b)) : 0.0;
  }
  return 0.0;
}

/// Deferred part F (φ_face − φ_U) of the flux F (signed along +axis) through the face between
/// m1 and p1 on a line of values m2, m1 | p1, p2.
template <Convection scheme>
inline double deferredFlux(double f, double m2, double m1, double p1, double p2) {
  if constexpr (scheme == Convection::Upwind) return 0.0;
  if (f >= 0.0) return f * limitedIncrement<scheme>(m1 - m2, p1 - m1);
  return f * limitedIncrement<scheme>(p1 - p2, m1 - p1);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Momentum equations. Each unknown face gets aP φ = Σ a_nb φ_nb + b with the conservative
// finite-volume form on its staggered control volume: implicit Euler, upwind convection
// (hybrid: implicit upwind + deferred correction to the configured scheme), central
// diffusion of ε μ ∇φ, the rest of ∇·(ε τ) (seed 000 Eq. 4) explicit, −ε ∇p, ε ρ g, ε b and
// the interphase force s − β u (β implicit).

void GasSolver::assembleU(double dt) {
  switch (m_params.solver.convection) {
    case Convection::Upwind: return assembleUWith<Convection::Upwind>(dt);
    case Convection::Central: return assembleUWith<Convection::Central>(dt);
    case Convection::VanLeer: return assembleUWith<Convection::VanLeer>(dt);
    case Convection::Minmod: return assembleUWith<Convection::Minmod>(dt);
  }
}

void GasSolver::assembleV(double dt) {
  switch (m_params.solver.convection) {
    case Convection::Upwind: return assembleVWith<Convection::Upwind>(dt);
    case Convection::Central: return assembleVWith<Convection::Central>(dt);
    case Convection::VanLeer: return assembleVWith<Convection::VanLeer>(dt);
    case Convection::Minmod: return assembleVWith<Convection::Minmod>(dt);
  }
}

// The assembly loops read only local copies of pointers and flags (so the compiler need
// not reload them after every store) and write the six coefficient arrays of one component.
template <Convection scheme>
void GasSolver::assembleUWith(double dt) {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double rho = m_params.density, vol = m_vol, ax = m_ax, ay = m_ay;
  const double kx = ax / m_grid.dx, ky = ay / m_grid.dy, kt = rho * vol / dt, body = m_params.body_force_x * vol;
  const bool px = m_periodic_x, py = m_periodic_y;
  const Tangential top = tangential(m_bc.top), bottom = tangential(m_bc.bottom);
  const std::size_t su = static_cast<std::size_t>(nx) + 1, sc = su, sp = m_upad_stride;
  const double *gx = m_gx.data(), *gy = m_gy.data(), *em = m_em.data(), *cem = m_corner_em.data();
  const double *eu = m_eps_u.data(), *eu_old = m_eps_u_old.data(), *u_old = m_u_old.data(), *pr = m_p.data();
  const double *beta = m_beta.data(), *sx = m_sx.data(), *tx = m_tx.data(), *qx = m_qx.data();
  const double* up = m_upad.data() + GHOSTS + sp * GHOSTS;  // up[i + sp*j] = u(i, j), ghosts included
  double *cap = m_cu.ap.data(), *cae = m_cu.ae.data(), *caw = m_cu.aw.data(), *can = m_cu.an.data();
  double *cas = m_cu.as.data(), *cb = m_cu.b.data();
  const auto col = [nx, px](int i) { return px ? (i < 0 ? i + nx : (i >= nx ? i - nx : i)) : i; };
  // Each interior face's deferred flux is computed once: the east face of one CV is carried
  // to the next CV as its west face, and the north faces of a row to the next row (m_dc_row).
  double* dc_row = m_dc_row.data();
  for (int j = 0; j < ny; ++j) {
    const std::size_t rc = static_cast<std::size_t>(nx) * j;
    const bool north_inside = py || j < ny - 1, south_inside = py || j > 0;
    double west_dc = 0.0;
    bool have_west = false;
    for (int i = m_iu_lo; i < m_iu_hi; ++i) {
      const std::size_t P = i + su * j;
      const std::size_t cl = rc + col(i - 1), cr = rc + col(i);
      const std::size_t clv = col(i - 1), crv = col(i);
      const double* u = up + i + sp * j;  // u[0] = u(i, j); u[±1] east/west, u[±sp] north/south
      const double fe = 0.5 * (gx[P] + gx[px && i == nx - 1 ? su * j : P + 1]);
      const double fw = 0.5 * (gx[px && i == 0 ? nx - 1 + su * j : P - 1] + gx[P]);
      const double fn = 0.5 * (gy[clv + nx * (j + 1)] + gy[crv + nx * (j + 1)]);
      const double fs = 0.5 * (gy[clv + nx * j] + gy[crv + nx * j]);
      const double de = em[cr] * kx, dw = em[cl] * kx;
      const double dn = cem[i + sc * (j + 1)] * ky, ds = cem[i + sc * j] * ky;
      const double e = eu[P];
      const double beta_f = 0.5 * (beta[cl] + beta[cr]);
      double ap = kt * e + beta_f * vol + std::max(fe, 0.0) + de + std::max(-fw, 0.0) + dw;
      double bb = kt * eu_old[P] * u_old[P] + 0.5 * (sx[cl] + sx[cr]) * vol - e * ax * (pr[cr] - pr[cl]) + e * body;
      const double east_dc = deferredFlux<scheme>(fe, u[-1], u[0], u[1], u[2]);
      bb += (have_west ? west_dc : deferredFlux<scheme>(fw, u[-2], u[-1], u[0], u[1])) - east_dc;
      west_dc = east_dc;
      have_west = true;
      // south face first: it reads the north face stored by the previous row
      const double south_dc = !south_inside ? 0.0
                              : j > 0     ? dc_row[i]
                                          : deferredFlux<scheme>(fs, u[-2 * static_cast<std::ptrdiff_t>(sp)],
                                                                 u[-static_cast<std::ptrdiff_t>(sp)], u[0], u[sp]);
      double an = 0.0, as = 0.0;
      if (north_inside) {
        an = std::max(-fn, 0.0) + dn;
        ap += std::max(fn, 0.0) + dn;
        dc_row[i] = deferredFlux<scheme>(fn, u[-static_cast<std::ptrdiff_t>(sp)], u[0], u[sp], u[2 * sp]);
        bb -= dc_row[i];
      } else {  // top side: tangential condition on the face half a cell away
        if (top.dirichlet) { ap += 2.0 * dn; bb += 2.0 * dn * top.value; }
        if (fn > 0.0) ap += fn;
        else bb -= fn * top.value;
      }
      if (south_inside) {
        as = std::max(fs, 0.0) + ds;
        ap += std::max(-fs, 0.0) + ds;
        bb += south_dc;
      } else {  // bottom side
        if (bottom.dirichlet) { ap += 2.0 * ds; bb += 2.0 * ds * bottom.value; }
        if (fs < 0.0) ap -= fs;
        else bb += fs * bottom.value;
      }
      // explicit remainder of ∇·(ε τ): ∂x(εμ(∂u/∂x − ⅔∇·u)) + ∂y(εμ ∂v/∂x)
      bb += ax * (tx[cr] - tx[cl]) + ay * (qx[i + sc * (j + 1)] - qx[i + sc * j]);
      cap[P] = 1.0 / ap;  // stored inverted: the sweeps multiply
      cae[P] = std::max(-fe, 0.0) + de;
      caw[P] = std::max(fw, 0.0) + dw;
      can[P] = an;
      cas[P] = as;
      cb[P] = bb;
    }
  }
}

template <Convection scheme>
void GasSolver::assembleVWith(double dt) {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const double rho = m_params.density, vol = m_vol, ax = m_ax, ay = m_ay;
  const double kx = ax / m_grid.dx, ky = ay / m_grid.dy, kt = rho * vol / dt;
  const double body = (m_params.body_force_y - rho * m_params.gravity) * vol, p_out = m_bc.top.pressure;
  const bool px = m_periodic_x, py = m_periodic_y;
  const Tangential left = tangential(m_bc.left), right = tangential(m_bc.right);
  const std::size_t su = static_cast<std::size_t>(nx) + 1, sv = static_cast<std::size_t>(nx), sc = su;
  const std::ptrdiff_t sp = static_cast<std::ptrdiff_t>(m_vpad_stride);
  const double *gx = m_gx.data(), *gy = m_gy.data(), *em = m_em.data(), *cem = m_corner_em.data();
  const double *ev = m_eps_v.data(), *ev_old = m_eps_v_old.data(), *v_old = m_v_old.data(), *pr = m_p.data();
  const double *beta = m_beta.data(), *sy = m_sy.data(), *ty = m_ty.data(), *qy = m_qy.data();
  const double* vp = m_vpad.data() + GHOSTS + sp * GHOSTS;
  double *cap = m_cv.ap.data(), *cae = m_cv.ae.data(), *caw = m_cv.aw.data(), *can = m_cv.an.data();
  double *cas = m_cv.as.data(), *cb = m_cv.b.data();
  double* dc_row = m_dc_row.data();  // north deferred fluxes of the previous row (see assembleUWith)
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    const bool outlet_face = j == ny;
    double west_dc = 0.0;
    bool have_west = false;
    const int rb = py ? (j == 0 ? ny - 1 : j - 1) : j - 1, ra = outlet_face ? ny - 1 : (py && j == ny ? 0 : j);
    const int jn = py && j == ny - 1 ? 0 : j + 1, js = py && j == 0 ? ny - 1 : j - 1;  // neighbouring v rows
    for (int i = 0; i < nx; ++i) {
      const std::size_t P = i + sv * j;
      const std::size_t cb_ = i + sv * rb, ca = i + sv * ra;
      const double* v = vp + i + sp * j;
      const double fn = outlet_face ? gy[P] : 0.5 * (gy[P] + gy[i + sv * jn]);
      const double fs = 0.5 * (gy[i + sv * js] + gy[P]);
      const double fe = 0.5 * (gx[i + 1 + su * rb] + gx[i + 1 + su * ra]);
      const double fw = 0.5 * (gx[i + su * rb] + gx[i + su * ra]);
      const double dn = outlet_face ? 0.0 : em[ca] * ky, ds = em[cb_] * ky;
      const double de = cem[i + 1 + sc * j] * kx, dw = cem[i + sc * j] * kx;
      const double e = ev[P];
      const double beta_f = 0.5 * (beta[cb_] + beta[ca]);
      // outlet: ghost pressure 2 p_out − p_P puts p_out on the face (half a cell away)
      const double dp = outlet_face ? 2.0 * (p_out - pr[cb_]) : pr[ca] - pr[cb_];
      double ap = kt * e + beta_f * vol + std::max(-fs, 0.0) + ds;
      double bb = kt * ev_old[P] * v_old[P] + 0.5 * (sy[cb_] + sy[ca]) * vol - e * ay * dp + e * body;
      const double as = std::max(fs, 0.0) + ds;
      bb += j > m_jv_lo ? dc_row[i] : deferredFlux<scheme>(fs, v[-2 * sp], v[-sp], v[0], v[sp]);
      double an = 0.0;
      if (!outlet_face) {
        an = std::max(-fn, 0.0) + dn;
        ap += std::max(fn, 0.0) + dn;
        dc_row[i] = deferredFlux<scheme>(fn, v[-sp], v[0], v[sp], v[2 * sp]);
        bb -= dc_row[i];
        // explicit remainder of ∇·(ε τ): ∂y(εμ(∂v/∂y − ⅔∇·u)) + ∂x(εμ ∂u/∂y)
        bb += ay * (ty[ca] - ty[cb_]) + ax * (qy[i + 1 + sc * j] - qy[i + sc * j]);
      } else if (fn > 0.0) {
        ap += fn;  // zero-gradient outflow
      } else {
        bb -= fn * v[0];  // backflow carries the current face value (explicit)
      }
      double ae = 0.0, aw = 0.0, east_dc = 0.0;
      if (px || i < nx - 1) {
        ae = std::max(-fe, 0.0) + de;
        ap += std::max(fe, 0.0) + de;
        east_dc = deferredFlux<scheme>(fe, v[-1], v[0], v[1], v[2]);
        bb -= east_dc;
      } else {
        if (right.dirichlet) { ap += 2.0 * de; bb += 2.0 * de * right.value; }
        if (fe > 0.0) ap += fe;
        else bb -= fe * right.value;
      }
      if (px || i > 0) {
        aw = std::max(fw, 0.0) + dw;
        ap += std::max(-fw, 0.0) + dw;
        bb += have_west ? west_dc : deferredFlux<scheme>(fw, v[-2], v[-1], v[0], v[1]);
      } else {
        if (left.dirichlet) { ap += 2.0 * dw; bb += 2.0 * dw * left.value; }
        if (fw < 0.0) ap -= fw;
        else bb += fw * left.value;
      }
      have_west = px || i < nx - 1;  // this CV's east face is the next one's west face
      west_dc = east_dc;
      cap[P] = 1.0 / ap;  // stored inverted: the sweeps multiply
      cae[P] = ae;
      caw[P] = aw;
      can[P] = an;
      cas[P] = as;
      cb[P] = bb;
    }
  }
}

GasSolver::Stencil GasSolver::uStencil(int i, int j) const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const std::size_t P = iu(i, j);
  return {P, iu(m_periodic_x && i == nx - 1 ? 0 : i + 1, j), iu(m_periodic_x && i == 0 ? nx - 1 : i - 1, j),
          j < ny - 1 ? iu(i, j + 1) : (m_periodic_y ? iu(i, 0) : P), j > 0 ? iu(i, j - 1) : (m_periodic_y ? iu(i, ny - 1) : P)};
}

GasSolver::Stencil GasSolver::vStencil(int i, int j) const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const std::size_t P = iv(i, j);
  return {P, i < nx - 1 ? iv(i + 1, j) : (m_periodic_x ? iv(0, j) : P), i > 0 ? iv(i - 1, j) : (m_periodic_x ? iv(nx - 1, j) : P),
          j < ny ? iv(i, m_periodic_y && j == ny - 1 ? 0 : j + 1) : P,
          j > 0 ? iv(i, j - 1) : iv(i, ny - 1)};  // j = 0 is unknown only when periodic
}

namespace {
/// (aP φ_P − Σ a_nb φ_nb − b) / aP at one face (the momentum residual as a velocity, m/s).
inline double residualAt(const std::vector<double>& phi, const std::vector<double>& inv_ap, const std::vector<double>& ae,
                         const std::vector<double>& aw, const std::vector<double>& an, const std::vector<double>& as,
                         const std::vector<double>& b, std::size_t P, std::size_t E, std::size_t W, std::size_t N,
                         std::size_t S) {
  return phi[P] - (ae[P] * phi[E] + aw[P] * phi[W] + an[P] * phi[N] + as[P] * phi[S] + b[P]) * inv_ap[P];
}
}  // namespace

// max |residual / aP| over the unknown u faces, m/s: how far the current field is from
// satisfying the freshly assembled momentum equations.
double GasSolver::momentumResidualU() const {
  double worst = 0.0;
  for (int j = 0; j < m_grid.ny; ++j) {
    for (int i = m_iu_lo; i < m_iu_hi; ++i) {
      const Stencil s = uStencil(i, j);
      const double r = residualAt(m_u, m_cu.ap, m_cu.ae, m_cu.aw, m_cu.an, m_cu.as, m_cu.b, s.P, s.E, s.W, s.N, s.S);
      worst = std::max(worst, std::abs(r));
    }
  }
  return worst;
}

double GasSolver::momentumResidualV() const {
  double worst = 0.0;
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    for (int i = 0; i < m_grid.nx; ++i) {
      const Stencil s = vStencil(i, j);
      const double r = residualAt(m_v, m_cv.ap, m_cv.ae, m_cv.aw, m_cv.an, m_cv.as, m_cv.b, s.P, s.E, s.W, s.N, s.S);
      worst = std::max(worst, std::abs(r));
    }
  }
  return worst;
}

// Symmetric Gauss–Seidel on the u equations (reads/writes m_u at unknown faces only).
void GasSolver::sweepU() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const auto relax = [&](int i, int j) {
    const Stencil s = uStencil(i, j);
    m_u[s.P] = (m_cu.ae[s.P] * m_u[s.E] + m_cu.aw[s.P] * m_u[s.W] + m_cu.an[s.P] * m_u[s.N] +
                m_cu.as[s.P] * m_u[s.S] + m_cu.b[s.P]) * m_cu.ap[s.P];
  };
  for (int sweep = 0; sweep < m_params.solver.momentum_sweeps; ++sweep) {
    for (int j = 0; j < ny; ++j)
      for (int i = m_iu_lo; i < m_iu_hi; ++i) relax(i, j);
    for (int j = ny - 1; j >= 0; --j)
      for (int i = m_iu_hi - 1; i >= m_iu_lo; --i) relax(i, j);
  }
  if (m_periodic_x)
    for (int j = 0; j < ny; ++j) m_u[iu(nx, j)] = m_u[iu(0, j)];
}

void GasSolver::sweepV() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const auto relax = [&](int i, int j) {
    const Stencil s = vStencil(i, j);
    m_v[s.P] = (m_cv.ae[s.P] * m_v[s.E] + m_cv.aw[s.P] * m_v[s.W] + m_cv.an[s.P] * m_v[s.N] +
                m_cv.as[s.P] * m_v[s.S] + m_cv.b[s.P]) * m_cv.ap[s.P];
  };
  for (int sweep = 0; sweep < m_params.solver.momentum_sweeps; ++sweep) {
    for (int j = m_jv_lo; j < m_jv_hi; ++j)
      for (int i = 0; i < nx; ++i) relax(i, j);
    for (int j = m_jv_hi - 1; j >= m_jv_lo; --j)
      for (int i = nx - 1; i >= 0; --i) relax(i, j);
  }
  if (m_periodic_y)
    for (int i = 0; i < nx; ++i) m_v[iv(i, ny)] = m_v[iv(i, 0)];
}

}  // namespace riser::gas
