#include "dem/DemPhase.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Hdf5.hpp"
#include "core/Constants.hpp"
#include "core/Random.hpp"
#include "particles/Porosity.hpp"

namespace riser::dem {
namespace {

using core::sphereVolume;

/// Attempts to find a free inlet position for one particle before it waits for the next gas step.
constexpr int INJECTION_ATTEMPTS = 20;

}  // namespace

DemPhase::DemPhase(DemPhaseSetup setup)
    : m_grid(setup.step.grid),
      m_sides(setup.step.sides),
      m_params(setup.particles),
      m_drag(std::move(setup.drag)),
      m_phase(std::move(setup.step)),
      m_binning{&m_grid, setup.subcells_x, setup.subcells_y},
      m_seed(setup.seed) {
  m_exchange.resize(m_grid.cells());
}

void DemPhase::advance(const gas::GasFieldView& gas, double dt_gas) {
  m_exchange.reset();
  gas::GasFieldView sampled = gas;  // as particles.gas_near_sides says the particles see it
  sampled.sample_side_conditions = m_params.gas_side_conditions;
  m_sampler.bind(sampled);
  // Whole DEM steps per gas step, each at most the DEM step (as DemStep::advance).
  const auto n = std::max(1L, static_cast<long>(std::ceil(dt_gas / m_phase.timeStep() * (1.0 - 1e-12))));
  const double h = dt_gas / static_cast<double>(n);
  for (long k = 0; k < n; ++k) {
    setDrag(h);
    m_phase.step(h);
  }
  inject(dt_gas);
  ++m_gas_step;
}

void DemPhase::setDrag(double dt) {
  const particles::Parcels& p = m_phase.parcels();
  const std::size_t n = p.size();
  m_coef.resize(n);
  auto fx = m_phase.externalForceX(), fy = m_phase.externalForceY();
  const auto x = p.x(), y = p.y(), u = p.u(), v = p.v(), w = p.w(), d = p.diameter(), rho = p.density();
  const double rho_g = m_sampler.density(), mu_g = m_sampler.viscosity();
  // Reads the frozen gas and particle k; writes only fx[k], fy[k], m_coef[k] (no races).
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const double xk = std::clamp(x[k], 0.0, m_grid.width), yk = std::clamp(y[k], 0.0, m_grid.height);
    const Eigen::Vector2d ug = m_sampler.velocityAt(xk, yk);
    const Eigen::Vector2d grad_p = m_sampler.pressureGradientAt(xk, yk);
    const std::size_t c = m_grid.index(m_grid.column(xk), m_grid.row(yk));
    const double su = ug.x() - u[k], sv = ug.y() - v[k], sw = -w[k];
    const particles::DragInput in =
        particles::makeDragInput(rho_g, mu_g, d[k], m_sampler.porosity(c), std::sqrt(su * su + sv * sv + sw * sw));
    const double drag = m_drag->coefficient(in);  // F = D (u_g - v), frozen over the step
    const double vol = sphereVolume(d[k]);
    m_coef[k] = drag;
    // seed 000 Eq. (6): drag plus the pressure-gradient force (the latter is not exchanged).
    fx[k] = drag * su - vol * grad_p.x();
    fy[k] = drag * sv - vol * grad_p.y();
  }
  // Serial, in particle order: each cell's sums do not depend on the thread count.
  for (std::size_t k = 0; k < n; ++k) {
    const double xk = std::clamp(x[k], 0.0, m_grid.width), yk = std::clamp(y[k], 0.0, m_grid.height);
    const std::size_t c = m_grid.index(m_grid.column(xk), m_grid.row(yk));
    const double m = rho[k] * sphereVolume(d[k]);
    if (m_coef[k] * dt > m) {
      throw std::runtime_error(fmt::format(
          "DEM drag: particle {} has a relaxation time m/D = {:.3g} s below the DEM step {:.3g} s; the explicit "
          "drag of the DEM path needs a smaller collision.time_step",
          p.id()[k], m / m_coef[k], dt));
    }
    const Eigen::Vector2d ug = m_sampler.velocityAt(xk, yk);
    const double wd = m_coef[k] * dt;
    // The drag impulse of this step is exactly D (u_g - v) dt: DemStep holds the external
    // force constant over the step (seed 000 Eq. 3: the gas receives minus this).
    m_exchange.impulse_x[c] += wd * (ug.x() - u[k]);
    m_exchange.impulse_y[c] += wd * (ug.y() - v[k]);
  }
  m_exchange.time += dt;
}

bool DemPhase::freeSpot(double x, double y, double z, double d, const std::vector<std::size_t>& near) const {
  if (core::overlapsObstacle(m_grid.obstacles, x, y, 0.5 * d)) return false;  // never inside a body
  const particles::Parcels& p = m_phase.parcels();
  for (std::size_t k : near) {
    double dx = p.x()[k] - x;
    if (m_sides.periodicX()) dx -= m_grid.width * std::round(dx / m_grid.width);
    double dz = p.z()[k] - z;  // 0 in a monolayer
    if (m_sides.periodicZ()) dz -= m_grid.depth * std::round(dz / m_grid.depth);
    const double dy = p.y()[k] - y, reach = 0.5 * (d + p.diameter()[k]);
    if (dx * dx + dy * dy + dz * dz < reach * reach) return false;
  }
  return true;
}

