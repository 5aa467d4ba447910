#include "dem/DemStep.hpp"

#include <Eigen/Geometry>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "core/Hdf5.hpp"
#include "core/UnionFind.hpp"
#include "particles/ParticleBoundaries.hpp"

namespace riser::dem {

namespace {
using Vec3 = Eigen::Vector3d;
using core::sphereMass;

bool keyLess(const Contact& c, std::uint64_t a, std::uint64_t b) { return c.a < a || (c.a == a && c.b < b); }

PairProperties particlePair(double m_i, double m_j, double r_i, double r_j) {
  return {m_i * m_j / (m_i + m_j), r_i * r_j / (r_i + r_j), Partner::Particle};  // seed 002 Eq. (13)
}

}  // namespace

void DemCounters::resize(std::size_t cells) {
  for (auto* v : {&collisions, &new_bonds, &bonded_recollisions, &contact_steps, &parcel_steps})
    v->assign(cells, 0);
}

void DemCounters::reset() {
  for (auto* v : {&collisions, &new_bonds, &bonded_recollisions, &contact_steps, &parcel_steps})
    std::fill(v->begin(), v->end(), 0);
}

std::size_t Agglomerates::multiplets() const {
  return static_cast<std::size_t>(std::count_if(size.begin(), size.end(), [](std::uint32_t s) { return s >= 2; }));
}

DemStepSetup DemStepSetup::fromYaml(const core::Node& root, const core::Grid& grid, const core::Boundaries& sides,
                                      const agglomeration::CohesionForceLaw* cohesion) {
  const core::Node collision = root.child("collision");
  DemStepSetup s;
  s.grid = grid;
  s.sides = sides;
  s.dem = DemParams::fromYaml(collision);
  s.contact = makeContactLaw(collision.child("contact"));
  s.cohesion = cohesion;
  s.wall_cohesion = collision.flag("wall_cohesion", false, "cohesive force law also between particles and walls");
  const core::Node particles = root.child("particles");
  s.reference_diameter = particles.quantity("diameter", "m", 1.0e-6, core::Range::positive(), "d");
  s.reference_density = particles.quantity("density", "kg/m^3", 1600.0, core::Range::positive(), "rho_s");
  return s;
}

DemStep::DemStep(DemStepSetup setup) : m_setup(std::move(setup)), m_obstacles(m_setup.grid.obstacles) {
  if (!m_setup.contact) throw std::invalid_argument("DemStep: no contact law");
  const bool px = m_setup.sides.periodicX(), py = m_setup.sides.periodicY();
  if (px != (m_setup.sides.right.kind == core::BoundaryKind::Periodic) ||
      py != (m_setup.sides.top.kind == core::BoundaryKind::Periodic))
    throw std::invalid_argument("DemStep: periodic sides must come in pairs");
  m_counters.resize(m_setup.grid.cells());
  chooseTimeStep();
  // Contacts, cell lists and walls are in the plane: a deeper slab holds one layer of
  // centres on its mid-plane (a 2D disk gas, docs/dem.md), with the slab's volume for porosity.
  if (!particles::oneLayer(m_setup.grid, m_setup.reference_diameter))
    spdlog::warn("DEM: every centre lies on the mid-plane of the {:g} m deep slab (one layer of {:g} m "
                 "spheres, a 2D disk gas; 3D DEM is not built yet)",
                 m_setup.grid.depth, m_setup.reference_diameter);
}

void DemStep::chooseTimeStep() {
  const double d = m_setup.reference_diameter, rho = m_setup.reference_density;
  const double m = sphereMass(d, rho);
  const PairProperties pp = particlePair(m, m, 0.5 * d, 0.5 * d);
  const PairProperties pw{m, 0.5 * d, Partner::Wall};
  const ContactLaw& law = *m_setup.contact;
  const double v = m_setup.dem.impact_speed;
  m_t_contact = law.contactDuration(v, pp);
  const double t_c = std::min(m_t_contact, law.contactDuration(v, pw));
  m_dt_max = t_c / m_setup.dem.min_steps_per_contact;
  const DemParams& p = m_setup.dem;
  if (p.time_step > 0.0) {
    if (p.time_step > m_dt_max) {
      std::ostringstream msg;
      msg << "collision.time_step = " << p.time_step << " s is too large for the " << law.name()
          << " contact: a contact lasts " << t_c << " s and needs at least " << p.min_steps_per_contact
          << " steps, so the step must be <= " << m_dt_max << " s";
      throw std::invalid_argument(msg.str());
    }
    m_dt = p.time_step;
  } else if (p.rule == TimeStepRule::Rayleigh) {
    const double t_r = law.rayleighTimeStep(0.5 * d, rho);
    if (t_r <= 0.0)
      throw std::invalid_argument("collision.time_step_rule = rayleigh needs a contact law with elastic moduli (" +
                                  std::string(law.name()) + " has none)");
    m_dt = std::min(p.rayleigh_fraction * t_r, m_dt_max);
  } else {
    m_dt = t_c / p.steps_per_contact;
  }
}

std::size_t DemStep::add(const DemParticle& particle) {
  particles::ParcelState s = particle.state;
  s.weight = 1.0;                       // DEM particles are resolved
  s.z = 0.5 * m_setup.grid.depth;       // one layer on the mid-plane at any depth (DemStep())
  const std::size_t k = m_parcels.add(s);
  m_ox.push_back(particle.omega_x);
  m_oy.push_back(particle.omega_y);
  m_oz.push_back(particle.omega_z);
  for (auto* f : {&m_fx, &m_fy, &m_fz, &m_tx, &m_ty, &m_tz, &m_ext_x, &m_ext_y}) f->push_back(0.0);
  m_max_diameter = std::max(m_max_diameter, s.diameter);
  m_forces_valid = false;
  ++m_balance.initial;
  return k;
}

std::size_t DemStep::inject(const DemParticle& particle) {
  const std::size_t k = add(particle);
  --m_balance.initial;  // entered through the inlet, not placed at t = 0
  ++m_balance.injected;
  m_balance.mass_in += sphereMass(particle.state.diameter, particle.state.density);
  return k;
}

void DemStep::step(double dt) {
  if (dt > m_dt_max * (1.0 + 1e-12)) {
    std::ostringstream msg;
    msg << "DEM step " << dt << " s exceeds the largest allowed step " << m_dt_max << " s";
    throw std::invalid_argument(msg.str());
  }
  // Forces at t for the first half-kick (springs unchanged, nothing counted: the step
  // below counts this configuration).
  if (!m_forces_valid) computeForces(0.0, false);
  kick(0.5 * dt);
  drift(dt);
  applySides();
  computeForces(dt, true);
  kick(0.5 * dt);
  m_time += dt;
  ++m_step;
}

void DemStep::advance(double dt_outer) {
  const auto n = static_cast<long>(std::ceil(dt_outer / m_dt * (1.0 - 1e-12)));
  const double h = dt_outer / static_cast<double>(std::max(n, 1L));
  for (long k = 0; k < std::max(n, 1L); ++k) step(h);
}

void DemStep::kick(double half_dt) {
  // Reads forces/torques and the external force, writes velocities and angular velocities;
  // I = (2/5) m R^2. The external force is held constant over the step (both half-kicks use
  // the value set before it), so its impulse is exactly F_ext dt: the drag the caller
  // deposits in the gas is the drag the particles received.
  auto u = m_parcels.u(), v = m_parcels.v(), w = m_parcels.w();
  const auto d = m_parcels.diameter(), rho = m_parcels.density();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const double m = sphereMass(d[k], rho[k]);
    const double inv_m = half_dt / m, inv_i = half_dt / (0.1 * m * d[k] * d[k]);
    u[k] += (m_fx[k] + m_ext_x[k]) * inv_m;
    v[k] += (m_fy[k] + m_ext_y[k]) * inv_m;
    w[k] += m_fz[k] * inv_m;
    m_ox[k] += m_tx[k] * inv_i;
    m_oy[k] += m_ty[k] * inv_i;
    m_oz[k] += m_tz[k] * inv_i;
  }
}

