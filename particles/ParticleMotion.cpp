#include "particles/ParticleMotion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <omp.h>

#include "core/Constants.hpp"
#include "particles/FastMath.hpp"

namespace riser::particles {

void DragExchange::resize(std::size_t cells) {
  for (auto* f : {&impulse_x, &impulse_y, &pressure_x, &pressure_y}) f->assign(cells, 0.0);
  time = 0.0;
}

void DragExchange::reset() {
  for (auto* f : {&impulse_x, &impulse_y, &pressure_x, &pressure_y}) std::fill(f->begin(), f->end(), 0.0);
  time = 0.0;
}

Eigen::Vector2d DragExchange::total() const {
  Eigen::Vector2d t{0.0, 0.0};
  for (std::size_t c = 0; c < impulse_x.size(); ++c) t += Eigen::Vector2d{impulse_x[c], impulse_y[c]};
  return t;
}

Eigen::Vector2d DragExchange::totalPressure() const {
  Eigen::Vector2d t{0.0, 0.0};
  for (std::size_t c = 0; c < pressure_x.size(); ++c) t += Eigen::Vector2d{pressure_x[c], pressure_y[c]};
  return t;
}

void DragExchange::gasCoupling(double cell_volume, std::span<double> beta, std::span<double> s_x,
                               std::span<double> s_y) const {
  const std::size_t cells = impulse_x.size();
  if (beta.size() != cells || s_x.size() != cells || s_y.size() != cells)
    throw std::invalid_argument("interphaseCoupling: one value per cell");
  const double inv = time > 0.0 ? 1.0 / (cell_volume * time) : 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    beta[c] = 0.0;
    s_x[c] = -impulse_x[c] * inv;  // Newton's third law, seed 000 Eq. (3)
    s_y[c] = -impulse_y[c] * inv;
  }
}

namespace {

/// phi1(z) and phi2(z) (see ParticleMotion.hpp), branch-free so the parcel loop vectorises.
/// phi1 = 1 - z phi2 exactly, so one series suffices: below z = 1/2 phi2's Taylor series to
/// z^13 (truncation < 1e-16 relative), and phi1 from it without cancellation (z phi2 < 1/4).
/// Above, the closed forms with one fastExp: there 1 - e^-z >= 0.39 and z - 1 + e^-z >= 0.1,
/// so the cancellation costs at most a factor 10 on e^-z's few-ulp error (< 1e-15 relative).
constexpr double PHI_SERIES_BELOW = 0.5;

inline void phiSeries(double z, double& f1, double& f2) {
  // Horner in -z of sum_k (-z)^k / (k + 2)!, k = 0..13.
  constexpr double INV_FACT[16] = {1.0,
                                   1.0,
                                   1.0 / 2.0,
                                   1.0 / 6.0,
                                   1.0 / 24.0,
                                   1.0 / 120.0,
                                   1.0 / 720.0,
                                   1.0 / 5040.0,
                                   1.0 / 40320.0,
                                   1.0 / 362880.0,
                                   1.0 / 3628800.0,
                                   1.0 / 39916800.0,
                                   1.0 / 479001600.0,
                                   1.0 / 6227020800.0,
                                   1.0 / 87178291200.0,
                                   1.0 / 1307674368000.0};
  const double mz = -z;
  double s2 = INV_FACT[15];
  for (int k = 12; k >= 0; --k) s2 = s2 * mz + INV_FACT[k + 2];
  f1 = 1.0 - z * s2;
  f2 = s2;
}

inline void phiClosed(double z, double& f1, double& f2) {
  const double zs = z < PHI_SERIES_BELOW ? PHI_SERIES_BELOW : z;  // kept away from 0
  const double one_minus_e = 1.0 - fastExp(-zs), inv = 1.0 / zs;
  f1 = one_minus_e * inv;
  f2 = (zs - one_minus_e) * inv * inv;
}

/// Which forms a cell's parcels need: all below the switch, all above, or both (selects).
enum class PhiForm { Series, Closed, Either };

template <PhiForm Form>
inline void phiFunctions(double z, double& f1, double& f2) {
  if constexpr (Form == PhiForm::Series) {
    phiSeries(z, f1, f2);
  } else if constexpr (Form == PhiForm::Closed) {
    phiClosed(z, f1, f2);
  } else {
    double s1, s2, c1, c2;
    phiSeries(z, s1, s2);
    phiClosed(z, c1, c2);
    const bool small = z < PHI_SERIES_BELOW;
    f1 = small ? s1 : c1;
    f2 = small ? s2 : c2;
  }
}

}  // namespace