void DemPhase::inject(double dt_gas) {
  const particles::InletParams& inlet = m_params.inlet;
  if (!inlet.enabled || m_sides.bottom.kind != core::BoundaryKind::Inlet) return;
  const double d = m_params.diameter, r = 0.5 * d;
  // Real particles per second (weight 1): the same mass or number flux as the DSMC path.
  const double rate = inlet.realRate(m_grid.crossSection(), m_params.mass());
  core::RandomStream rng(m_seed, core::Stream::Injection, m_gas_step, 0);
  const std::uint64_t count = static_cast<std::uint64_t>(rate * dt_gas + rng.uniform()) + m_deferred;
  m_deferred = 0;
  if (count == 0) return;
  // Entered at a uniformly distributed moment of the gas step: centres in [0, v_in dt).
  const double v_in = inlet.entryVelocity(m_sides.bottom.gas_velocity);
  const double band = std::max(v_in * dt_gas, 0.0);
  const bool walls = !m_sides.periodicX();
  std::vector<std::size_t> near;  // particles a new one could touch (near the inlet plane)
  const particles::Parcels& p = m_phase.parcels();
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.y()[k] < band + d + p.diameter()[k]) near.push_back(k);
  for (std::uint64_t n = 0; n < count; ++n) {
    bool placed = false;
    for (int attempt = 0; attempt < INJECTION_ATTEMPTS && !placed; ++attempt) {
      // Clear of soft lateral walls: a particle placed into a wall would be shot out.
      const double x = walls ? r + (m_grid.width - d) * rng.uniform() : m_grid.width * rng.uniform();
      const double y = band * rng.uniform();
      // Across a deeper slab: uniform, clear of front/back walls (a monolayer: the mid-plane,
      // and no draw, so its random sequence is what it was before z existed).
      const double z = m_phase.planar() ? 0.5 * m_grid.depth
                       : m_sides.periodicZ() ? m_grid.depth * rng.uniform()
                                             : r + (m_grid.depth - d) * rng.uniform();
      if (!freeSpot(x, y, z, d, near)) continue;
      particles::ParcelState s;
      s.x = x;
      s.y = y;
      s.z = z;
      s.v = v_in;
      s.diameter = d;
      s.density = m_params.density;
      near.push_back(m_phase.inject({.state = s}));
      placed = true;
    }
    if (!placed) ++m_deferred;  // keeps the mean flux: tried again at the next gas step
  }
}

void DemPhase::porosity(std::span<double> eps_g) const { particles::computePorosity(m_phase.parcels(), m_grid, eps_g, m_porosity_cells); }

void DemPhase::interphaseCoupling(std::span<double> beta, std::span<double> s_x,
                                  std::span<double> s_y) const {
  m_exchange.gasCoupling(m_grid.cellVolume(), beta, s_x, s_y);
}

double DemPhase::kineticEnergy() const {
  const particles::Parcels& p = m_phase.parcels();
  double e = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double m = p.density()[k] * sphereVolume(p.diameter()[k]);
    e += 0.5 * m * (p.u()[k] * p.u()[k] + p.v()[k] * p.v()[k] + p.w()[k] * p.w()[k]);
  }
  return e;
}

particles::CollisionCounts DemPhase::counters() const {
  const dem::DemCounters& c = m_phase.counters();
  // A DEM contact sticks when it makes a bond or touches a bonded pair again.
  m_sticking.resize(c.collisions.size());
  for (std::size_t k = 0; k < m_sticking.size(); ++k)
    m_sticking[k] = c.new_bonds[k] + c.bonded_recollisions[k];
  return {c.collisions,
          m_sticking,
          c.new_bonds,
          c.bonded_recollisions,
          c.parcel_steps,
          c.total_collisions,
          c.total_new_bonds + c.total_bonded_recollisions,
          c.total_new_bonds,
          c.total_bonded_recollisions,
          true,
          c.total_obstacle_collisions};
}

std::vector<std::int64_t> DemPhase::agglomerateLabels() const {
  const dem::Agglomerates a = m_phase.agglomerates();
  std::vector<std::int64_t> labels(a.label.size(), -1);
  for (std::size_t k = 0; k < labels.size(); ++k)
    if (a.size[a.label[k]] >= 2) labels[k] = a.label[k];
  return labels;
}

void DemPhase::save(hid_t group) const {
  m_phase.save(group);
  core::h5::setCount(group, "gas_steps", m_gas_step);
  core::h5::setCount(group, "deferred_inlet_particles", m_deferred);
}

void DemPhase::restore(hid_t group) {
  m_phase.restore(group);
  m_gas_step = core::h5::countAttribute(group, "gas_steps");
  m_deferred = core::h5::countAttribute(group, "deferred_inlet_particles");
}

}  // namespace riser::dem
