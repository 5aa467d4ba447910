// The momentum equations of the gas solver (seed 000 Eqs. 2 and 4 on the staggered grid):
// assembly with deferred-correction convection, stencils, residuals and Gauss-Seidel sweeps.
// Split from GasSolver.cpp, which holds the step loop, boundaries and diagnostics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "core/Simd.hpp"
#include "gas/GasSolver.hpp"
#include "gas/GasSolverDetail.hpp"

namespace riser::gas {
namespace {

using core::BoundaryKind;
using detail::Tangential;
using detail::tangential;

/// Deferred-correction increment φ_face − φ_upwind for upwind-side difference a = φ_U − φ_UU
/// and downwind difference b = φ_D − φ_U (written without r = a/b so that b = 0 is harmless).
/// Written with min/max/copysign instead of comparisons: GCC (with the default trapping math)
/// does not turn FP comparisons into vector selects, and these forms vectorise. They equal
/// the textbook forms for all finite a, b (see the comment at each).
template <Convection scheme>
inline double limitedIncrement(double a, double b) {
  switch (scheme) {
    case Convection::Upwind: return 0.0;
    case Convection::Central: return 0.5 * b;
    case Convection::VanLeer:  // ½ ψ(r) b with ψ = (r + |r|)/(1 + |r|) (van Leer 1974): ab > 0 ? ab/(a+b) : 0;
      // when ab > 0, |a + b| ≥ DBL_MIN unless ab underflows to 0, so the guard never alters a quotient
      return std::copysign(std::max(a * b, 0.0) / std::max(std::abs(a + b), std::numeric_limits<double>::min()), a + b);
    case Convection::Minmod:  // ab > 0 ? ½ (a > 0 ? min(a, b) : max(a, b)) : 0
      return 0.5 * (std::max(0.0, std::min(a, b)) + std::min(0.0, std::max(a, b)));
  }
  return 0.0;
}

/// Deferred part F (φ_face − φ_U) of the flux F (signed along +axis) through the face between
/// m1 and p1 on a line of values m2, m1 | p1, p2. The upwind side is m1 when F ≥ 0: w = 1
/// then, else 0, and the blends below pick one operand exactly.
template <Convection scheme>
inline double deferredFlux(double f, double m2, double m1, double p1, double p2) {
  if constexpr (scheme == Convection::Upwind) return 0.0;
  const double sign = std::copysign(1.0, f), w = 0.5 + 0.5 * sign;
  const double a = w * (m1 - m2) + (1.0 - w) * (p1 - p2), b = sign * (p1 - m1);
  return f * limitedIncrement<scheme>(a, b);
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
    case Convection::Upwind: assembleUWith<Convection::Upwind>(dt); break;
    case Convection::Central: assembleUWith<Convection::Central>(dt); break;
    case Convection::VanLeer: assembleUWith<Convection::VanLeer>(dt); break;
    case Convection::Minmod: assembleUWith<Convection::Minmod>(dt); break;
  }
  immerseRowsU();
}

void GasSolver::assembleV(double dt) {
  switch (m_params.solver.convection) {
    case Convection::Upwind: assembleVWith<Convection::Upwind>(dt); break;
    case Convection::Central: assembleVWith<Convection::Central>(dt); break;
    case Convection::VanLeer: assembleVWith<Convection::VanLeer>(dt); break;
    case Convection::Minmod: assembleVWith<Convection::Minmod>(dt); break;
  }
  immerseRowsV();
}

// The assembly is split into face passes and a control-volume pass. A face pass fills one
// line of faces of the momentum control volumes (CVs) with their mass flux F (kg/s, along
// +axis), diffusion conductance D = ε μ A/h and deferred-correction flux (N), reading the
// padded velocities, so it has no boundary branches; each face is computed once and shared
// by the two CVs on either side. The CV pass combines the four faces of each CV; boundary
// sides are handled by separate instantiations of the CV body (compile-time flags), so the
// interior loop is branch-free. The coefficients stored do not depend on the previous step's
// velocity: that term enters b = b_rest + ρ ε_old V u_old/Δt alone (refreshTimeTerm()).
namespace {
/// One line of faces of momentum CVs (pointers into GasSolver::m_lines).
struct FaceLine {
  double *f, *d, *dc;
};

/// A face pass over n faces: face i carries the mass flux ½ (g0[i] + g1[i]), the conductance
/// k e[i] and the deferred flux of φ between phi[i − s] (minus side) and phi[i] (plus side),
/// φ read at i − 2s … i + s. Separate restrict-qualified arrays, so the loop vectorises.
template <Convection scheme>
RISER_SIMD_CLONES void facePass(int n, const double* __restrict g0, const double* __restrict g1, const double* __restrict e,
              double k, const double* __restrict phi, std::ptrdiff_t s, double* __restrict f,
              double* __restrict d, double* __restrict dc) {
  for (int i = 0; i < n; ++i) {
    const double fl = 0.5 * (g0[i] + g1[i]);
    f[i] = fl;
    d[i] = e[i] * k;
    dc[i] = deferredFlux<scheme>(fl, phi[i - 2 * s], phi[i - s], phi[i], phi[i + s]);
  }
}
}  // namespace

template <Convection scheme>
void GasSolver::assembleUWith(double dt) {
  const int nx = m_grid.nx, ny = m_grid.ny, lo = m_iu_lo, hi = m_iu_hi;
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
  double *cas = m_cu.as.data(), *cb = m_cu.b.data(), *crest = m_cu.rest.data();
  const std::size_t ln = m_line_stride;
  // x-faces of the u-CVs of row j sit at the cell centres: slot i + 1 holds cell i, slot 0 a
  // copy of cell nx - 1 (the west face of CV 0 when x is periodic).
  const FaceLine xl{m_lines.data(), m_lines.data() + ln, m_lines.data() + 2 * ln};
  FaceLine nl{m_lines.data() + 3 * ln, m_lines.data() + 4 * ln, m_lines.data() + 5 * ln};
  FaceLine sl{m_lines.data() + 6 * ln, m_lines.data() + 7 * ln, m_lines.data() + 8 * ln};
  const auto xFaces = [&](int j) {  // reads gx, em, u of row j; the face of cell i lies between u(i) and u(i + 1)
    const double *g = gx + su * j, *u = up + sp * j, *e = em + static_cast<std::size_t>(nx) * j;
    facePass<scheme>(nx, g, g + 1, e, kx, u + 1, 1, xl.f + 1, xl.d + 1, xl.dc + 1);
    xl.f[0] = xl.f[nx];
    xl.d[0] = xl.d[nx];
    xl.dc[0] = xl.dc[nx];
  };
  // y-faces of the u-CVs on corner row jc (the north side of CV row jc - 1), slot i = corner i.
  const auto yFaces = [&](int jc, const FaceLine& l) {  // reads gy, ε μ at corners, u of rows jc-2..jc+1
    const double *g = gy + static_cast<std::size_t>(nx) * jc, *ce = cem + sc * jc;
    const double* u = up + sp * static_cast<std::ptrdiff_t>(jc);  // u[i - sp] = u(i, jc - 1)
    const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(sp);
    const auto face = [&](int i, double f) __attribute__((always_inline)) {
      l.f[i] = f;
      l.d[i] = ce[i] * ky;
      l.dc[i] = deferredFlux<scheme>(f, u[i - 2 * s], u[i - s], u[i], u[i + s]);
    };
    if (px) face(0, 0.5 * (g[nx - 1] + g[0]));
    const int i0 = std::max(lo, 1);
    facePass<scheme>(hi - i0, g + i0 - 1, g + i0, ce + i0, ky, u + i0, s, l.f + i0, l.d + i0, l.dc + i0);
  };
  // One u-CV: P = face (i, j), cl/cr the cells west/east of it.
  const auto cv = [&](int i, int j, std::size_t cl, std::size_t cr, FaceLine xl, FaceLine nl, FaceLine sl,
                      auto north_inside, auto south_inside) __attribute__((always_inline)) {
    const std::size_t P = i + su * j;
    const double fe = xl.f[i + 1], fw = xl.f[i], de = xl.d[i + 1], dw = xl.d[i];
    const double fn = nl.f[i], dn = nl.d[i], fs = sl.f[i], ds = sl.d[i];
    const double e = eu[P];
    double ap = kt * e + 0.5 * (beta[cl] + beta[cr]) * vol + std::max(fe, 0.0) + de + std::max(-fw, 0.0) + dw;
    double rest = 0.5 * (sx[cl] + sx[cr]) * vol - e * ax * (pr[cr] - pr[cl]) + e * body + (xl.dc[i] - xl.dc[i + 1]);
    double an = 0.0, as = 0.0;
    if constexpr (decltype(north_inside)::value) {
      an = std::max(-fn, 0.0) + dn;
      ap += std::max(fn, 0.0) + dn;
      rest -= nl.dc[i];
    } else {  // top side: tangential condition on the face half a cell away
      if (top.dirichlet) { ap += 2.0 * dn; rest += 2.0 * dn * top.value; }
      ap += std::max(fn, 0.0);
      rest -= std::min(fn, 0.0) * top.value;
    }
    if constexpr (decltype(south_inside)::value) {
      as = std::max(fs, 0.0) + ds;
      ap += std::max(-fs, 0.0) + ds;
      rest += sl.dc[i];
    } else {  // bottom side
      if (bottom.dirichlet) { ap += 2.0 * ds; rest += 2.0 * ds * bottom.value; }
      ap += std::max(-fs, 0.0);
      rest += std::max(fs, 0.0) * bottom.value;
    }
    // explicit remainder of ∇·(ε τ): ∂x(εμ(∂u/∂x − ⅔∇·u)) + ∂y(εμ ∂v/∂x)
    rest += ax * (tx[cr] - tx[cl]) + ay * (qx[i + sc * (j + 1)] - qx[i + sc * j]);
    cap[P] = 1.0 / ap;  // stored inverted: the sweeps multiply
    cae[P] = std::max(-fe, 0.0) + de;
    caw[P] = std::max(fw, 0.0) + dw;
    can[P] = an;
    cas[P] = as;
    crest[P] = rest;
    cb[P] = kt * eu_old[P] * u_old[P] + rest;
  };
  const auto row = [&](int j, auto north_inside, auto south_inside) {
    const std::size_t rc = static_cast<std::size_t>(nx) * j;
    const FaceLine x = xl, n = nl, s = sl;  // by value: the CV loop keeps them in registers
    if (px) cv(0, j, rc + nx - 1, rc, x, n, s, north_inside, south_inside);
    // The CV loop writes only the coefficient arrays at P and reads none of them: no dependence
    // between iterations, which GCC cannot prove through the many pointers (so it is told).
#pragma GCC ivdep
    for (int i = std::max(lo, 1); i < hi; ++i) cv(i, j, rc + i - 1, rc + i, x, n, s, north_inside, south_inside);
  };
  yFaces(0, nl);  // becomes the south line of row 0
  for (int j = 0; j < ny; ++j) {
    std::swap(nl, sl);
    yFaces(j + 1, nl);
    xFaces(j);
    const bool north_inside = py || j < ny - 1, south_inside = py || j > 0;
    if (north_inside && south_inside) row(j, std::true_type{}, std::true_type{});
    else if (north_inside) row(j, std::true_type{}, std::false_type{});
    else if (south_inside) row(j, std::false_type{}, std::true_type{});
    else row(j, std::false_type{}, std::false_type{});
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
  const double* vp = m_vpad.data() + GHOSTS + sp * GHOSTS;  // vp[i + sp*j] = v(i, j), ghosts included
  double *cap = m_cv.ap.data(), *cae = m_cv.ae.data(), *caw = m_cv.aw.data(), *can = m_cv.an.data();
  double *cas = m_cv.as.data(), *cb = m_cv.b.data(), *crest = m_cv.rest.data();
  const std::size_t ln = m_line_stride;
  // x-faces of the v-CVs of row j sit at the corners (i, j), slot i; the CV i has corners i, i + 1.
  const FaceLine xl{m_lines.data(), m_lines.data() + ln, m_lines.data() + 2 * ln};
  FaceLine nl{m_lines.data() + 3 * ln, m_lines.data() + 4 * ln, m_lines.data() + 5 * ln};
  FaceLine sl{m_lines.data() + 6 * ln, m_lines.data() + 7 * ln, m_lines.data() + 8 * ln};
  const auto xFaces = [&](int j, int rb, int ra) {  // reads gx of the cell rows below/above, v of row j
    const double *gb = gx + su * rb, *ga = gx + su * ra, *ce = cem + sc * j, *v = vp + sp * j;
    facePass<scheme>(nx + 1, gb, ga, ce, kx, v, 1, xl.f, xl.d, xl.dc);  // corner i between v(i − 1) and v(i)
  };
  // y-faces of the v-CVs at the centres of cell row r (north of v row r, south of v row r + 1);
  // when y is periodic, row r = ny - 1 reads v row ny, the copy of row 0.
  const auto yFaces = [&](int r, const FaceLine& l) {  // reads gy of v rows r, r+1, ε μ of cell row r, v rows r-1..r+2
    const double *g0 = gy + sv * r, *g1 = g0 + sv, *e = em + sv * r, *v = vp + sp * (r + 1);
    facePass<scheme>(nx, g0, g1, e, ky, v, sp, l.f, l.d, l.dc);  // between v(i, r) and v(i, r + 1)
  };
  // One v-CV: P = face (i, j) between cell rows rb (below) and ra (above).
  const auto cv = [&](int i, int j, int rb, int ra, FaceLine xl, FaceLine nl, FaceLine sl, auto outlet_face,
                      auto east_inside, auto west_inside) __attribute__((always_inline)) {
    const std::size_t P = i + sv * j, cb_ = i + sv * rb, ca = i + sv * ra;
    const double fe = xl.f[i + 1], fw = xl.f[i], de = xl.d[i + 1], dw = xl.d[i];
    const double fs = sl.f[i], ds = sl.d[i];
    const double e = ev[P];
    // outlet: ghost pressure 2 p_out − p_P puts p_out on the face (half a cell away)
    double dp = 0.0;
    if constexpr (decltype(outlet_face)::value) dp = 2.0 * (p_out - pr[cb_]);
    else dp = pr[ca] - pr[cb_];
    double ap = kt * e + 0.5 * (beta[cb_] + beta[ca]) * vol + std::max(-fs, 0.0) + ds;
    double rest = 0.5 * (sy[cb_] + sy[ca]) * vol - e * ay * dp + e * body + sl.dc[i];
    double an = 0.0, ae = 0.0, aw = 0.0;
    if constexpr (!decltype(outlet_face)::value) {
      const double fn = nl.f[i], dn = nl.d[i];
      an = std::max(-fn, 0.0) + dn;
      ap += std::max(fn, 0.0) + dn;
      rest -= nl.dc[i];
      // explicit remainder of ∇·(ε τ): ∂y(εμ(∂v/∂y − ⅔∇·u)) + ∂x(εμ ∂u/∂y)
      rest += ay * (ty[ca] - ty[cb_]) + ax * (qy[i + 1 + sc * j] - qy[i + sc * j]);
    } else {
      const double fn = gy[P];
      ap += std::max(fn, 0.0);                             // zero-gradient outflow
      rest -= std::min(fn, 0.0) * vp[i + sp * j];          // backflow carries the current face value (explicit)
    }
    if constexpr (decltype(east_inside)::value) {
      ae = std::max(-fe, 0.0) + de;
      ap += std::max(fe, 0.0) + de;
      rest -= xl.dc[i + 1];
    } else {
      if (right.dirichlet) { ap += 2.0 * de; rest += 2.0 * de * right.value; }
      ap += std::max(fe, 0.0);
      rest -= std::min(fe, 0.0) * right.value;
    }
    if constexpr (decltype(west_inside)::value) {
      aw = std::max(fw, 0.0) + dw;
      ap += std::max(-fw, 0.0) + dw;
      rest += xl.dc[i];
    } else {
      if (left.dirichlet) { ap += 2.0 * dw; rest += 2.0 * dw * left.value; }
      ap += std::max(-fw, 0.0);
      rest += std::max(fw, 0.0) * left.value;
    }
    cap[P] = 1.0 / ap;  // stored inverted: the sweeps multiply
    cae[P] = ae;
    caw[P] = aw;
    can[P] = an;
    cas[P] = std::max(fs, 0.0) + ds;
    crest[P] = rest;
    cb[P] = kt * ev_old[P] * v_old[P] + rest;
  };
  const auto row = [&](int j, int rb, int ra, auto outlet_face) {
    constexpr std::true_type inside{};
    constexpr std::false_type side{};
    const FaceLine x = xl, n = nl, s = sl;  // by value: the CV loop keeps them in registers
    if (px) {
      for (int i = 0; i < nx; ++i) cv(i, j, rb, ra, x, n, s, outlet_face, inside, inside);
      return;
    }
    cv(0, j, rb, ra, x, n, s, outlet_face, inside, side);
#pragma GCC ivdep  // as in assembleUWith: iterations independent
    for (int i = 1; i < nx - 1; ++i) cv(i, j, rb, ra, x, n, s, outlet_face, inside, inside);
    cv(nx - 1, j, rb, ra, x, n, s, outlet_face, side, inside);
  };
  const auto below = [&](int j) { return py && j == 0 ? ny - 1 : j - 1; };  // cell row under v row j
  yFaces(below(m_jv_lo), nl);  // becomes the south line of the first row
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    const bool outlet_face = j == ny;
    const int rb = below(j), ra = outlet_face ? ny - 1 : j;
    std::swap(nl, sl);
    if (!outlet_face) yFaces(j, nl);
    xFaces(j, rb, ra);
    if (outlet_face) row(j, rb, ra, std::true_type{});
    else row(j, rb, ra, std::false_type{});
  }
}

// b = b_rest + ρ ε_old V u_old / Δt (the only term that changes between steps while the
// field, ε, β and s do not): reads the stored b_rest, writes b of both components.
void GasSolver::refreshTimeTerm(double dt) {
  const double kt = m_params.density * m_vol / dt;
  const auto refresh = [kt](std::size_t n, const double* e_old, const double* phi_old, const double* rest, double* b) {
#pragma GCC ivdep  // b is written only, and overlaps nothing read
    for (std::size_t P = 0; P < n; ++P) b[P] = kt * e_old[P] * phi_old[P] + rest[P];
  };
  refresh(m_u.size(), m_eps_u_old.data(), m_u_old.data(), m_cu.rest.data(), m_cu.b.data());
  refresh(m_v.size(), m_eps_v_old.data(), m_v_old.data(), m_cv.rest.data(), m_cv.b.data());
}

// ---------------------------------------------------------------------------------------
// Sweeps and residuals, a row of faces at a time: inside a row the neighbours are at ±1, so
// only the row's two end faces and the row's north/south offsets depend on the boundaries.

GasSolver::RowStencil GasSolver::uRow(int j) const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const std::ptrdiff_t su = nx + 1;
  RowStencil r;
  r.first = m_periodic_x ? su * j : 1 + su * j;
  r.n = m_periodic_x ? nx : nx - 1;  // non-periodic: faces 1..nx-1, the ends read the wall faces 0, nx
  r.west0 = m_periodic_x ? nx - 1 : -1;
  r.east_last = m_periodic_x ? -(nx - 1) : 1;
  r.north = j < ny - 1 ? su : (m_periodic_y ? -(ny - 1) * su : 0);  // 0: coefficient is zero, reads itself
  r.south = j > 0 ? -su : (m_periodic_y ? (ny - 1) * su : 0);
  return r;
}