void DemStep::drift(double dt) {
  auto x = m_parcels.x(), y = m_parcels.y();
  const auto u = m_parcels.u(), v = m_parcels.v();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    x[k] += u[k] * dt;
    y[k] += v[k] * dt;
  }
}

void DemStep::applySides() {
  const core::Grid& g = m_setup.grid;
  const core::Boundaries& s = m_setup.sides;
  auto x = m_parcels.x(), y = m_parcels.y();
  m_remove.assign(m_parcels.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    if (s.periodicX()) x[k] -= g.width * std::floor(x[k] / g.width);
    if (s.periodicY()) y[k] -= g.height * std::floor(y[k] / g.height);
    // Walls are soft (contact law); only open sides (inlet/outlet) let particles out.
    const bool out_bottom = y[k] < 0.0 && (s.bottom.kind == core::BoundaryKind::Inlet ||
                                            s.bottom.kind == core::BoundaryKind::Outlet);
    const bool out_top = y[k] >= g.height && (s.top.kind == core::BoundaryKind::Inlet ||
                                               s.top.kind == core::BoundaryKind::Outlet);
    if (out_bottom || out_top) {
      m_remove[k] = 1;
      any = true;
      const double mass = sphereMass(m_parcels.diameter()[k], m_parcels.density()[k]);
      (out_top ? m_balance.exited_top : m_balance.exited_bottom) += 1;
      m_balance.mass_out += mass;
    }
  }
  if (!any) return;
  m_parcels.removeFlagged(
      m_remove, {&m_ox, &m_oy, &m_oz, &m_fx, &m_fy, &m_fz, &m_tx, &m_ty, &m_tz, &m_ext_x, &m_ext_y});
}

