#include "dsmc/DsmcStep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "core/Hdf5.hpp"
#include "core/Lap.hpp"
#include "dsmc/CollisionSchemes.hpp"
#include "particles/Porosity.hpp"
#include "particles/drag/DragLaws.hpp"

namespace riser::dsmc {

DsmcStepSetup DsmcStepSetup::fromYaml(const core::Node& root, const core::Grid& grid,
                                                const core::Boundaries& sides,
                                                const agglomeration::CollisionRule& rule,
                                                std::uint64_t seed) {
  DsmcStepSetup s;
  s.grid = grid;
  s.sides = sides;
  const core::Node particles = root.child("particles");
  s.particles = particles::ParticleParams::fromYaml(particles);
  s.drag = particles::makeDragLaw(particles.child("drag"));
  const core::Node collision = root.child("collision");
  s.collision = CollisionParams::fromYaml(collision);
  s.scheme = makeCollisionScheme(collision);
  s.rule = &rule;
  s.seed = seed;
  return s;
}

DsmcStep::DsmcStep(DsmcStepSetup setup)
    : m_setup(std::move(setup)),
      m_collisions(m_setup.grid, m_setup.collision, std::move(m_setup.scheme), *m_setup.rule),
      m_motion(std::move(m_setup.drag), m_setup.gravity,
               particles::oneLayer(m_setup.grid, m_setup.particles.diameter) ? particles::DepthMotion::Pinned
                                                                              : particles::DepthMotion::Free),
      m_boundaries(m_setup.grid, m_setup.sides, m_setup.particles),
      m_obstacles(m_setup.grid.obstacles, m_setup.particles.wall_restitution) {
  // A slab of one layer keeps every centre on its mid-plane: layers across it would leave
  // all parcels in one of them and count its volume a fraction of the cell's.
  if (m_setup.collision.subcells_z > 1 && particles::oneLayer(m_setup.grid, m_setup.particles.diameter))
    throw std::invalid_argument("DsmcStep: collision.subcells through the depth need a slab deeper than one particle");
  if (m_setup.particles.cohesive_force) {
    if (m_setup.cohesion == nullptr)
      throw std::invalid_argument("DsmcStep: particles.cohesive_force needs a cohesion force law");
    m_cohesive = std::make_unique<CohesiveForce>(*m_setup.cohesion);
  }
  m_exchange.resize(m_setup.grid.cells());
  if (m_setup.shear_rate != 0.0) {
    if (!m_setup.sides.periodicX() || !m_setup.sides.periodicY())
      throw std::invalid_argument("DsmcStep: simple shear (Lees-Edwards) needs sides periodic in x and y");
    m_shear.emplace(m_setup.shear_rate, m_setup.grid.width, m_setup.grid.height);
  }
}

void DsmcStep::track(agglomeration::AgglomerateTracker* tracker,
                          const agglomeration::TrackingParams& params) {
  m_tracker = tracker;
  m_tracking = params;
  if (tracker) m_parcels.keepTags();  // each parcel's tracker slot (breakStretchedBonds)
  m_collisions.logEvents(tracker != nullptr);
  const core::Grid& g = m_setup.grid;
  const double sub_dx = g.dx / m_setup.collision.subcells_x, sub_dy = g.dy / m_setup.collision.subcells_y;
  m_break_distance = tracker ? params.break_separation * std::hypot(sub_dx, sub_dy) : 0.0;
  m_bodies.reset();
  if (tracker && params.move_as_one_body) {
    const Eigen::Vector2d period{m_setup.sides.periodicX() ? g.width : 0.0,
                                 m_setup.sides.periodicY() ? g.height : 0.0};
    m_bodies = std::make_unique<particles::AgglomerateMotion>(params, m_setup.gravity, period);
  }
}

void DsmcStep::breakStretchedBonds() {
  if (m_tracker == nullptr || m_break_distance <= 0.0 || m_tracker->bondCount() == 0) return;
  const particles::Parcels& parcels = m_parcels;
  const auto id = parcels.id();
  const auto x = parcels.x(), y = parcels.y();
  // Keep the tracker's memory in the parcels' cell order; parcels drift a few cells per 100
  // gas steps, and one reorder costs about as much as two passes below.
  constexpr std::uint64_t REORDER_EVERY = 100;
  if (m_break_checks++ % REORDER_EVERY == 0) {
    // Parcel ids are uint64 and tracker ids int64 of the same size, which may alias.
    m_tracker->reorder({reinterpret_cast<const agglomeration::ParcelId*>(id.data()), id.size()});
  }
  const core::Grid& g = m_setup.grid;
  const bool px = m_setup.sides.periodicX(), py = m_setup.sides.periodicY();
  using Point = agglomeration::AgglomerateTracker::Point;
  const auto position = [&](std::size_t k) { return Point{x[k], y[k]}; };
  const auto distance2 = [&](const Point& p, const Point& q) {
    double dx = std::abs(p[0] - q[0]), dy = std::abs(p[1] - q[1]);
    if (px) dx = std::min(dx, g.width - dx);  // minimum image across periodic sides: a metric
    if (py) dy = std::min(dy, g.height - dy);
    return dx * dx + dy * dy;
  };
  m_tracker->breakBondsLongerThan(id, position, distance2, m_break_distance, m_parcels.tags());
}

agglomeration::BondChange DsmcStep::recordEvent(const CollisionEvent& e) {
  const auto a = static_cast<agglomeration::ParcelId>(e.a), b = static_cast<agglomeration::ParcelId>(e.b);
  if (e.agglomerated || !m_bodies) {
    return m_tracker->recordCollision(
        a, b, e.agglomerated ? agglomeration::Outcome::Agglomerate : agglomeration::Outcome::Rebound);
  }
  // A rigid body rebounds whole, keeping its bonds; a parcel outside the step's bodies is
  // released as recordCollision() releases it (a rebound gives it a velocity of its own).
  m_tracker->addParcel(a);
  m_tracker->addParcel(b);
  if (!m_rigid.inBody(e.a)) m_tracker->release(a);
  if (!m_rigid.inBody(e.b)) m_tracker->release(b);
  return agglomeration::BondChange::Released;
}

void DsmcStep::recordEvents() {
  const auto& events = m_collisions.events();
  for (std::size_t c = 0; c < events.size(); ++c) {
    std::uint64_t new_bonds = 0, recollisions = 0;
    for (const auto& e : events[c]) {
      const agglomeration::BondChange change = recordEvent(e);
      new_bonds += change == agglomeration::BondChange::NewBond;
      recollisions += change == agglomeration::BondChange::BondedRecollision;
    }
    if (new_bonds + recollisions > 0) m_collisions.countBondChanges(c, new_bonds, recollisions);
  }
}

void DsmcStep::placeInitial() { m_boundaries.placeInitial(m_parcels, m_setup.seed); }

void DsmcStep::step(const gas::GasFieldView& gas_state, double dt) {
  core::Lap lap;  // 8 laps a step
  gas::GasFieldView gas = gas_state;  // as particles.gas_near_sides says the parcels see it
  gas.sample_side_conditions = m_setup.particles.gas_side_conditions;
  const particles::Binning binning = m_collisions.binning();
  m_parcels.sortByBin(binning);
  lap(m_times.sort);
  if (m_bodies) m_rigid.build(m_parcels, *m_tracker, m_tracking);
  // A sheared box collides the peculiar velocities u - u_x(y): a pair of one sub-cell is taken
  // to meet at one point (the Boltzmann collision), so the streaming difference across the
  // sub-cell is not a relative velocity (docs/dsmc.md, "Simple shear").
  if (m_shear) m_shear->toPeculiar(m_parcels.y(), m_parcels.u());
  m_collisions.collide(m_parcels, dt, m_setup.seed, m_step, m_bodies ? &m_rigid : nullptr);
  if (m_shear) m_shear->toLab(m_parcels.y(), m_parcels.u());
  lap(m_times.collide);
  if (m_tracker) recordEvents();
  lap(m_times.bonds);
  std::span<const double> extra;
  if (m_cohesive) {
    m_cohesive->compute(m_parcels, binning, m_extra_force);
    extra = m_extra_force;
  }
  lap(m_times.cohesion);
  if (m_bodies) m_bodies->begin(m_parcels, *m_tracker);
  m_motion.advance(m_parcels, gas, dt, m_exchange, extra);
  if (m_bodies) m_bodies->finish(m_parcels, gas, m_motion.drag(), dt, m_exchange, extra);
  lap(m_times.push);
  if (m_shear) {  // the images at the end of the step; then the plain periodic wrap finds none left
    m_shear->advance(dt);
    const auto crossed = m_shear->wrap(m_parcels.x(), m_parcels.y(), m_parcels.u());
    m_crossings.up += crossed.up;
    m_crossings.down += crossed.down;
  }
  m_boundaries.apply(m_parcels);
  m_obstacles.apply(m_parcels);  // after the sides: the bodies lie two cells inside them
  lap(m_times.walls);
  if (m_tracker) {
    for (std::uint64_t id : m_boundaries.removedIds())
      m_tracker->removeParcel(static_cast<agglomeration::ParcelId>(id));
  }
  lap(m_times.bonds);
  m_boundaries.inject(m_parcels, dt, m_setup.seed, m_step);
  lap(m_times.inject);
  ++m_step;
}

void DsmcStep::advance(const gas::GasFieldView& gas, double dt_gas) {
  m_exchange.reset();
  const auto n = static_cast<long>(std::ceil(dt_gas / m_setup.particles.time_step * (1.0 - 1e-12)));
  const double dt = dt_gas / static_cast<double>(std::max(1L, n));
  for (long k = 0; k < std::max(1L, n); ++k) step(gas, dt);
  core::Lap lap;
  breakStretchedBonds();
  lap(m_times.bonds);
}

void DsmcStep::porosity(std::span<double> eps_g) const {
  particles::computePorosity(m_parcels, m_setup.grid, eps_g, m_porosity_cells);
}

void DsmcStep::interphaseCoupling(std::span<double> beta, std::span<double> s_x,
                                  std::span<double> s_y) const {
  m_exchange.gasCoupling(m_setup.grid.cellVolume(), beta, s_x, s_y);
}

Eigen::Vector3d DsmcStep::momentum() const {
  Eigen::Vector3d p{0.0, 0.0, 0.0};
  const auto u = m_parcels.u(), v = m_parcels.v(), w = m_parcels.w(), d = m_parcels.diameter(),
             rho = m_parcels.density(), wt = m_parcels.weight();
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const double m = core::sphereMass(d[k], rho[k], wt[k]);
    p += m * Eigen::Vector3d{u[k], v[k], w[k]};
  }
  return p;
}