GasSolver::RowStencil GasSolver::vRow(int j) const {
  const int nx = m_grid.nx, ny = m_grid.ny;
  const std::ptrdiff_t sv = nx;
  RowStencil r;
  r.first = sv * j;
  r.n = nx;
  r.west0 = m_periodic_x ? nx - 1 : 0;
  r.east_last = m_periodic_x ? -(nx - 1) : 0;
  r.north = j < ny ? (m_periodic_y && j == ny - 1 ? -(ny - 1) * sv : sv) : 0;  // j = ny: the outlet face
  r.south = j > 0 ? -sv : (ny - 1) * sv;  // j = 0 is unknown only when periodic
  return r;
}

namespace {
/// The equations of one velocity component (ap holds 1/aP).
struct Equations {
  const double *ap, *ae, *aw, *an, *as, *b;
};

// One Gauss–Seidel pass along a row (reads/writes phi on the row, reads its neighbours). The
// neighbour updated just before (W going forwards, E backwards) is added last, so each update
// waits on one multiply-add instead of the whole sum (a change of summation order only).
template <bool forward>
inline void relaxRow(double* phi, const Equations& q, std::ptrdiff_t first, int n, std::ptrdiff_t west0,
                     std::ptrdiff_t east_last, std::ptrdiff_t north, std::ptrdiff_t south) {
  const auto relax = [&](std::ptrdiff_t P, std::ptrdiff_t w, std::ptrdiff_t e) __attribute__((always_inline)) {
    const double others = q.an[P] * phi[P + north] + q.as[P] * phi[P + south] + q.b[P];
    if constexpr (forward) phi[P] = (q.ae[P] * phi[P + e] + others + q.aw[P] * phi[P + w]) * q.ap[P];
    else phi[P] = (q.aw[P] * phi[P + w] + others + q.ae[P] * phi[P + e]) * q.ap[P];
  };
  const std::ptrdiff_t last = first + n - 1;
  if (n == 1) return relax(first, west0, east_last);
  if constexpr (forward) {
    relax(first, west0, 1);
    for (std::ptrdiff_t P = first + 1; P < last; ++P) relax(P, -1, 1);
    relax(last, -1, east_last);
  } else {
    relax(last, -1, east_last);
    for (std::ptrdiff_t P = last - 1; P > first; --P) relax(P, -1, 1);
    relax(first, west0, 1);
  }
}

// max |φ_P − (Σ a_nb φ_nb + b)/aP| along a row, m/s.
inline double rowResidual(const double* phi, const Equations& q, std::ptrdiff_t first, int n, std::ptrdiff_t west0,
                          std::ptrdiff_t east_last, std::ptrdiff_t north, std::ptrdiff_t south) {
  const auto at = [&](std::ptrdiff_t P, std::ptrdiff_t w, std::ptrdiff_t e) __attribute__((always_inline)) {
    return std::abs(phi[P] - (q.ae[P] * phi[P + e] + q.aw[P] * phi[P + w] + q.an[P] * phi[P + north] +
                              q.as[P] * phi[P + south] + q.b[P]) * q.ap[P]);
  };
  const std::ptrdiff_t last = first + n - 1;
  if (n == 1) return at(first, west0, east_last);
  double worst = std::max(at(first, west0, 1), at(last, -1, east_last));
  for (std::ptrdiff_t P = first + 1; P < last; ++P) worst = std::max(worst, at(P, -1, 1));
  return worst;
}

Equations equations(const std::vector<double>& ap, const std::vector<double>& ae, const std::vector<double>& aw,
                    const std::vector<double>& an, const std::vector<double>& as, const std::vector<double>& b) {
  return {ap.data(), ae.data(), aw.data(), an.data(), as.data(), b.data()};
}
}  // namespace