std::size_t DemStep::cellOfPosition(double x, double y) const {
  int cx = static_cast<int>(x / m_cw), cy = static_cast<int>(y / m_ch);
  cx = std::clamp(cx, 0, m_ncx - 1);
  cy = std::clamp(cy, 0, m_ncy - 1);
  return static_cast<std::size_t>(cx) + static_cast<std::size_t>(m_ncx) * static_cast<std::size_t>(cy);
}

void DemStep::buildCells() {
  // Cells at least one interaction range wide: every interacting pair is in the same or an
  // adjacent cell. Counting sort of particle indices by cell; no allocation after growth.
  const core::Grid& g = m_setup.grid;
  // Reach beyond touching: the cohesive law's x_max, or an adhesive neck (JKR) that survives
  // to breakOverlap() < 0 (both grow with size: taken at the largest particle).
  m_range_extra = 0.0;
  if (m_setup.cohesion)
    m_range_extra = m_setup.cohesion->maxSeparation(agglomeration::PairGeometry::equalSpheres(m_max_diameter));
  if (m_max_diameter > 0.0) {
    const double m = sphereMass(m_max_diameter, m_setup.reference_density);
    const PairProperties big = particlePair(m, m, 0.5 * m_max_diameter, 0.5 * m_max_diameter);
    m_range_extra = std::max(m_range_extra, -m_setup.contact->breakOverlap(big));
  }
  // Dilute systems: cells of about one particle each, so the stencil does not visit (many)
  // empty cells; dense systems: the interaction range.
  const double per_particle = std::sqrt(g.width * g.height / static_cast<double>(std::max<std::size_t>(m_parcels.size(), 1)));
  const double automatic = std::max(m_max_diameter + m_range_extra, std::min(per_particle, std::min(g.width, g.height) / 3.0));
  const double range = m_setup.dem.cell_size > 0.0 ? std::max(m_setup.dem.cell_size, m_max_diameter + m_range_extra)
                                                   : automatic;
  m_ncx = std::max(1, static_cast<int>(g.width / range));
  m_ncy = std::max(1, static_cast<int>(g.height / range));
  if ((m_setup.sides.periodicX() && m_ncx < 3) || (m_setup.sides.periodicY() && m_ncy < 3))
    throw std::invalid_argument("DemStep: a periodic direction needs at least 3 interaction ranges");
  m_cw = g.width / m_ncx;
  m_ch = g.height / m_ncy;
  const std::size_t cells = static_cast<std::size_t>(m_ncx) * static_cast<std::size_t>(m_ncy);
  const std::size_t n = m_parcels.size();
  m_cell_start.assign(cells + 1, 0);
  m_cell_of.resize(n);
  m_cell_items.resize(n);
  const auto x = m_parcels.x(), y = m_parcels.y();
  for (std::size_t k = 0; k < n; ++k) {
    m_cell_of[k] = static_cast<std::uint32_t>(cellOfPosition(x[k], y[k]));
    ++m_cell_start[m_cell_of[k] + 1];
  }
  std::partial_sum(m_cell_start.begin(), m_cell_start.end(), m_cell_start.begin());
  m_cursor.assign(m_cell_start.begin(), m_cell_start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) m_cell_items[m_cursor[m_cell_of[k]]++] = static_cast<std::uint32_t>(k);
}

const Contact* DemStep::previous(std::uint64_t a, std::uint64_t b) const {
  const auto it = std::lower_bound(m_contacts.begin(), m_contacts.end(), std::pair{a, b},
                                   [](const Contact& c, const std::pair<std::uint64_t, std::uint64_t>& k) {
                                     return keyLess(c, k.first, k.second);
                                   });
  return (it != m_contacts.end() && it->a == a && it->b == b) ? &*it : nullptr;
}

