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
  // One layer (depth <= d): centres on the mid-plane, in-plane normals (a 2D disk gas for
  // collisions, docs/dem.md); deeper: centres move in z between the front and back faces.
  m_planar = particles::oneLayer(m_setup.grid, m_setup.reference_diameter);
  const core::Grid& g = m_setup.grid;
  m_box = {g.width, g.height, g.depth, px, py, !m_planar && m_setup.sides.periodicZ()};
  if (m_setup.shear_rate != 0.0) {
    if (!px || !py) throw std::invalid_argument("DemStep: Lees-Edwards shear needs periodic x and y sides");
    m_shear.emplace(m_setup.shear_rate, g.width, g.height);
    m_box.shear = &*m_shear;
  }
  const core::Boundaries& b = m_setup.sides;
  m_has_walls = b.left.kind == core::BoundaryKind::Wall || b.right.kind == core::BoundaryKind::Wall ||
                b.bottom.kind == core::BoundaryKind::Wall || b.top.kind == core::BoundaryKind::Wall ||
                (!m_planar && b.front_back.kind == core::BoundaryKind::Wall) ||
                m_obstacles.size() > 0;  // the bodies of geometry.obstacles are walls too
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
  if (m_planar) {
    s.z = 0.5 * m_setup.grid.depth;     // one layer: on the mid-plane
  } else if (!(s.z >= 0.0 && s.z <= m_setup.grid.depth)) {
    throw std::invalid_argument("DemStep::add: z = " + std::to_string(s.z) + " m outside the slab [0, " +
                                std::to_string(m_setup.grid.depth) + "] m");
  }
  const std::size_t k = m_parcels.add(s);
  m_ox.push_back(particle.omega_x);
  m_oy.push_back(particle.omega_y);
  m_oz.push_back(particle.omega_z);
  for (auto* f : {&m_fx, &m_fy, &m_fz, &m_tx, &m_ty, &m_tz, &m_ext_x, &m_ext_y}) f->push_back(0.0);
  m_max_diameter = std::max(m_max_diameter, s.diameter);
  m_forces_valid = false;
  m_list.invalidate();  // new index, maybe a larger diameter
  m_sparse = false;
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
  kickDrift(0.5 * dt, dt);
  removeLeaving();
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

/// Half-kick of particle k with force (fx, fy) + its external force and fz, and its torques:
/// v += F dt/2m, omega += T dt/2I with I = (2/5) m R^2.
struct Kick {
  std::span<double> u, v, w, ox, oy, oz;
  std::span<const double> d, rho, ext_x, ext_y, fx, fy, fz, tx, ty, tz;
  double half_dt;
  void full(std::size_t k) const {
    const double m = sphereMass(d[k], rho[k]);
    const double inv_m = half_dt / m, inv_i = half_dt / (0.1 * m * d[k] * d[k]);
    u[k] += (fx[k] + ext_x[k]) * inv_m;
    v[k] += (fy[k] + ext_y[k]) * inv_m;
    w[k] += fz[k] * inv_m;
    ox[k] += tx[k] * inv_i;
    oy[k] += ty[k] * inv_i;
    oz[k] += tz[k] * inv_i;
  }
  /// A particle without contact forces: its force is m g exactly (the value computeForces
  /// writes), so this is full() with the zero terms left out (the same bits, but for the
  /// sign of a zero), and reads neither the force nor the torque arrays.
  void gravityOnly(std::size_t k, double gx, double gy) const {
    const double m = sphereMass(d[k], rho[k]);
    const double inv_m = half_dt / m;
    u[k] += (m * gx + ext_x[k]) * inv_m;
    v[k] += (m * gy + ext_y[k]) * inv_m;
  }
};

Kick DemStep::kicker(double half_dt) {
  return {m_parcels.u(), m_parcels.v(), m_parcels.w(), m_ox, m_oy, m_oz,
          m_parcels.diameter(), m_parcels.density(), m_ext_x, m_ext_y, m_fx, m_fy, m_fz, m_tx, m_ty, m_tz, half_dt};
}

void DemStep::kick(double half_dt) {
  // Reads forces/torques and the external force, writes velocities and angular velocities.
  // The external force is held constant over the step (both half-kicks use the value set
  // before it), so its impulse is exactly F_ext dt: the drag the caller deposits in the gas
  // is the drag the particles received. Sparse (m_sparse): only the particles in m_touched
  // carry contact forces; the others feel m g + F_ext.
  const Kick kicks = kicker(half_dt);
  const double gx = m_setup.gravity.x(), gy = m_setup.gravity.y();
  const std::size_t n = m_parcels.size();
  if (!m_sparse) {
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) kicks.full(k);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k)
    if (!m_loaded[k]) kicks.gravityOnly(k, gx, gy);
  for (std::uint32_t k : m_touched) kicks.full(k);
}

