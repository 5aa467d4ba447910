#include "particles/ParticleBoundaries.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "core/Constants.hpp"
#include "core/Hdf5.hpp"
#include "core/Random.hpp"
#include "core/Simd.hpp"

namespace riser::particles {
namespace {

using core::BoundaryKind;

/// Draws of a position clear of the obstacles before giving up: the bodies keep two cells
/// clear of every side (core::readObstacles), so a draw fails with a probability below the
/// bodies' share of the domain or the inlet band, and 1000 failures in a row mean no room.
constexpr int MAX_PLACEMENT_ATTEMPTS = 1000;

/// Wraps a coordinate into [0, length); false if it crossed more than one period (it is
/// then left as is: the caller throws, outside the parallel loop).
bool wrap(double& s, double length) {
  double w = s;
  if (w < 0.0) w += length;
  else if (w >= length) w -= length;
  if (w == length) w = 0.0;  // round-off of s + length
  if (!(w >= 0.0 && w < length)) return false;
  s = w;
  return true;
}

/// Seed 000 Eq. (17) on the normal component: velocity -e_w v_n, overshoot mirrored and scaled.
void rebound(double& s, double& v_n, double wall, double e_w) {
  s = wall - e_w * (s - wall);
  v_n = -e_w * v_n;
}

/// Flags (1) the parcels not inside [0, width) x [0, height) and counts them: one vectorised
/// pass over x and y, as nearly every parcel is inside and needs nothing.
RISER_SIMD_CLONES_WIDE std::size_t flagOutside(const double* __restrict x, const double* __restrict y, std::size_t n,
                                          double width, double height, std::uint8_t* __restrict flag) {
  std::size_t outside = 0;
#pragma omp parallel for simd schedule(static) reduction(+ : outside)
  for (std::size_t k = 0; k < n; ++k) {
    // Written as "not inside" so that a NaN coordinate is flagged, as the serial logic expects.
    const bool out = !((x[k] >= 0.0) & (x[k] < width) & (y[k] >= 0.0) & (y[k] < height));
    flag[k] = out;
    outside += out;
  }
  return outside;
}

/// As flagOutside, in three dimensions: also flags z outside [z_low, z_high).
RISER_SIMD_CLONES_WIDE std::size_t flagOutside3(const double* __restrict x, const double* __restrict y,
                                                const double* __restrict z, std::size_t n, double width,
                                                double height, double z_low, double z_high,
                                                std::uint8_t* __restrict flag) {
  std::size_t outside = 0;
#pragma omp parallel for simd schedule(static) reduction(+ : outside)
  for (std::size_t k = 0; k < n; ++k) {
    const bool out = !((x[k] >= 0.0) & (x[k] < width) & (y[k] >= 0.0) & (y[k] < height) & (z[k] >= z_low) &
                       (z[k] < z_high));
    flag[k] = out;
    outside += out;
  }
  return outside;
}

}  // namespace

bool oneLayer(const core::Grid& grid, double diameter) { return grid.depth <= diameter * (1.0 + 1e-12); }

ParticleBoundaries::ParticleBoundaries(const core::Grid& grid, const core::Boundaries& sides,
                                       const ParticleParams& particles)
    : m_grid(grid), m_sides(sides), m_particles(particles), m_planar(oneLayer(grid, particles.diameter)) {
  const double r = 0.5 * particles.diameter;
  m_z_low = m_planar ? 0.5 * grid.depth : (sides.periodicZ() ? 0.0 : r);
  m_z_high = m_planar ? 0.5 * grid.depth : (sides.periodicZ() ? grid.depth : grid.depth - r);
  if (sides.left.kind == BoundaryKind::Inlet || sides.left.kind == BoundaryKind::Outlet ||
      sides.right.kind == BoundaryKind::Inlet || sides.right.kind == BoundaryKind::Outlet)
    throw std::invalid_argument("ParticleBoundaries: lateral sides must be walls or periodic");
  if (particles.inlet.enabled) {
    const double area = grid.crossSection(), m = particles.mass();
    // Both forms of the inlet flux, whichever was given (seed 000 Table 1 quotes a number flux).
    spdlog::info("particle inlet: G_s = {:.4g} kg/m^2/s = {:.4g} real particles/s = {:.4g} parcels/s at {:.3g} m/s",
                 particles.inlet.massFlux(area, m), particles.inlet.realRate(area, m), parcelRate(),
                 particles.inlet.entryVelocity(sides.bottom.gas_velocity));
  }
}

double ParticleBoundaries::parcelRate() const {
  if (!m_particles.inlet.enabled || m_sides.bottom.kind != BoundaryKind::Inlet) return 0.0;
  return m_particles.inlet.realRate(m_grid.crossSection(), m_particles.mass()) / m_particles.real_per_parcel;
}

void ParticleBoundaries::apply(Parcels& parcels) {
  const std::size_t n = parcels.size();
  double* x = parcels.x().data();
  double* y = parcels.y().data();
  double* z = parcels.z().data();
  double* u = parcels.u().data();
  double* v = parcels.v().data();
  double* w = parcels.w().data();
  const double e_w = m_particles.wall_restitution, width = m_grid.width, height = m_grid.height;
  const bool periodic_x = m_sides.periodicX(), periodic_y = m_sides.periodicY(), periodic_z = m_sides.periodicZ();
  const bool planar = m_planar;
  const double z_low = m_z_low, z_high = m_z_high, depth = m_grid.depth;
  const BoundaryKind bottom = m_sides.bottom.kind, top = m_sides.top.kind;
  m_leaving.resize(n);
  std::uint8_t* leaving_flag = m_leaving.data();
  m_removed_ids.clear();
  const std::size_t outside = planar ? flagOutside(x, y, n, width, height, leaving_flag)
                                     : flagOutside3(x, y, z, n, width, height, z_low, z_high, leaving_flag);
  if (outside == 0) return;
  std::size_t leaving = 0;
  std::uint64_t face_hits = 0;
  bool crossed_twice = false;
  // Each parcel outside on its own (parallel, static): wrap or rebound, or flag it as
  // leaving; the flag of "outside" becomes that of "leaving". Only integer counts are
  // reduced here, so the result does not depend on the threads.
#pragma omp parallel for schedule(static) reduction(+ : leaving, face_hits) reduction(|| : crossed_twice)
  for (std::size_t k = 0; k < n; ++k) {
    if (!leaving_flag[k]) continue;
    std::uint8_t flag = 0;
    if (periodic_x) crossed_twice = !wrap(x[k], width) || crossed_twice;
    else if (x[k] < 0.0) rebound(x[k], u[k], 0.0, e_w);
    else if (x[k] > width) rebound(x[k], u[k], width, e_w);
    if (planar) {
      // z is the mid-plane: nothing to do across the depth.
    } else if (periodic_z) {
      crossed_twice = !wrap(z[k], depth) || crossed_twice;
    } else if (z[k] < z_low || z[k] > z_high) {  // seed 000 Eq. (17) at the face walls
      rebound(z[k], w[k], z[k] < z_low ? z_low : z_high, e_w);
      ++face_hits;
    }
    if (periodic_y) {
      crossed_twice = !wrap(y[k], height) || crossed_twice;
    } else if (y[k] < 0.0 || y[k] >= height) {
      const bool below = y[k] < 0.0;
      if ((below ? bottom : top) == BoundaryKind::Wall) {
        rebound(y[k], v[k], below ? 0.0 : height, e_w);
      } else {
        flag = 1;  // inlet plane or outlet: the parcel leaves the domain
        ++leaving;
      }
    }
    leaving_flag[k] = flag;
  }
  m_face_hits += face_hits;
  if (crossed_twice)
    throw std::runtime_error("parcel crossed a periodic box more than once in one step: time step too large");
  if (leaving == 0) return;
  // The leavers in index order (serial: the mass sum has one fixed order).
  const auto ids = parcels.id();
  const auto d = parcels.diameter(), rho = parcels.density(), weight = parcels.weight();
  for (std::size_t k = 0; k < n; ++k) {
    if (!leaving_flag[k]) continue;
    ++(y[k] < 0.0 ? m_balance.exited_bottom : m_balance.exited_top);
    m_balance.mass_out += core::sphereMass(d[k], rho[k], weight[k]);
    m_removed_ids.push_back(ids[k]);
  }
  parcels.removeFlagged(m_leaving);
}

void ParticleBoundaries::inject(Parcels& parcels, double dt, std::uint64_t seed, std::uint64_t step) {
  const double rate = parcelRate();
  if (rate <= 0.0) return;
  core::RandomStream rng(seed, core::Stream::Injection, step, 0);
  const auto count = static_cast<std::uint64_t>(rate * dt + rng.uniform());  // mean exactly rate dt
  const double v_in = m_particles.inlet.entryVelocity(m_sides.bottom.gas_velocity), r = 0.5 * m_particles.diameter;
  for (std::uint64_t k = 0; k < count; ++k) {
    ParcelState p;
    // Entered at a uniformly distributed moment of the step, so the inlet band is uniform;
    // drawn again where the sphere would reach into an obstacle (none draws nothing more).
    int attempts = 0;
    do {
      if (++attempts > MAX_PLACEMENT_ATTEMPTS) throw std::runtime_error("inlet: no room beside geometry.obstacles");
      p.x = rng.uniform(0.0, m_grid.width);
      p.y = std::min(v_in * dt * rng.uniform(), 0.999999 * m_grid.dy);
    } while (core::overlapsObstacle(m_grid.obstacles, p.x, p.y, r));
    p.z = drawZ(rng);
    p.v = v_in;
    p.diameter = m_particles.diameter;
    p.density = m_particles.density;
    p.weight = m_particles.real_per_parcel;
    parcels.add(p);
  }
  m_balance.injected += count;
  m_balance.mass_in += static_cast<double>(count) * m_particles.real_per_parcel * m_particles.mass();
}

void ParticleBoundaries::placeInitial(Parcels& parcels, std::uint64_t seed) {
  const auto& init = m_particles.initial;
  if (init.solids_fraction <= 0.0) return;
  const auto count = static_cast<std::uint64_t>(std::llround(m_particles.initialParcels(m_grid.volume())));
  core::RandomStream rng(seed, core::Stream::InitialParcels, 0, 0);
  const double sd = std::sqrt(init.granular_temperature);
  parcels.reserve(parcels.size() + count);
  for (std::uint64_t k = 0; k < count; ++k) {
    ParcelState p;
    // Uniform over the gas volume: positions where the sphere reaches into an obstacle are drawn again.
    int attempts = 0;
    do {
      if (++attempts > MAX_PLACEMENT_ATTEMPTS)
        throw std::runtime_error("particles.initial: no room beside geometry.obstacles");
      p.x = rng.uniform(0.0, m_grid.width);
      p.y = rng.uniform(0.0, m_grid.height);
    } while (core::overlapsObstacle(m_grid.obstacles, p.x, p.y, 0.5 * m_particles.diameter));
    p.u = init.velocity_x + sd * rng.normal();
    p.v = init.velocity_y + sd * rng.normal();
    p.w = sd * rng.normal();
    p.z = drawZ(rng);
    p.diameter = m_particles.diameter;
    p.density = m_particles.density;
    p.weight = m_particles.real_per_parcel;
    parcels.add(p);
  }
  m_balance.initial += count;
}

double ParticleBoundaries::drawZ(core::RandomStream& rng) const {
  // One layer draws nothing, so the planar streams are those of the code before z.
  return m_planar ? m_z_low : rng.uniform(m_z_low, m_z_high);
}

void ParcelBalance::save(hid_t group) const {
  for (const auto& [name, value] :
       {std::pair{"initial", initial}, {"injected", injected}, {"exited_top", exited_top}, {"exited_bottom", exited_bottom}})
    core::h5::setCount(group, std::string("balance_") + name, value);
  core::h5::setAttribute(group, "balance_mass_in", mass_in);
  core::h5::setAttribute(group, "balance_mass_out", mass_out);
}

ParcelBalance ParcelBalance::restore(hid_t group) {
  ParcelBalance b;
  b.initial = core::h5::countAttribute(group, "balance_initial");
  b.injected = core::h5::countAttribute(group, "balance_injected");
  b.exited_top = core::h5::countAttribute(group, "balance_exited_top");
  b.exited_bottom = core::h5::countAttribute(group, "balance_exited_bottom");
  b.mass_in = core::h5::numberAttribute(group, ".", "balance_mass_in");
  b.mass_out = core::h5::numberAttribute(group, ".", "balance_mass_out");
  return b;
}
}  // namespace riser::particles