void DemStep::computeForces(double dt, bool count) {
  // Writes m_fx.. m_tz (gravity + contacts + cohesion) and m_next -> m_contacts; counts
  // contacts and particle-steps when `count`.
  const std::size_t n = m_parcels.size();
  const auto d = m_parcels.diameter(), rho = m_parcels.density();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const double m = sphereMass(d[k], rho[k]);
    m_fx[k] = m * m_setup.gravity.x();
    m_fy[k] = m * m_setup.gravity.y();
    m_fz[k] = m_tx[k] = m_ty[k] = m_tz[k] = 0.0;
  }
  buildCells();
  const core::Grid& g = m_setup.grid;
  for (std::size_t k = 0; k < n && count; ++k)
    ++m_counters.parcel_steps[g.index(g.column(m_parcels.x()[k]), g.row(m_parcels.y()[k]))];
  m_thread_contacts.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& list : m_thread_contacts) list.clear();
  const int cells = m_ncx * m_ncy;
  // Reads positions, velocities and m_contacts; writes only this thread's contact list.
#pragma omp parallel
  {
    std::vector<Contact>& out = m_thread_contacts[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 8) nowait
    for (int c = 0; c < cells; ++c) cellContacts(c % m_ncx, c / m_ncx, dt, out);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) wallContacts(static_cast<std::uint32_t>(i), dt, out);
  }
  m_next.clear();
  for (const auto& list : m_thread_contacts) m_next.insert(m_next.end(), list.begin(), list.end());
  std::sort(m_next.begin(), m_next.end(), [](const Contact& l, const Contact& r) { return keyLess(l, r.a, r.b); });
  applyContacts(count);
  m_contacts.swap(m_next);
  m_forces_valid = true;
}