// The hot loop's own evaluation, so that the tests of phi1/phi2 test what the step uses.
double phi1(double z) {
  double f1, f2;
  phiFunctions<PhiForm::Either>(z, f1, f2);
  return f1;
}
double phi2(double z) {
  double f1, f2;
  phiFunctions<PhiForm::Either>(z, f1, f2);
  return f2;
}

void ParticleMotion::CellScratch::fit(std::size_t n) {
  if (slip.size() >= n) return;  // grows to the most crowded cell, then never again
  for (auto* f :
       {&ug_x, &ug_y, &grad_x, &grad_y, &slip, &drag, &c_jx, &c_jy, &inv_m, &same_d, &same_rho, &same_weight})
    f->resize(n);
}

ParticleMotion::ParticleMotion(std::unique_ptr<DragLaw> drag, Eigen::Vector2d gravity, DepthMotion depth)
    : m_drag(std::move(drag)), m_no_drag(!m_drag->exertsForce()), m_gravity(gravity), m_depth(depth) {}

void ParticleMotion::advance(Parcels& parcels, const gas::GasFieldView& gas, double dt,
                             DragExchange& exchange, std::span<const double> extra_force) {
  if (!parcels.sorted()) throw std::logic_error("ParticleMotion::advance: parcels must be sorted by cell");
  m_sampler.bind(gas);
  if (m_no_drag && extra_force.empty() && m_sampler.uniformPressure()) {
    advanceBallistic(parcels, dt);
    exchange.time += dt;
    return;
  }
  if (m_scratch.size() < static_cast<std::size_t>(omp_get_max_threads()))
    m_scratch.resize(static_cast<std::size_t>(omp_get_max_threads()));
  const int nx = gas.grid->nx;
  // Reads gas (frozen) and each cell's parcels; writes those parcels and the cell's exchange.
  // Each thread takes its own cells (Parcels::cellRange), the same every stage.
#pragma omp parallel
  {
    const auto [first, last] = parcels.cellRange(omp_get_thread_num(), omp_get_num_threads());
    CellScratch& scratch = m_scratch[static_cast<std::size_t>(omp_get_thread_num())];
    for (std::size_t c = first; c < last; ++c) {
      const std::size_t begin = parcels.cellStart(c), n = parcels.cellCount(c);
      if (n == 0) continue;
      scratch.fit(n);
      const int i = static_cast<int>(c % static_cast<std::size_t>(nx)),
                j = static_cast<int>(c / static_cast<std::size_t>(nx));
      const CellTotals t = advanceCell(parcels, begin, n, m_sampler.stencil(i, j), m_sampler.porosity(c), dt,
                                       extra_force, scratch);
      exchange.impulse_x[c] += t.jx;
      exchange.impulse_y[c] += t.jy;
      exchange.pressure_x[c] += t.px;
      exchange.pressure_y[c] += t.py;
    }
  }
  exchange.time += dt;
}