void DemStep::kickDrift(double half_dt, double dt) {
  // The first half-kick (as kick()), the drift and the periodic wrap in one pass over the
  // particles (each particle's arithmetic in the same order as separate passes, so the same
  // bits, with less memory traffic); also the largest speed, for the neighbour list's
  // displacement bound. Writes velocities, spins, positions.
  const Kick kicks = kicker(half_dt);
  const double gx = m_setup.gravity.x(), gy = m_setup.gravity.y();
  auto u = m_parcels.u(), v = m_parcels.v(), w = m_parcels.w();
  auto x = m_parcels.x(), y = m_parcels.y(), z = m_parcels.z();
  const bool move_z = !m_planar;  // one layer: z stays on the mid-plane, w only spins and slides
  const bool px = m_setup.sides.periodicX(), pz = m_box.periodic_z;
  const bool py = m_setup.sides.periodicY() && !m_shear;  // sheared: the images' wrap below
  const double lx = m_box.width, ly = m_box.height, lz = m_box.depth;
  // Into [0, L): only a particle outside is touched (x - L floor(x/L), as before the fusion).
  auto wrap = [](double& q, double length) {
    if (q < 0.0 || q >= length) q -= length * std::floor(q / length);
  };
  if (m_sparse)
    for (std::uint32_t k : m_touched) kicks.full(k);  // before their drift below
  const bool sparse = m_sparse;
  double v2_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : v2_max)
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    if (!sparse) {
      kicks.full(k);
    } else if (!m_loaded[k]) {
      kicks.gravityOnly(k, gx, gy);
    }
    x[k] += u[k] * dt;
    y[k] += v[k] * dt;
    if (move_z) z[k] += w[k] * dt;
    v2_max = std::max(v2_max, u[k] * u[k] + v[k] * v[k] + (move_z ? w[k] * w[k] : 0.0));
    if (px) wrap(x[k], lx);
    if (py) wrap(y[k], ly);
    if (pz) wrap(z[k], lz);
  }
  m_moved += std::sqrt(v2_max) * dt;  // no particle moved further since the list was built
  if (m_shear) {  // the images at the end of the step, then the crossings of the y faces
    m_shear->advance(dt);
    const particles::LeesEdwardsCrossings crossed = m_shear->wrap(x, y, u);
    m_crossings.up += crossed.up;
    m_crossings.down += crossed.down;
    // A pair across the faces also closes by the images' slide: gamma L_y dt per step, half
    // of it on each partner's share of the skin (NeighbourList.hpp).
    m_moved += 0.5 * std::abs(m_shear->imageVelocity()) * dt;
  }
}

void DemStep::removeLeaving() {
  const core::Grid& g = m_setup.grid;
  const core::Boundaries& s = m_setup.sides;
  auto open = [](const core::Boundary& b) {
    return b.kind == core::BoundaryKind::Inlet || b.kind == core::BoundaryKind::Outlet;
  };
  // Walls are soft (contact law), periodic sides wrap (kickDrift); only open sides (inlet/
  // outlet) let particles out.
  const bool open_bottom = open(s.bottom), open_top = open(s.top);
  if (!open_bottom && !open_top) return;
  const auto y = m_parcels.y();
  m_remove.assign(m_parcels.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < m_parcels.size(); ++k) {
    const bool out_bottom = y[k] < 0.0 && open_bottom;
    const bool out_top = y[k] >= g.height && open_top;
    if (out_bottom || out_top) {
      m_remove[k] = 1;
      any = true;
      const double mass = sphereMass(m_parcels.diameter()[k], m_parcels.density()[k]);
      (out_top ? m_balance.exited_top : m_balance.exited_bottom) += 1;
      m_balance.mass_out += mass;
    }
  }
  if (!any) return;
  m_list.invalidate();  // indices shift
  m_sparse = false;
  m_parcels.removeFlagged(
      m_remove, {&m_ox, &m_oy, &m_oz, &m_fx, &m_fy, &m_fz, &m_tx, &m_ty, &m_tz, &m_ext_x, &m_ext_y});
}

void DemStep::resetForces() {
  // Forces back to m g and torques to 0: of every particle after an add, removal or restore
  // (!m_sparse), else only of those that carried contact forces (m_touched): at low solids
  // fraction a few per cent, which is what makes the kicks sparse.
  const auto d = m_parcels.diameter(), rho = m_parcels.density();
  auto reset = [&](std::size_t k) {
    const double m = sphereMass(d[k], rho[k]);
    m_fx[k] = m * m_setup.gravity.x();
    m_fy[k] = m * m_setup.gravity.y();
    m_fz[k] = m_tx[k] = m_ty[k] = m_tz[k] = 0.0;
    m_loaded[k] = 0;
  };
  const std::size_t n = m_parcels.size();
  if (m_sparse) {
    for (std::uint32_t k : m_touched) reset(k);
  } else {
    m_loaded.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) reset(k);
  }
  m_touched.clear();
}