void DemStep::cellContacts(int cx, int cy, double dt, std::vector<Contact>& out) const {
  const bool px = m_setup.sides.periodicX(), py = m_setup.sides.periodicY();
  // Half stencil: own cell (j after i) and the neighbours E, NW, N, NE.
  static constexpr int OFFSETS[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const std::size_t c = static_cast<std::size_t>(cx + m_ncx * cy);
  for (std::uint32_t a = m_cell_start[c]; a < m_cell_start[c + 1]; ++a) {
    const std::uint32_t i = m_cell_items[a];
    for (std::uint32_t b = a + 1; b < m_cell_start[c + 1]; ++b) pairContact(i, m_cell_items[b], dt, out);
    for (const auto& o : OFFSETS) {
      int nx = cx + o[0], ny = cy + o[1];
      if (px) nx = (nx + m_ncx) % m_ncx;
      if (py) ny = (ny + m_ncy) % m_ncy;
      if (nx < 0 || nx >= m_ncx || ny < 0 || ny >= m_ncy) continue;
      const std::size_t cn = static_cast<std::size_t>(nx + m_ncx * ny);
      for (std::uint32_t b = m_cell_start[cn]; b < m_cell_start[cn + 1]; ++b) pairContact(i, m_cell_items[b], dt, out);
    }
  }
}

void DemStep::applyContacts(bool count) {
  // Serial over the sorted contacts: each particle's sum runs in (id_lo, id_hi) order.
  const core::Grid& grid = m_setup.grid;
  const auto d = m_parcels.diameter();
  for (const Contact& c : m_next) {
    const std::uint32_t i = c.i;
    const double r_i = 0.5 * d[i];
    m_fx[i] += c.force[0], m_fy[i] += c.force[1], m_fz[i] += c.force[2];
    m_tx[i] += r_i * c.torque[0], m_ty[i] += r_i * c.torque[1], m_tz[i] += r_i * c.torque[2];
    if (isBoundaryKey(c.b)) {
      if (count && c.fresh) ++(c.b >= WALL_KEY ? m_counters.total_wall_collisions : m_counters.total_obstacle_collisions);
      continue;
    }
    const std::uint32_t j = c.j;
    const double r_j = 0.5 * d[j];
    m_fx[j] -= c.force[0], m_fy[j] -= c.force[1], m_fz[j] -= c.force[2];
    m_tx[j] += r_j * c.torque[0], m_ty[j] += r_j * c.torque[1], m_tz[j] += r_j * c.torque[2];
    if (!count || !c.touching) continue;
    const std::size_t cell = grid.index(grid.column(m_parcels.x()[i]), grid.row(m_parcels.y()[i]));
    ++m_counters.contact_steps[cell];
    ++m_counters.total_contact_steps;
    if (c.fresh) {
      ++m_counters.collisions[cell];
      ++m_counters.total_collisions;
      if (c.was_bond) {
        ++m_counters.bonded_recollisions[cell];
        ++m_counters.total_bonded_recollisions;
      } else if (c.bonded) {
        ++m_counters.new_bonds[cell];
        ++m_counters.total_new_bonds;
      }
    }
  }
}

void DemStep::contactForce(const PairProperties& pair, const Vec3& n, double overlap, const Vec3& g, double* xi,
                            double dt, Vec3& f_on_a, Vec3& f_t) const {
  const ContactLaw& law = *m_setup.contact;
  const double g_n = g.dot(n);  // approach rate d(overlap)/dt
  const Vec3 g_t = g - g_n * n;
  const double f_n = law.normalForce(overlap, g_n, pair);
  const TangentialElement te = law.tangential(overlap, pair);
  // Keep the spring in the current tangent plane (rotate, preserving its length), then load it.
  Vec3 s(xi[0], xi[1], xi[2]);
  const double len = s.norm();
  s -= n * n.dot(s);
  const double len_new = s.norm();
  if (len_new > 0.0) s *= len / len_new;
  s += g_t * dt;
  f_t = -te.stiffness * s - te.damping * g_t;
  // Coulomb: |F_t| <= mu F_n (only a compressive contact force can carry friction).
  const double limit = law.friction(pair.partner) * std::max(f_n, 0.0);
  const double ft = f_t.norm();
  if (ft > limit) {
    f_t *= limit / ft;
    if (te.stiffness > 0.0) s = -(f_t + te.damping * g_t) / te.stiffness;  // spring at the slip limit
  }
  xi[0] = s.x();
  xi[1] = s.y();
  xi[2] = s.z();
  f_on_a = -f_n * n + f_t;
}

void DemStep::pairContact(std::uint32_t i, std::uint32_t j, double dt, std::vector<Contact>& out) const {
  // Reads positions/velocities of i, j and m_contacts; appends the contact record to `out`.
  const auto id = m_parcels.id();
  if (id[i] > id[j]) std::swap(i, j);  // the spring belongs to (lower id, higher id)
  const core::Grid& grid = m_setup.grid;
  double dx = m_parcels.x()[j] - m_parcels.x()[i], dy = m_parcels.y()[j] - m_parcels.y()[i];
  if (m_setup.sides.periodicX()) dx -= grid.width * std::round(dx / grid.width);
  if (m_setup.sides.periodicY()) dy -= grid.height * std::round(dy / grid.height);
  const double r_i = 0.5 * m_parcels.diameter()[i], r_j = 0.5 * m_parcels.diameter()[j];
  const double reach = r_i + r_j + m_range_extra;
  const double dist2 = dx * dx + dy * dy;
  if (dist2 >= reach * reach) return;
  const double dist = std::sqrt(dist2);
  const double overlap = r_i + r_j - dist;
  const PairProperties pair = particlePair(sphereMass(2.0 * r_i, m_parcels.density()[i]),
                                           sphereMass(2.0 * r_j, m_parcels.density()[j]), r_i, r_j);
  const Contact* prev = previous(id[i], id[j]);
  const bool touching = touches(prev, overlap, pair);
  const agglomeration::PairGeometry geom{r_i, r_j};
  // Bonded: within the cohesive range, or held by an adhesive (JKR) contact.
  const bool bonded = (m_setup.cohesion && -overlap <= m_setup.cohesion->maxSeparation(geom)) ||
                      (touching && m_setup.contact->breakOverlap(pair) < 0.0);
  if (!touching && !bonded) return;
  const Vec3 n(dx / dist, dy / dist, 0.0);  // from i to j
  Contact c;
  c.a = id[i];
  c.b = id[j];
  c.i = i;
  c.j = j;
  c.touching = touching;
  c.bonded = bonded;
  c.collided = touching || (prev && prev->collided);
  c.was_bond = prev && prev->collided && prev->bonded;
  Vec3 f = Vec3::Zero();
  if (touching) {
    const Vec3 vi(m_parcels.u()[i], m_parcels.v()[i], m_parcels.w()[i]);
    const Vec3 vj(m_parcels.u()[j], m_parcels.v()[j], m_parcels.w()[j]);
    const Vec3 wi(m_ox[i], m_oy[i], m_oz[i]), wj(m_ox[j], m_oy[j], m_oz[j]);
    // Velocity of i's contact point relative to j's.
    const Vec3 g = vi - vj + wi.cross(r_i * n) + wj.cross(r_j * n);
    touchingForce(c, prev, pair, n, overlap, g, dt, f);
  }
  if (bonded && m_setup.cohesion) {
    // Cohesion up to x_max, held at F(x_min) below x_min (CohesionForceLaw contract), attractive.
    const double x = std::max(-overlap, m_setup.cohesion->minSeparation(geom));
    f += m_setup.cohesion->force(x, geom) * n;
  }
  std::copy(f.data(), f.data() + 3, c.force);
  out.push_back(c);
}

void DemStep::wallContacts(std::uint32_t i, double dt, std::vector<Contact>& out) const {
  const core::Boundaries& s = m_setup.sides;
  const core::Grid& g = m_setup.grid;
  const double r = 0.5 * m_parcels.diameter()[i], x = m_parcels.x()[i], y = m_parcels.y()[i];
  if (s.left.kind == core::BoundaryKind::Wall) wallContact(i, WALL_KEY + 0, r - x, Vec3(-1, 0, 0), dt, out);
  if (s.right.kind == core::BoundaryKind::Wall) wallContact(i, WALL_KEY + 1, r - (g.width - x), Vec3(1, 0, 0), dt, out);
  if (s.bottom.kind == core::BoundaryKind::Wall) wallContact(i, WALL_KEY + 2, r - y, Vec3(0, -1, 0), dt, out);
  if (s.top.kind == core::BoundaryKind::Wall) wallContact(i, WALL_KEY + 3, r - (g.height - y), Vec3(0, 1, 0), dt, out);
  for (std::size_t k = 0; k < m_obstacles.size(); ++k) {  // each body is a wall of its own key
    const ObstacleTouch t = m_obstacles.touch(k, x, y, r);
    wallContact(i, OBSTACLE_KEY + k, t.overlap, t.normal, dt, out);
  }
}

void DemStep::wallContact(std::uint32_t i, std::uint64_t key_b, double overlap, const Vec3& n, double dt,
                           std::vector<Contact>& out) const {
  // A wall is a sphere of infinite mass and radius at rest: m* = m, R* = R.
  const double r = 0.5 * m_parcels.diameter()[i];
  const double m = sphereMass(2.0 * r, m_parcels.density()[i]);
  const PairProperties pair{m, r, Partner::Wall};
  const agglomeration::PairGeometry geom{r, 1.0e30};
  const bool cohesive = m_setup.wall_cohesion && m_setup.cohesion;
  const double reach = cohesive ? m_setup.cohesion->maxSeparation(geom) : 0.0;
  const std::uint64_t id = m_parcels.id()[i];
  if (overlap <= std::min(-reach, m_setup.contact->breakOverlap(pair))) return;  // out of reach
  const Contact* prev = previous(id, key_b);
  const bool touching = touches(prev, overlap, pair);
  const bool bonded = cohesive && -overlap <= reach;
  if (!touching && !bonded) return;
  Contact c;
  c.a = id;
  c.b = key_b;
  c.i = i;
  c.j = i;
  c.touching = touching;
  c.bonded = bonded;
  Vec3 f = Vec3::Zero();
  if (touching) {
    const Vec3 v(m_parcels.u()[i], m_parcels.v()[i], m_parcels.w()[i]);
    const Vec3 w(m_ox[i], m_oy[i], m_oz[i]);
    touchingForce(c, prev, pair, n, overlap, v + w.cross(r * n), dt, f);
  }
  if (bonded) f += m_setup.cohesion->force(std::max(-overlap, m_setup.cohesion->minSeparation(geom)), geom) * n;
  std::copy(f.data(), f.data() + 3, c.force);
  out.push_back(c);
}

bool DemStep::touches(const Contact* prev, double overlap, const PairProperties& pair) const {
  return overlap > 0.0 || (prev && prev->touching && overlap > m_setup.contact->breakOverlap(pair));
}

void DemStep::touchingForce(Contact& c, const Contact* prev, const PairProperties& pair, const Vec3& n,
                            double overlap, const Vec3& contact_velocity, double dt, Vec3& f) const {
  const bool was_touching = prev && prev->touching;
  if (was_touching) std::copy(prev->xi, prev->xi + 3, c.xi);
  Vec3 f_t;
  contactForce(pair, n, overlap, contact_velocity, c.xi, dt, f, f_t);
  const Vec3 torque = n.cross(f_t);  // per unit radius; the same sign for both partners
  std::copy(torque.data(), torque.data() + 3, c.torque);
  c.fresh = !was_touching;
}

std::size_t DemStep::touchingContacts() const {
  return static_cast<std::size_t>(std::count_if(m_contacts.begin(), m_contacts.end(), [](const Contact& c) {
    return c.touching && !isBoundaryKey(c.b);
  }));
}

Agglomerates DemStep::agglomerates() const {
  // Union-find over bonded particle-particle contacts, then labels numbered in the order of
  // each component's first particle (so they do not depend on which member is the root).
  const std::size_t n = m_parcels.size();
  core::UnionFind sets;
  sets.reset(n);
  for (const Contact& c : m_contacts) {
    if (!c.bonded || isBoundaryKey(c.b) || c.i >= n || c.j >= n) continue;
    sets.unite(c.i, c.j);
  }
  Agglomerates out;
  out.label.assign(n, 0);
  std::vector<std::uint32_t> dense(n, ~0u);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t root = sets.find(k);
    if (dense[root] == ~0u) {
      dense[root] = static_cast<std::uint32_t>(out.size.size());
      out.size.push_back(0);
    }
    out.label[k] = dense[root];
    ++out.size[dense[root]];
  }
  return out;
}