RISER_SIMD_CLONES_WIDE void ParticleMotion::advanceBallistic(Parcels& parcels, double dt) const {
  double* x = parcels.x().data();
  double* y = parcels.y().data();
  double* u = parcels.u().data();
  double* v = parcels.v().data();
  const long n = static_cast<long>(parcels.size());
  const double g_x = m_gravity.x(), g_y = m_gravity.y(), half_dt2 = dt * dt * 0.5;
#pragma omp parallel for simd schedule(static)
  for (long k = 0; k < n; ++k) {
    const double u0 = u[k], v0 = v[k];
    x[k] += u0 * dt + g_x * half_dt2;
    y[k] += v0 * dt + g_y * half_dt2;
    u[k] = u0 + g_x * dt;
    v[k] = v0 + g_y * dt;
  }
  if (m_depth == DepthMotion::Pinned) return;
  double* z = parcels.z().data();
  const double* w = parcels.w().data();
#pragma omp parallel for simd schedule(static)
  for (long k = 0; k < n; ++k) z[k] += w[k] * dt;  // no force across the depth
}

RISER_SIMD_CLONES_WIDE ParticleMotion::CellTotals ParticleMotion::advanceCell(
    Parcels& parcels, std::size_t begin, std::size_t n, const GasCellStencil& gas, double porosity, double dt,
    std::span<const double> extra_force, CellScratch& scratch) const {
  double* x = parcels.x().data() + begin;
  double* y = parcels.y().data() + begin;
  double* z_pos = parcels.z().data() + begin;
  double* u = parcels.u().data() + begin;
  double* v = parcels.v().data() + begin;
  double* w = parcels.w().data() + begin;
  const double* d = parcels.diameter().data() + begin;
  const double* rho = parcels.density().data() + begin;
  const double* weight = parcels.weight().data() + begin;
  double* inv_mass = scratch.inv_m.data();  // 1 / m: one division per parcel, or per cell
  const auto inverse_mass = [](double dk, double rk) { return 1.0 / (rk * core::sphereVolume(dk)); };
  if (parcels.uniformProperties()) {  // the same values, from the thread's L1-resident copy
    // Read from parcel 0, which stays in cache: this cell's own entries are a cache miss
    // per array and cell (the arrays are not streamed through when monodisperse).
    const double d0 = parcels.diameter()[0], rho0 = parcels.density()[0];
    std::fill_n(scratch.same_d.data(), n, d0);
    std::fill_n(scratch.same_rho.data(), n, rho0);
    std::fill_n(scratch.same_weight.data(), n, parcels.weight()[0]);
    std::fill_n(inv_mass, n, inverse_mass(d0, rho0));
    d = scratch.same_d.data();
    rho = scratch.same_rho.data();
    weight = scratch.same_weight.data();
  } else {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) inv_mass[k] = inverse_mass(d[k], rho[k]);
  }
  const double* extra = extra_force.empty() ? nullptr : extra_force.data() + 2 * begin;
  const GasCellStencil st = gas;  // a local copy: its values stay in registers across the loop
  double* ug_x = scratch.ug_x.data();
  double* ug_y = scratch.ug_y.data();
  double* grad_x = scratch.grad_x.data();
  double* grad_y = scratch.grad_y.data();
  double* slip = scratch.slip.data();
  double* drag = scratch.drag.data();

  // 1. Gas at each parcel and the slip speed (reads x, y, u, v, w; writes scratch).
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    st.sample(x[k], y[k], ug_x[k], ug_y[k], grad_x[k], grad_y[k]);
    const double su = ug_x[k] - u[k], sv = ug_y[k] - v[k], sw = -w[k];
    slip[k] = std::sqrt(su * su + sv * sv + sw * sw);
  }
  // 2. D of every parcel, frozen over the step: one call for the cell.
  const double rho_g = m_sampler.density(), mu_g = m_sampler.viscosity();
  DragBatch batch;
  batch.gas_density = rho_g;
  batch.gas_viscosity = mu_g;
  batch.porosity = porosity;
  batch.log_porosity = std::log(porosity);
  batch.diameter = {d, n};
  batch.slip = {slip, n};
  m_drag->coefficients(batch, {drag, n});

  // 3. Exact exponential step (reads scratch; writes the parcels and each parcel's share
  // of the exchange, in place of the samples it no longer needs).
  const double g_x = m_gravity.x(), g_y = m_gravity.y();
  double* c_jx = scratch.c_jx.data();
  double* c_jy = scratch.c_jy.data();
  // One loop per case of F_v and of the phi forms the cell needs, so that none has a branch
  // (vectorisable) and a cell whose parcels all relax slowly (or all fast) pays one form.
  const auto update = [&](auto has_extra, auto form, auto moves_z) __attribute__((always_inline)) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const double vol = core::sphereVolume(d[k]), m = rho[k] * vol, inv_m = inv_mass[k];
      const double su = ug_x[k] - u[k], sv = ug_y[k] - v[k], sw = -w[k];
      const double kk = drag[k] * inv_m, z = kk * dt;
      // Frozen non-drag acceleration: gravity, pressure gradient (seed 000 Eq. 6), F_v.
      double ax = g_x - vol * grad_x[k] * inv_m, ay = g_y - vol * grad_y[k] * inv_m;
      if constexpr (decltype(has_extra)::value) {
        ax += extra[2 * k] * inv_m;
        ay += extra[2 * k + 1] * inv_m;
      }
      double f1, f2;
      phiFunctions<decltype(form)::value>(z, f1, f2);
      const double p1 = dt * f1, p2 = dt * dt * f2;
      const double rx = kk * su + ax, ry = kk * sv + ay, rw = kk * sw;
      const double u0 = u[k], v0 = v[k];
      const double u1 = u0 + rx * p1, v1 = v0 + ry * p1;
      x[k] += u0 * dt + rx * p2;
      y[k] += v0 * dt + ry * p2;
      if constexpr (decltype(moves_z)::value) z_pos[k] += w[k] * dt + rw * p2;
      u[k] = u1;
      v[k] = v1;
      w[k] += rw * p1;
      // Drag impulse over the step = m dv - m a dt (exact for the frozen model).
      const double wm = weight[k] * m;
      c_jx[k] = wm * ((u1 - u0) - ax * dt);
      c_jy[k] = wm * ((v1 - v0) - ay * dt);
      grad_x[k] = -weight[k] * vol * grad_x[k] * dt;  // now the pressure impulse
      grad_y[k] = -weight[k] * vol * grad_y[k] * dt;
    }
  };
  double z_min = 1e300, z_max = 0.0;  // min and max are exact in any order: may vectorise