void DemStep::updateNeighbours() {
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
  if (m_list.needsBuild(m_moved)) {
    const NeighbourList::View view{m_parcels.x(), m_parcels.y(), m_parcels.z(), m_parcels.diameter()};
    m_list.build(m_box, view, m_range_extra, m_setup.dem.skin * m_max_diameter, m_setup.dem.cell_size);
    m_moved = 0.0;
  }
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
  resetForces();
  updateNeighbours();
  const core::Grid& g = m_setup.grid;
  for (std::size_t k = 0; k < n && count; ++k)
    ++m_counters.parcel_steps[g.index(g.column(m_parcels.x()[k]), g.row(m_parcels.y()[k]))];
  m_thread_contacts.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& list : m_thread_contacts) list.clear();
  const std::span<const NeighbourPair> pairs = m_list.pairs();
  const std::size_t n_pairs = pairs.size();
  // Reads positions, velocities and m_contacts; writes only this thread's contact list.
#pragma omp parallel
  {
    std::vector<Contact>& out = m_thread_contacts[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static) nowait
    for (std::size_t k = 0; k < n_pairs; ++k) pairContact(pairs[k].i, pairs[k].j, dt, out);
    if (m_has_walls) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) wallContacts(static_cast<std::uint32_t>(i), dt, out);
    }
  }
  m_next.clear();
  for (const auto& list : m_thread_contacts) m_next.insert(m_next.end(), list.begin(), list.end());
  std::sort(m_next.begin(), m_next.end(), [](const Contact& l, const Contact& r) { return keyLess(l, r.a, r.b); });
  applyContacts(count);
  m_contacts.swap(m_next);
  m_forces_valid = true;
  m_sparse = true;  // m_touched lists every particle with contact forces
}

void DemStep::applyContacts(bool count) {
  // Serial over the sorted contacts: each particle's sum runs in (id_lo, id_hi) order.
  const core::Grid& grid = m_setup.grid;
  const auto d = m_parcels.diameter();
  auto load = [this](std::uint32_t k) {
    if (m_loaded[k]) return;
    m_loaded[k] = 1;
    m_touched.push_back(k);
  };
  for (const Contact& c : m_next) {
    const std::uint32_t i = c.i;
    const double r_i = 0.5 * d[i];
    load(i);
    m_fx[i] += c.force[0], m_fy[i] += c.force[1], m_fz[i] += c.force[2];
    m_tx[i] += r_i * c.torque[0], m_ty[i] += r_i * c.torque[1], m_tz[i] += r_i * c.torque[2];
    if (isBoundaryKey(c.b)) {
      if (count && c.fresh) ++(c.b >= WALL_KEY ? m_counters.total_wall_collisions : m_counters.total_obstacle_collisions);
      continue;
    }
    const std::uint32_t j = c.j;
    const double r_j = 0.5 * d[j];
    load(j);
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
  const auto x = m_parcels.x(), y = m_parcels.y(), z = m_parcels.z();  // z: 0 apart exactly in a monolayer
  const Separation sep = separation(m_box, x[i], y[i], z[i], x[j], y[j], z[j]);
  const double dx = sep.dx, dy = sep.dy, dz = sep.dz;
  const double r_i = 0.5 * m_parcels.diameter()[i], r_j = 0.5 * m_parcels.diameter()[j];
  const double reach = r_i + r_j + m_range_extra;
  const double dist2 = dx * dx + dy * dy + dz * dz;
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
  const Vec3 n(dx / dist, dy / dist, dz / dist);  // from i to j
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
    const Vec3 vj(m_parcels.u()[j] + sep.du, m_parcels.v()[j], m_parcels.w()[j]);  // of j's image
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
  for (std::size_t k = 0; k < m_obstacles.size(); ++k) {  // each body is a wall of its own key, through the depth
    const ObstacleTouch t = m_obstacles.touch(k, x, y, r);
    wallContact(i, OBSTACLE_KEY + k, t.overlap, t.normal, dt, out);
  }
  // The front and back faces act once the centres move in z (a monolayer never reaches them).
  if (m_planar || s.front_back.kind != core::BoundaryKind::Wall) return;
  const double z = m_parcels.z()[i];
  wallContact(i, WALL_KEY + 4, r - z, Vec3(0, 0, -1), dt, out);
  wallContact(i, WALL_KEY + 5, r - (g.depth - z), Vec3(0, 0, 1), dt, out);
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

Eigen::Matrix3d DemStep::contactVirial() const {
  const auto x = m_parcels.x(), y = m_parcels.y(), z = m_parcels.z();
  Eigen::Matrix3d w = Eigen::Matrix3d::Zero();
  for (const Contact& c : m_contacts) {
    if (isBoundaryKey(c.b)) continue;
    const Separation s = separation(m_box, x[c.i], y[c.i], z[c.i], x[c.j], y[c.j], z[c.j]);  // r_b - r_a
    w -= Vec3(s.dx, s.dy, s.dz) * Vec3(c.force[0], c.force[1], c.force[2]).transpose();
  }
  return w;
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

}  // namespace riser::dem