Eigen::Vector3d DemStep::momentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const double m = sphereMass(m_parcels.diameter()[k], m_parcels.density()[k]);
    p += m * Vec3(m_parcels.u()[k], m_parcels.v()[k], m_parcels.w()[k]);
  }
  return p;
}

double DemStep::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const double d = m_parcels.diameter()[k];
    const double m = sphereMass(d, m_parcels.density()[k]);
    const double v2 = m_parcels.u()[k] * m_parcels.u()[k] + m_parcels.v()[k] * m_parcels.v()[k] +
                      m_parcels.w()[k] * m_parcels.w()[k];
    const double w2 = m_ox[k] * m_ox[k] + m_oy[k] * m_oy[k] + m_oz[k] * m_oz[k];
    e += 0.5 * m * v2 + 0.5 * (0.1 * m * d * d) * w2;
  }
  return e;
}

template <class Self>
auto DemStep::sideFields(Self& s) {
  return std::array{std::pair{"omega_x", &s.m_ox}, std::pair{"omega_y", &s.m_oy}, std::pair{"omega_z", &s.m_oz},
                    std::pair{"force_x", &s.m_fx}, std::pair{"force_y", &s.m_fy}, std::pair{"force_z", &s.m_fz},
                    std::pair{"torque_x", &s.m_tx}, std::pair{"torque_y", &s.m_ty}, std::pair{"torque_z", &s.m_tz},
                    std::pair{"external_x", &s.m_ext_x}, std::pair{"external_y", &s.m_ext_y}};
}