#pragma omp simd reduction(min : z_min) reduction(max : z_max)
  for (std::size_t k = 0; k < n; ++k) {
    const double z = drag[k] * inv_mass[k] * dt;  // as in update
    z_min = z < z_min ? z : z_min;
    z_max = z > z_max ? z : z_max;
  }
  using Series = std::integral_constant<PhiForm, PhiForm::Series>;
  using Closed = std::integral_constant<PhiForm, PhiForm::Closed>;
  using Either = std::integral_constant<PhiForm, PhiForm::Either>;
  const auto by_form = [&](auto has_extra, auto moves_z) __attribute__((always_inline)) {
    if (z_max < PHI_SERIES_BELOW)
      update(has_extra, Series{}, moves_z);
    else if (z_min >= PHI_SERIES_BELOW)
      update(has_extra, Closed{}, moves_z);
    else
      update(has_extra, Either{}, moves_z);
  };
  const auto run = [&](auto has_extra) __attribute__((always_inline)) {
    if (m_depth == DepthMotion::Free)
      by_form(has_extra, std::true_type{});
    else
      by_form(has_extra, std::false_type{});
  };
  if (extra != nullptr)
    run(std::true_type{});
  else
    run(std::false_type{});
  // 4. The cell's sums in parcel order (serial: a vectorised reduction would sum in an
  // order that depends on alignment, and so possibly on which thread ran the cell).
  double jx = 0.0, jy = 0.0, px = 0.0, py = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    jx += c_jx[k];
    jy += c_jy[k];
    px += grad_x[k];
    py += grad_y[k];
  }
  return {jx, jy, px, py};
}

}  // namespace riser::particles