// max |residual / aP| over the unknown u faces, m/s: how far the current field is from
// satisfying the freshly assembled momentum equations.
RISER_SIMD_CLONES double GasSolver::momentumResidualU() const {
  const Equations q = equations(m_cu.ap, m_cu.ae, m_cu.aw, m_cu.an, m_cu.as, m_cu.b);
  double worst = 0.0;
  for (int j = 0; j < m_grid.ny; ++j) {
    const RowStencil r = uRow(j);
    worst = std::max(worst, rowResidual(m_u.data(), q, r.first, r.n, r.west0, r.east_last, r.north, r.south));
  }
  return worst;
}

RISER_SIMD_CLONES double GasSolver::momentumResidualV() const {
  const Equations q = equations(m_cv.ap, m_cv.ae, m_cv.aw, m_cv.an, m_cv.as, m_cv.b);
  double worst = 0.0;
  for (int j = m_jv_lo; j < m_jv_hi; ++j) {
    const RowStencil r = vRow(j);
    worst = std::max(worst, rowResidual(m_v.data(), q, r.first, r.n, r.west0, r.east_last, r.north, r.south));
  }
  return worst;
}

// Symmetric Gauss–Seidel on the u equations (reads/writes m_u at unknown faces only).
void GasSolver::sweepU() {
  const Equations q = equations(m_cu.ap, m_cu.ae, m_cu.aw, m_cu.an, m_cu.as, m_cu.b);
  double* u = m_u.data();
  for (int sweep = 0; sweep < m_params.solver.momentum_sweeps; ++sweep) {
    for (int j = 0; j < m_grid.ny; ++j) {
      const RowStencil r = uRow(j);
      relaxRow<true>(u, q, r.first, r.n, r.west0, r.east_last, r.north, r.south);
    }
    for (int j = m_grid.ny - 1; j >= 0; --j) {
      const RowStencil r = uRow(j);
      relaxRow<false>(u, q, r.first, r.n, r.west0, r.east_last, r.north, r.south);
    }
  }
  if (m_periodic_x)
    for (int j = 0; j < m_grid.ny; ++j) m_u[iu(m_grid.nx, j)] = m_u[iu(0, j)];
}

void GasSolver::sweepV() {
  const Equations q = equations(m_cv.ap, m_cv.ae, m_cv.aw, m_cv.an, m_cv.as, m_cv.b);
  double* v = m_v.data();
  for (int sweep = 0; sweep < m_params.solver.momentum_sweeps; ++sweep) {
    for (int j = m_jv_lo; j < m_jv_hi; ++j) {
      const RowStencil r = vRow(j);
      relaxRow<true>(v, q, r.first, r.n, r.west0, r.east_last, r.north, r.south);
    }
    for (int j = m_jv_hi - 1; j >= m_jv_lo; --j) {
      const RowStencil r = vRow(j);
      relaxRow<false>(v, q, r.first, r.n, r.west0, r.east_last, r.north, r.south);
    }
  }
  if (m_periodic_y)
    for (int i = 0; i < m_grid.nx; ++i) m_v[iv(i, m_grid.ny)] = m_v[iv(i, 0)];
}

}  // namespace riser::gas