void DemStep::save(hid_t group) const {
  namespace h5 = core::h5;
  m_parcels.save(h5::group(group, "parcels").id());
  const h5::Handle side = h5::group(group, "particle_state");
  for (const auto& [name, field] : sideFields(*this)) h5::writeArray(side.id(), name, *field, {field->size()}, "SI");
  // Contacts: ids and flags as counts, springs, forces and torques as n x 3 arrays.
  const std::size_t n = m_contacts.size();
  std::vector<std::uint64_t> a(n), b(n), i(n), j(n), flags(n);
  std::vector<double> xi(3 * n), force(3 * n), torque(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = m_contacts[k];
    a[k] = c.a, b[k] = c.b, i[k] = c.i, j[k] = c.j;
    flags[k] = (c.touching ? 1u : 0u) | (c.bonded ? 2u : 0u) | (c.fresh ? 4u : 0u) | (c.collided ? 8u : 0u);
    for (int d = 0; d < 3; ++d) xi[3 * k + d] = c.xi[d], force[3 * k + d] = c.force[d], torque[3 * k + d] = c.torque[d];
  }
  const h5::Handle contacts = h5::group(group, "contacts");
  for (const auto& [name, values] : {std::pair{"a", &a}, {"b", &b}, {"i", &i}, {"j", &j}, {"flags", &flags}})
    h5::writeCounts(contacts.id(), name, *values);
  h5::writeArray(contacts.id(), "spring", xi, {n, 3}, "m");
  h5::writeArray(contacts.id(), "force", force, {n, 3}, "N");
  h5::writeArray(contacts.id(), "torque", torque, {n, 3}, "N");
  const h5::Handle counters = h5::group(group, "counters");
  h5::writeCounts(counters.id(), "collisions", m_counters.collisions);
  h5::writeCounts(counters.id(), "new_bonds", m_counters.new_bonds);
  h5::writeCounts(counters.id(), "bonded_recollisions", m_counters.bonded_recollisions);
  h5::writeCounts(counters.id(), "contact_steps", m_counters.contact_steps);
  h5::writeCounts(counters.id(), "parcel_steps", m_counters.parcel_steps);
  h5::setCount(counters.id(), "total_collisions", m_counters.total_collisions);
  h5::setCount(counters.id(), "total_new_bonds", m_counters.total_new_bonds);
  h5::setCount(counters.id(), "total_bonded_recollisions", m_counters.total_bonded_recollisions);
  h5::setCount(counters.id(), "total_wall_collisions", m_counters.total_wall_collisions);
  h5::setCount(counters.id(), "total_obstacle_collisions", m_counters.total_obstacle_collisions);
  h5::setCount(counters.id(), "total_contact_steps", m_counters.total_contact_steps);
  m_balance.save(group);
  h5::setAttribute(group, "time", m_time);
  h5::setCount(group, "particle_steps", m_step);
  h5::setCount(group, "forces_valid", m_forces_valid ? 1 : 0);
}

