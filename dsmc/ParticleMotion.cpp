#include "dsmc/ParticleMotion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Constants.hpp"

namespace riser::dsmc {

void DragExchange::resize(std::size_t cells) {
  for (auto* f : {&impulse_x, &impulse_y, &coefficient, &coefficient_u, &coefficient_v, &pressure_x, &pressure_y})
    f->assign(cells, 0.0);
  time = 0.0;
}

void DragExchange::reset() {
  for (auto* f : {&impulse_x, &impulse_y, &coefficient, &coefficient_u, &coefficient_v, &pressure_x, &pressure_y})
    std::fill(f->begin(), f->end(), 0.0);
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

// Series below z = 1e-3 avoid the cancellation in 1 - e^-z (relative error < 1e-12).
double phi1(double z) { return z < 1e-3 ? 1.0 - z / 2.0 + z * z / 6.0 - z * z * z / 24.0 : -std::expm1(-z) / z; }
double phi2(double z) {
  return z < 1e-3 ? 0.5 - z / 6.0 + z * z / 24.0 - z * z * z / 120.0 : (z + std::expm1(-z)) / (z * z);
}

namespace {
/// phi1 and phi2 from one expm1 (the hot loop's only transcendental besides the drag law).
inline void phiFunctions(double z, double& f1, double& f2) {
  if (z < 1e-3) {
    f1 = 1.0 - z / 2.0 + z * z / 6.0 - z * z * z / 24.0;
    f2 = 0.5 - z / 6.0 + z * z / 24.0 - z * z * z / 120.0;
    return;
  }
  const double em = std::expm1(-z), inv = 1.0 / z;
  f1 = -em * inv;
  f2 = (z + em) * inv * inv;
}
}  // namespace

ParticleMotion::ParticleMotion(std::unique_ptr<DragLaw> drag, Eigen::Vector2d gravity)
    : m_drag(std::move(drag)), m_gravity(gravity) {}

void ParticleMotion::advance(Parcels& parcels, const gas::GasFieldView& gas, double dt, DragExchange& exchange,
                             std::span<const double> extra_force) {
  if (!parcels.sorted()) throw std::logic_error("ParticleMotion::advance: parcels must be sorted by cell");
  m_sampler.bind(gas);
  const GasSampler& sampler = m_sampler;
  const std::size_t n_cells = gas.grid->cells();
  double* x = parcels.x().data();
  double* y = parcels.y().data();
  double* u = parcels.u().data();
  double* v = parcels.v().data();
  double* w = parcels.w().data();
  const double* d = parcels.diameter().data();
  const double* rho = parcels.density().data();
  const double* weight = parcels.weight().data();
  const bool has_extra = !extra_force.empty();
  // Reads gas (frozen) and each cell's parcels; writes those parcels and the cell's exchange.
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t c = 0; c < n_cells; ++c) {
    const std::size_t begin = parcels.cellStart(c), end = begin + parcels.cellCount(c);
    DragInput in = makeDragInput(sampler.density(), sampler.viscosity(), 0.0, sampler.porosity(c), 0.0);
    double jx = 0.0, jy = 0.0, dsum = 0.0, du = 0.0, dv = 0.0, px = 0.0, py = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Vector2d ug = sampler.velocityAt(x[k], y[k]);
      const Eigen::Vector2d grad_p = sampler.pressureGradientAt(x[k], y[k]);
      const double vol = core::PI * d[k] * d[k] * d[k] / 6.0, m = rho[k] * vol;
      const double su = ug.x() - u[k], sv = ug.y() - v[k], sw = -w[k];
      in.diameter = d[k];
      in.slip = std::sqrt(su * su + sv * sv + sw * sw);
      const double drag = m_drag->coefficient(in);  // D frozen over the step
      const double kk = drag / m, z = kk * dt;
      // Frozen non-drag acceleration: gravity, pressure gradient (seed 000 Eq. 6), F_v.
      double ax = m_gravity.x() - vol * grad_p.x() / m, ay = m_gravity.y() - vol * grad_p.y() / m;
      if (has_extra) {
        ax += extra_force[2 * k] / m;
        ay += extra_force[2 * k + 1] / m;
      }
      double f1, f2;
      phiFunctions(z, f1, f2);
      const double p1 = dt * f1, p2 = dt * dt * f2;
      const double rx = kk * su + ax, ry = kk * sv + ay, rw = kk * sw;
      const double u0 = u[k], v0 = v[k];
      x[k] += u0 * dt + rx * p2;
      y[k] += v0 * dt + ry * p2;
      u[k] += rx * p1;
      v[k] += ry * p1;
      w[k] += rw * p1;
      // Drag impulse over the step = m dv - m a dt (exact for the frozen model).
      const double wm = weight[k] * m;
      jx += wm * ((u[k] - u0) - ax * dt);
      jy += wm * ((v[k] - v0) - ay * dt);
      px -= weight[k] * vol * grad_p.x() * dt;
      py -= weight[k] * vol * grad_p.y() * dt;
      const double wd = weight[k] * drag * dt;
      dsum += wd;
      du += wd * u0;
      dv += wd * v0;
    }
    exchange.impulse_x[c] += jx;
    exchange.impulse_y[c] += jy;
    exchange.coefficient[c] += dsum;
    exchange.coefficient_u[c] += du;
    exchange.coefficient_v[c] += dv;
    exchange.pressure_x[c] += px;
    exchange.pressure_y[c] += py;
  }
  exchange.time += dt;
}

}  // namespace riser::dsmc