double DsmcStep::kineticEnergy() const {
  double e = 0.0;
  const auto u = m_parcels.u(), v = m_parcels.v(), w = m_parcels.w(), d = m_parcels.diameter(),
             rho = m_parcels.density(), wt = m_parcels.weight();
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const double m = core::sphereMass(d[k], rho[k], wt[k]);
    e += 0.5 * m * (u[k] * u[k] + v[k] * v[k] + w[k] * w[k]);
  }
  return e;
}

void DsmcStep::save(hid_t group) const {
  core::h5::setCount(group, "particle_steps", m_step);
  m_parcels.save(core::h5::group(group, "parcels").id());
  balance().save(group);
  m_collisions.counters().save(core::h5::group(group, "counters").id());
  if (m_shear) {  // the images' offset and the crossing counts: a restart continues both
    core::h5::setAttribute(group, "lees_edwards_offset", m_shear->offset());
    core::h5::setCount(group, "lees_edwards_up", m_crossings.up);
    core::h5::setCount(group, "lees_edwards_down", m_crossings.down);
  }
  core::h5::setCount(group, "obstacle_contacts", m_obstacles.hits());
}

void DsmcStep::restore(hid_t group) {
  m_parcels.restore(core::h5::openGroup(group, "parcels").id(), 0.5 * m_setup.grid.depth);
  // The inlet adds parcels of the configured weight: a different weight in the checkpoint
  // would mix weights, which the collisions cannot conserve momentum with.
  const double w = m_setup.particles.real_per_parcel;
  for (double wk : m_parcels.weight()) {
    if (wk != w) {
      throw core::ConfigError(fmt::format("particles.real_per_parcel: the checkpoint's parcels stand for {:g} real "
                                          "particles each, the configuration says {:g}; a restart must keep it",
                                          wk, w));
    }
  }
  // A checkpoint from before obstacles had particle contacts (issue #22) had no bodies with parcels.
  m_obstacles.restoreHits(core::h5::hasAttribute(group, ".", "obstacle_contacts")
                              ? core::h5::countAttribute(group, "obstacle_contacts")
                              : 0);
  restore(core::h5::countAttribute(group, "particle_steps"), particles::ParcelBalance::restore(group),
          CollisionCounters::restore(core::h5::openGroup(group, "counters").id(), m_setup.grid.cells()));
  if (m_shear) {
    if (!core::h5::hasAttribute(group, ".", "lees_edwards_offset"))
      throw core::ConfigError(
          "box.shear_rate: the checkpoint was written without shear; its images cannot be continued");
    m_shear->setOffset(core::h5::numberAttribute(group, ".", "lees_edwards_offset"));
    m_crossings = {core::h5::countAttribute(group, "lees_edwards_up"),
                   core::h5::countAttribute(group, "lees_edwards_down")};
  }
}
}  // namespace riser::dsmc
