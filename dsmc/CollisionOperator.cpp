#include "dsmc/CollisionOperator.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Config.hpp"
#include "core/Constants.hpp"
#include "core/Hdf5.hpp"
#include "core/Simd.hpp"
#include "dsmc/BodyTable.hpp"

namespace riser::dsmc {

// --- parameters ---------------------------------------------------------------------

CollisionParams CollisionParams::fromYaml(const core::Node& node) {
  CollisionParams p;
  const auto sub = node.numbers("subcells", {2.0, 2.0}, core::Range::closed(1, 64),
                                "DSMC sub-cells per gas cell [across, along] or [across, along, through the "
                                "depth]; partners are sampled within a sub-cell");
  const bool integers = std::ranges::all_of(sub, [](double s) { return s == std::floor(s); });
  if ((sub.size() != 2 && sub.size() != 3) || !integers)
    node.fail("subcells", "expected two or three integers [sx, sy] or [sx, sy, sz]");
  p.subcells_x = static_cast<int>(sub[0]);
  p.subcells_y = static_cast<int>(sub[1]);
  p.subcells_z = sub.size() == 3 ? static_cast<int>(sub[2]) : 1;  // [sx, sy]: one layer
  p.enskog =
      node.flag("enskog", false, "multiply the collision rate by the Carnahan-Starling g0 of the gas cell");
  p.warn_probability = node.number("warn_probability", 0.1, core::Range::positive(),
                                   "warn when a parcel's collision probability in one step exceeds this");
  p.warn_candidates = node.number("warn_candidates", 0.5, core::Range::positive(),
                                  "warn when NTC candidates per parcel in one step exceed this");
  return p;
}

void CollisionCounters::resize(std::size_t cells) {
  for (auto* v : {&collisions, &sticking, &new_bonds, &bonded_recollisions, &parcel_steps})
    v->assign(cells, 0);
}

void CollisionCounters::reset() {
  for (auto* v : {&collisions, &sticking, &new_bonds, &bonded_recollisions, &parcel_steps})
    std::fill(v->begin(), v->end(), 0);
}

// Carnahan & Starling (1969), the contact value used with seed 000 Eq. (19).
double carnahanStarling(double phi) { return (1.0 - 0.5 * phi) / ((1.0 - phi) * (1.0 - phi) * (1.0 - phi)); }

// --- one sub-cell ---------------------------------------------------------------------

SubcellCollider::SubcellCollider(particles::Parcels& parcels, std::size_t begin, std::size_t count,
                                 double kernel_per_weight, const agglomeration::CollisionRule& rule,
                                 std::uint64_t seed, std::uint64_t step, std::uint64_t bin,
                                 std::vector<CollisionEvent>* events, const StepBounds& bounds,
                                 const BodyTable* bodies)
    : m_u(parcels.u().data() + begin),
      m_v(parcels.v().data() + begin),
      m_w(parcels.w().data() + begin),
      m_y(parcels.y().data() + begin),
      m_d(parcels.diameter().data() + begin),
      m_rho(parcels.density().data() + begin),
      m_weight(parcels.weight().data() + begin),
      m_id(parcels.id().data() + begin),
      m_begin(begin),
      m_events(events),
      m_count(count),
      m_kernel_per_weight(kernel_per_weight),
      m_speed_bound(bounds.speed),
      m_load_limit(bounds.load_limit),
      m_rule(rule),
      m_pairs(seed, core::Stream::CollisionPairs, step, bin),
      m_acceptance(seed, core::Stream::CollisionAcceptance, step, bin),
      m_geometry(seed, core::Stream::CollisionGeometry, step, bin) {
  if (bodies != nullptr && !bodies->empty()) {
    const std::uint32_t* body = bodies->bodyOf().data() + begin;
    bool any = false;
    for (std::size_t k = 0; k < m_count; ++k) any |= body[k] != BodyTable::NONE;
    if (any) {  // else the sub-cell is one of single parcels only: the plain path
      m_body = body;
      m_bodies = bodies;
    }
  }
  if (parcels.uniformProperties() && m_body == nullptr) {  // a monodisperse phase: no pass needed
    // From parcel 0, which stays in cache (this sub-cell's own entries would be a miss).
    m_max_weight = parcels.weight()[0];
    m_max_diameter = parcels.diameter()[0];
    return;
  }
  double wmax = 0.0, dmax = 0.0;  // max is exact in any order, so the loop may vectorise
#pragma omp simd reduction(max : wmax, dmax)
  for (std::size_t k = 0; k < m_count; ++k) {
    wmax = m_weight[k] > wmax ? m_weight[k] : wmax;
    dmax = m_d[k] > dmax ? m_d[k] : dmax;
  }
  m_max_weight = wmax;
  m_max_diameter = m_body == nullptr ? dmax : majorantDiameter();
}

double SubcellCollider::relativeSpeed(std::size_t a, std::size_t b) const {
  const double gu = m_u[a] - m_u[b], gv = m_v[a] - m_v[b], gw = m_w[a] - m_w[b];
  return std::sqrt(gu * gu + gv * gv + gw * gw);
}

double SubcellCollider::maxRelativeSpeed() const {
  // The mean in four fixed partial sums (lanes k mod 4): the same order on every thread and
  // machine, and four independent chains instead of one (it need not be the exact mean:
  // any centre gives a valid bound).
  constexpr std::size_t L = 4;
  double su[L] = {}, sv[L] = {}, sw[L] = {};
  std::size_t k = 0;
  for (; k + L <= m_count; k += L) {
    for (std::size_t l = 0; l < L; ++l) {
      su[l] += m_u[k + l];
      sv[l] += m_v[k + l];
      sw[l] += m_w[k + l];
    }
  }
  for (std::size_t l = 0; k < m_count; ++k, ++l) {
    su[l] += m_u[k];
    sv[l] += m_v[k];
    sw[l] += m_w[k];
  }
  const double inv = 1.0 / static_cast<double>(m_count);
  const double mu = ((su[0] + su[1]) + (su[2] + su[3])) * inv;
  const double mv = ((sv[0] + sv[1]) + (sv[2] + sv[3])) * inv;
  const double mw = ((sw[0] + sw[1]) + (sw[2] + sw[3])) * inv;
  double c2 = 0.0;
#pragma omp simd reduction(max : c2)
  for (std::size_t k = 0; k < m_count; ++k) {
    const double du = m_u[k] - mu, dv = m_v[k] - mv, dw = m_w[k] - mw, q = du * du + dv * dv + dw * dw;
    c2 = q > c2 ? q : c2;
  }
  // |v_a - v_b| <= |v_a - m| + |v_b - m| <= 2 max|v_k - m|; the 1e-12 guards round-off.
  return 2.0 * std::sqrt(c2) * (1.0 + 1e-12);
}

double SubcellCollider::crossSection(std::size_t a, std::size_t b) const {
  if (m_body != nullptr) return bodyCrossSection(a, b);
  const double r = 0.5 * (m_d[a] + m_d[b]);
  return core::PI * r * r;
}

// A body of n members meets an outsider through n member pairs of one relative speed (the
// members move as one), so each pair carries sigma_AB / (n_A n_B) and the entities' total is
// the fractal pi ((d_A + d_B)/2)^2 (docs/dsmc.md, "Rigid bodies").
double SubcellCollider::bodyCrossSection(std::size_t a, std::size_t b) const {
  const std::uint32_t A = m_body[a], B = m_body[b];
  if (A != BodyTable::NONE && A == B) return 0.0;  // one body moves as one: its members never meet
  double d_a = m_d[a], n_a = 1.0, d_b = m_d[b], n_b = 1.0;
  if (A != BodyTable::NONE) {
    d_a = m_bodies->body(A).diameter;
    n_a = m_bodies->body(A).count;
  }
  if (B != BodyTable::NONE) {
    d_b = m_bodies->body(B).diameter;
    n_b = m_bodies->body(B).count;
  }
  const double r = 0.5 * (d_a + d_b);
  return core::PI * r * r / (n_a * n_b);
}

// pi ((d_A + d_B)/2)^2 / (n_A n_B) <= pi ((s_A + s_B)/2)^2 <= pi max(s)^2 with s = d_body/sqrt(n),
// because (d_A + d_B)/sqrt(n_A n_B) = s_A/sqrt(n_B) + s_B/sqrt(n_A) <= s_A + s_B (n >= 1).
double SubcellCollider::majorantDiameter() const {
  double s = 0.0;
  for (std::size_t k = 0; k < m_count; ++k)
    s = std::max(s, m_body[k] == BodyTable::NONE ? m_d[k] : m_bodies->body(m_body[k]).bound_diameter);
  return s;
}

double SubcellCollider::entityMass(std::size_t k) const {
  if (m_body != nullptr && m_body[k] != BodyTable::NONE) return m_bodies->body(m_body[k]).mass;
  return core::sphereMass(m_d[k], m_rho[k]);
}

void SubcellCollider::setVelocity(std::size_t k, const Eigen::Vector3d& before,
                                  const Eigen::Vector3d& after) {
  if (m_body == nullptr || m_body[k] == BodyTable::NONE) {
    m_u[k] = after.x();
    m_v[k] = after.y();
    m_w[k] = after.z();
    return;
  }
  // The body is rigid and carries no spin (the impulse acts through its centre of mass), so
  // every member takes the same change: sum_k m_k dv = M_1 dv, the rule's impulse. All members
  // are in this sub-cell (BodyTable).
  const Eigen::Vector3d dv = after - before;
  for (const std::uint32_t member : m_bodies->members(m_bodies->body(m_body[k]))) {
    const std::size_t j = member - m_begin;
    m_u[j] += dv.x();
    m_v[j] += dv.y();
    m_w[j] += dv.z();
  }
}

double SubcellCollider::maxCrossSection() const { return core::PI * m_max_diameter * m_max_diameter; }

double SubcellCollider::kernel(std::size_t a, std::size_t b) const {
  return 0.5 * (m_weight[a] + m_weight[b]) * m_kernel_per_weight;
}

void SubcellCollider::collide(std::size_t a, std::size_t b) {
  const Eigen::Vector3d va(m_u[a], m_v[a], m_w[a]), vb(m_u[b], m_v[b], m_w[b]);
  const Eigen::Vector3d g = va - vb;
  const double g_norm = g.norm();
  if (g_norm <= 0.0) return;
  const Eigen::Vector3d g_hat = g / g_norm;
  // Orthonormal pair (e1, e2) across g.
  const Eigen::Vector3d helper =
      std::abs(g_hat.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = g_hat.cross(helper).normalized();
  const Eigen::Vector3d e2 = g_hat.cross(e1);
  // Impact parameter uniform on the disc of radius (d_a + d_b)/2 seen along g: b^2/R^2 is
  // uniform, sin(chi) = b/R, so the contact normal has density ~ cos(chi) = n.g_hat on the
  // hemisphere facing g (hard-sphere collision kernel), not isotropic.
  const double b2 = m_geometry.uniform();
  const double phi = 2.0 * core::PI * m_geometry.uniform();
  const double sin_chi = std::sqrt(b2), cos_chi = std::sqrt(1.0 - b2);
  const Eigen::Vector3d normal = cos_chi * g_hat + sin_chi * (std::cos(phi) * e1 + std::sin(phi) * e2);

  agglomeration::CollisionPair pair;
  pair.v_i = va;
  pair.v_j = vb;
  pair.normal = normal;  // from a towards b: (v_a - v_b).n = |g| cos(chi) > 0
  pair.d_i = m_d[a];
  pair.d_j = m_d[b];
  pair.m_i = entityMass(a);
  pair.m_j = entityMass(b);
  if (m_body != nullptr && (m_body[a] != BodyTable::NONE || m_body[b] != BodyTable::NONE)) {
    const double m_a = core::sphereMass(m_d[a], m_rho[a]), m_b = core::sphereMass(m_d[b], m_rho[b]);
    pair.contact_reduced_mass = m_a * m_b / (m_a + m_b);  // for rules with a mass-dependent v_cr
  }
  const auto outcome = m_rule.collide(pair);
  // Collisional transfer of x-momentum across y: the impulse on a (W replicas) carried over
  // the pair's separation y_a - y_b, the virial of P_xy (docs/dsmc.md, Eq. S7).
  if (m_collect_virial) m_virial_xy += m_weight[a] * pair.m_i * (pair.v_i.x() - va.x()) * (m_y[a] - m_y[b]);
  setVelocity(a, va, pair.v_i);
  setVelocity(b, vb, pair.v_j);
  ++m_collisions;
  const bool agglomerated = outcome == agglomeration::Outcome::Agglomerate;
  if (agglomerated) ++m_sticking;
  if (m_events) m_events->push_back({m_id[a], m_id[b], agglomerated});
}

// --- the loop -------------------------------------------------------------------------

CollisionOperator::CollisionOperator(const core::Grid& grid, const CollisionParams& params,
                                     std::unique_ptr<CollisionScheme> scheme,
                                     const agglomeration::CollisionRule& rule)
    : m_grid(&grid), m_params(params), m_scheme(std::move(scheme)), m_rule(rule) {
  m_counters.resize(grid.cells());
}

void CollisionOperator::collectShearVirial(bool on) {
  m_collect_virial = on;
  m_cell_virial.assign(on ? m_grid->cells() : 0, 0.0);
}

void CollisionOperator::collide(particles::Parcels& parcels, double dt, std::uint64_t seed,
                                std::uint64_t step, const BodyTable* bodies) {
  // The pair kernel and the velocity update treat both parcels as W replicas of one pair:
  // with W_a != W_b the update changes the total momentum by (W_a - W_b) m_a dv_a. Every
  // path that adds parcels uses particles.real_per_parcel, so unequal weights mean a caller
  // mixed them (or a restart changed the weight, which DsmcStep::restore rejects first).
  if (!parcels.uniformWeight()) {
    throw std::invalid_argument(
        "DSMC collisions need parcels of equal weight (particles.real_per_parcel): the pair update conserves "
        "momentum only when both parcels stand for the same number of real particles");
  }
  if (bodies != nullptr && bodies->bodyOf().size() != parcels.size())
    throw std::logic_error("CollisionOperator: the body table was built for another set of parcels");
  const particles::Binning bins = binning();
  const std::size_t n_cells = m_grid->cells();
  const std::size_t n_sub = static_cast<std::size_t>(bins.subcellsPerCell());
  const double v_sub = bins.subcellVolume(), v_cell = m_grid->cellVolume();
  double max_load = 0.0;
  std::uint64_t step_collisions = 0, step_sticking = 0, over_bound = 0;
  double missed_events = 0.0;  // diagnostic only: its summation order may vary with threads
  const auto* weight = parcels.weight().data();
  const auto* diameter = parcels.diameter().data();
  const SubcellCollider::StepBounds bounds{speedBound(parcels), loadLimit()};
  // Reads/writes the velocities of each cell's own parcels only; counters of cell c are
  // written by the thread that owns c. No allocation.
  if (m_log_events) {
    m_events.resize(n_cells);
    for (auto& e : m_events) e.clear();  // keeps the capacity: no allocation once warm
  }
  // Each thread takes its own cells (Parcels::cellRange), the same every stage.
#pragma omp parallel reduction(max : max_load) \
    reduction(+ : step_collisions, step_sticking, over_bound, missed_events)
  {
    const auto [first, last] = parcels.cellRange(omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t c = first; c < last; ++c) {
      const std::size_t begin = parcels.cellStart(c), count = parcels.cellCount(c);
      m_counters.parcel_steps[c] += count;
      if (m_collect_virial) m_cell_virial[c] = 0.0;
      if (count < 2) continue;
      double g0 = 1.0;
      if (m_params.enskog) {
        double solids = 0.0;  // real solid volume in the cell
        for (std::size_t k = begin; k < begin + count; ++k)
          solids += core::sphereVolume(diameter[k], weight[k]);
        g0 = carnahanStarling(std::min(solids / v_cell, 0.6));
      }
      std::uint64_t cell_collisions = 0, cell_sticking = 0;
      double cell_virial = 0.0;
      for (std::size_t s = 0; s < n_sub; ++s) {
        const std::size_t bin = c * n_sub + s;
        const std::size_t b0 = parcels.binStart(bin), n = parcels.binStart(bin + 1) - b0;
        if (n < 2) continue;
        SubcellCollider sub(parcels, b0, n, g0 * dt / v_sub, m_rule, seed, step, bin,
                            m_log_events ? &m_events[c] : nullptr, bounds, bodies);
        sub.m_collect_virial = m_collect_virial;
        m_scheme->collideSubcell(sub);
        cell_virial += sub.m_virial_xy;
        cell_collisions += sub.m_collisions;
        cell_sticking += sub.m_sticking;
        max_load = std::max(max_load, sub.m_max_load);
        over_bound += sub.m_over_bound;
        missed_events += sub.m_missed_events;
      }
      if (m_collect_virial) m_cell_virial[c] = cell_virial;
      // Written only when there is something to add: with threads, a cache line of counters
      // written by one core and then another costs a transfer each time.
      if (cell_collisions > 0) {
        m_counters.collisions[c] += cell_collisions;
        m_counters.sticking[c] += cell_sticking;
        step_collisions += cell_collisions;
        step_sticking += cell_sticking;
      }
    }
  }
  m_counters.total_collisions += step_collisions;
  m_counters.total_sticking += step_sticking;
  // Summed in cell order after the parallel loop: the same total for any thread count.
  for (const double c : m_cell_virial) m_virial_xy += c;
  m_bound_excess.candidates += over_bound;
  m_bound_excess.missed_events += missed_events;
  warnIfOverloaded(max_load, step);
}

void CollisionOperator::countBondChanges(std::size_t cell, std::uint64_t new_bonds,
                                         std::uint64_t bonded_recollisions) {
  m_counters.new_bonds[cell] += new_bonds;
  m_counters.bonded_recollisions[cell] += bonded_recollisions;
  m_counters.total_new_bonds += new_bonds;
  m_counters.total_bonded_recollisions += bonded_recollisions;
}

double CollisionOperator::loadLimit() const {
  return m_scheme->loadMeasure() == LoadMeasure::Candidates ? m_params.warn_candidates
                                                            : m_params.warn_probability;
}

RISER_SIMD_CLONES_WIDE double CollisionOperator::speedBound(const particles::Parcels& parcels) {
  const double* u = parcels.u().data();
  const double* v = parcels.v().data();
  const double* w = parcels.w().data();
  const auto n = static_cast<long>(parcels.size());
  double s2 = 0.0;  // max is exact in any order: threads and lanes give the same value
#pragma omp parallel for simd schedule(static) reduction(max : s2)
  for (long k = 0; k < n; ++k) {
    const double q = u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
    s2 = q > s2 ? q : s2;
  }
  // 2 max|v - m| <= 4 max|v|; the margin covers the round-off of both sides (~1e-15).
  return 4.0 * std::sqrt(s2) * (1.0 + 1e-9);
}

void CollisionOperator::warnIfOverloaded(double max_load, std::uint64_t step) {
  const double limit = loadLimit();
  if (max_load <= limit) return;
  // First time, then every 1000th offending step: a warning per step would drown the log.
  if (m_warned_steps++ % 1000 == 0)
    spdlog::warn(
        "DSMC step {}: {} reached {:.3g} > {:.3g}; reduce particles.time_step or refine sub-cells "
        "({} offending steps so far)",
        step, m_scheme->loadName(), max_load, limit, m_warned_steps);
}

// Checkpoint names: `agglomerating` is the sticking count, under the name it had before new
// bonds and re-collisions of bonded pairs were counted apart (issue #18 item 6).
void CollisionCounters::save(hid_t group) const {
  core::h5::writeCounts(group, "collisions", collisions);
  core::h5::writeCounts(group, "agglomerating", sticking);
  core::h5::writeCounts(group, "new_bonds", new_bonds);
  core::h5::writeCounts(group, "bonded_recollisions", bonded_recollisions);
  core::h5::writeCounts(group, "parcel_steps", parcel_steps);
  core::h5::setCount(group, "total_collisions", total_collisions);
  core::h5::setCount(group, "total_agglomerating", total_sticking);
  core::h5::setCount(group, "total_new_bonds", total_new_bonds);
  core::h5::setCount(group, "total_bonded_recollisions", total_bonded_recollisions);
}

CollisionCounters CollisionCounters::restore(hid_t group, std::size_t cells) {
  if (!core::h5::exists(group, "new_bonds")) {
    throw std::runtime_error(
        "checkpoint written before new bonds and re-collisions of bonded pairs were counted apart "
        "(issue #18 item 6): its counters cannot be continued; continue it with the riser that "
        "wrote it, or start again");
  }
  CollisionCounters c;
  c.collisions = core::h5::readCounts(group, "collisions");
  c.sticking = core::h5::readCounts(group, "agglomerating");
  c.new_bonds = core::h5::readCounts(group, "new_bonds");
  c.bonded_recollisions = core::h5::readCounts(group, "bonded_recollisions");
  c.parcel_steps = core::h5::readCounts(group, "parcel_steps");
  c.total_collisions = core::h5::countAttribute(group, "total_collisions");
  c.total_sticking = core::h5::countAttribute(group, "total_agglomerating");
  c.total_new_bonds = core::h5::countAttribute(group, "total_new_bonds");
  c.total_bonded_recollisions = core::h5::countAttribute(group, "total_bonded_recollisions");
  if (c.collisions.size() != cells) throw std::runtime_error("checkpoint of another grid (collision counters)");
  return c;
}
}  // namespace riser::dsmc