void DemStep::restore(hid_t group) {
  namespace h5 = core::h5;
  m_parcels.restore(h5::openGroup(group, "parcels").id(), 0.5 * m_setup.grid.depth);
  const h5::Handle side = h5::openGroup(group, "particle_state");
  for (const auto& [name, field] : sideFields(*this)) *field = h5::readArray(side.id(), name).data;
  m_max_diameter = 0.0;
  for (double d : m_parcels.diameter()) m_max_diameter = std::max(m_max_diameter, d);
  const h5::Handle contacts = h5::openGroup(group, "contacts");
  const auto a = h5::readCounts(contacts.id(), "a"), b = h5::readCounts(contacts.id(), "b");
  const auto i = h5::readCounts(contacts.id(), "i"), j = h5::readCounts(contacts.id(), "j");
  const auto flags = h5::readCounts(contacts.id(), "flags");
  const auto xi = h5::readArray(contacts.id(), "spring").data, force = h5::readArray(contacts.id(), "force").data,
             torque = h5::readArray(contacts.id(), "torque").data;
  m_contacts.assign(a.size(), Contact{});
  for (std::size_t k = 0; k < a.size(); ++k) {
    Contact& c = m_contacts[k];
    c.a = a[k], c.b = b[k];
    c.i = static_cast<std::uint32_t>(i[k]), c.j = static_cast<std::uint32_t>(j[k]);
    c.touching = flags[k] & 1u, c.bonded = flags[k] & 2u, c.fresh = flags[k] & 4u, c.collided = flags[k] & 8u;
    for (int d = 0; d < 3; ++d) c.xi[d] = xi[3 * k + d], c.force[d] = force[3 * k + d], c.torque[d] = torque[3 * k + d];
  }
  const h5::Handle counters = h5::openGroup(group, "counters");
  if (!h5::exists(counters.id(), "new_bonds")) {
    // Nor do its contacts say which pairs had touched (Contact::collided): both are needed.
    throw std::runtime_error(
        "checkpoint written before new bonds and re-collisions of bonded pairs were counted apart "
        "(issue #18 item 6): its counters cannot be continued; continue it with the riser that "
        "wrote it, or start again");
  }
  m_counters.collisions = h5::readCounts(counters.id(), "collisions");
  m_counters.new_bonds = h5::readCounts(counters.id(), "new_bonds");
  m_counters.bonded_recollisions = h5::readCounts(counters.id(), "bonded_recollisions");
  m_counters.contact_steps = h5::readCounts(counters.id(), "contact_steps");
  m_counters.parcel_steps = h5::readCounts(counters.id(), "parcel_steps");
  if (m_counters.collisions.size() != m_setup.grid.cells())
    throw std::runtime_error("checkpoint of another grid (DEM counters)");
  m_counters.total_collisions = h5::countAttribute(counters.id(), "total_collisions");
  m_counters.total_new_bonds = h5::countAttribute(counters.id(), "total_new_bonds");
  m_counters.total_bonded_recollisions = h5::countAttribute(counters.id(), "total_bonded_recollisions");
  m_counters.total_wall_collisions = h5::countAttribute(counters.id(), "total_wall_collisions");
  // Written since obstacles had DEM contacts (issue #22); before, a run had none.
  m_counters.total_obstacle_collisions = h5::hasAttribute(counters.id(), ".", "total_obstacle_collisions")
                                             ? h5::countAttribute(counters.id(), "total_obstacle_collisions")
                                             : 0;
  m_counters.total_contact_steps = h5::countAttribute(counters.id(), "total_contact_steps");
  m_balance = particles::ParcelBalance::restore(group);
  m_time = h5::numberAttribute(group, ".", "time");
  m_step = h5::countAttribute(group, "particle_steps");
  m_forces_valid = h5::countAttribute(group, "forces_valid") == 1;
}
}  // namespace riser::dem
