#pragma once
// 3D DEM boxes (issue #19): a periodic cube and a slab with front/back walls. Centres move
// in z, so the collisions are those of a 3D hard-sphere gas: with n the number per volume,
// phi the volume fraction, Carnahan-Starling g0 = (1 - phi/2)/(1 - phi)^3 and theta the
// variance of one velocity component, each particle collides
//   nu = 4 d^2 n g0 sqrt(pi theta)          (Enskog; = 2 f_c of seed 000 Eq. 19)
// times per second (cross-section pi d^2, mean relative speed 4 sqrt(theta/pi)). Frictionless
// with restitution e: d theta/dt = -(1 - e^2) nu theta / 3 (each collision of the pair loses
// m (1 - e^2) <g_n^2>/4 with <g_n^2> = 4 theta over colliding pairs, and a particle holds
// 3 m theta / 2), so theta = theta0/(1 + t/tau)^2 with tau = 6/((1 - e^2) nu0), the tau0 of
// dsmc/Verification.cpp's haff_3d, divided by the Sonine factor 1 + 3 a2/16 (d = 3).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Hdf5.hpp"
#include "core/Random.hpp"
#include "core/RandomStreams.hpp"
#include "dem_test_util.hpp"
#include "dsmc/CollisionOperator.hpp"

namespace riser::dem::test {

constexpr double D3 = 1.0e-3, RHO3 = 2500.0, THETA3 = 1.0e-2;

inline double sphereVolume3() { return core::PI * D3 * D3 * D3 / 6.0; }
inline double numberDensity3(double phi) { return phi / sphereVolume3(); }
/// Enskog collisions per particle per second (header comment).
inline double enskogFrequency(double phi, double theta) {
  return 4.0 * D3 * D3 * numberDensity3(phi) * dsmc::carnahanStarling(phi) * std::sqrt(core::PI * theta);
}

/// What a 3D box is made of.
struct Box3d {
  int n_side = 12;             ///< particles per lattice row: n_side^3 (cube) or n_side^2 x layers (slab)
  double phi = 0.05;           ///< volume fraction (of the centres' accessible volume for a slab)
  double e = 1.0;              ///< restitution, particles and walls
  double contact_fraction = 0.01;  ///< t_c nu0
  double steps = 30.0;         ///< steps per contact
  double depth = 0.0;          ///< 0: a cube (periodic in z); > 0: a slab of this depth with z walls
  int layers = 0;              ///< slab: lattice layers across the depth
  double friction = 0.0;       ///< mu, particles and walls (0: smooth spheres, the kinetic theory above)
  double shear_rate = 0.0;     ///< Lees-Edwards gamma = du_x/dy, 1/s (cube only; test_shear.cpp)
  std::uint64_t seed = 1;
};

/// Frictionless linear contacts with t_c = contact_fraction / nu0 for pairs (walls: m* = m).
inline std::unique_ptr<DemStep> emptyBox3d(const Box3d& b, double side, double depth, double t_c) {
  const double m_eff = 0.5 * RHO3 * sphereVolume3();
  LinearSpringDashpotParams p;
  p.restitution = b.e;
  p.wall_restitution = b.e;
  p.friction = b.friction;
  p.wall_friction = b.friction;
  const double zeta = dampingRatio(b.e);
  p.normal_stiffness = m_eff * core::PI * core::PI / (t_c * t_c) / (1.0 - zeta * zeta);  // t_c = pi/omega_d
  DemStepSetup s;
  s.grid = core::Grid::uniform(4, 4, side, side, depth);
  s.sides = core::Boundaries::periodicBox();
  if (b.depth > 0.0) s.sides.front_back.kind = core::BoundaryKind::Wall;
  s.dem.steps_per_contact = b.steps;
  s.shear_rate = b.shear_rate;
  s.contact = std::make_unique<LinearSpringDashpot>(p);
  s.reference_diameter = D3;
  s.reference_density = RHO3;
  return std::make_unique<DemStep>(std::move(s));
}

/// Jittered simple-cubic lattice with Maxwellian (u, v, w) of zero mean, relaxed elastically
/// for 5 collision times (the equilibrium pair structure), then handed to a box with
/// restitution b.e (same positions and velocities).
inline std::unique_ptr<DemStep> makeBox3d(const Box3d& b, double t_c = 0.0) {
  const bool slab = b.depth > 0.0;
  const int nz = slab ? b.layers : b.n_side;
  const long n = static_cast<long>(b.n_side) * b.n_side * nz;
  // Slab: the centres fill [r, depth - r], so phi refers to L^2 (depth - d).
  const double side = slab ? std::sqrt(static_cast<double>(n) / (numberDensity3(b.phi) * (b.depth - D3)))
                           : std::cbrt(static_cast<double>(n) / numberDensity3(b.phi));
  const double depth = slab ? b.depth : side;
  if (t_c <= 0.0) t_c = b.contact_fraction / enskogFrequency(b.phi, THETA3);
  Box3d elastic = b;
  elastic.e = 1.0;
  auto warm = emptyBox3d(elastic, side, depth, t_c);
  const double pitch = side / b.n_side;
  const double z0 = slab ? 0.5 * D3 : 0.0, pitch_z = slab ? (depth - D3) / nz : pitch;
  const double jitter = 0.45 * (std::min(pitch, pitch_z) - D3);
  std::vector<double> vel(3 * n);
  double mean[3] = {0.0, 0.0, 0.0};
  for (long k = 0; k < n; ++k) {
    core::RandomStream rng(b.seed, core::Stream::DemInitial, 0, static_cast<std::uint64_t>(k));
    for (int a = 0; a < 3; ++a) mean[a] += (vel[3 * k + a] = std::sqrt(THETA3) * rng.normal()) / n;
  }
  for (long k = 0; k < n; ++k) {
    core::RandomStream rng(b.seed, core::Stream::Verification, 0, static_cast<std::uint64_t>(k));
    const long ix = k % b.n_side, iy = (k / b.n_side) % b.n_side, iz = k / (b.n_side * b.n_side);
    const double x = (ix + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double y = (iy + 0.5) * pitch + jitter * (2.0 * rng.uniform() - 1.0);
    const double z = z0 + (iz + 0.5) * pitch_z + jitter * (2.0 * rng.uniform() - 1.0);
    warm->add({{.x = x, .y = y, .u = vel[3 * k] - mean[0], .v = vel[3 * k + 1] - mean[1],
                .w = vel[3 * k + 2] - mean[2], .diameter = D3, .density = RHO3, .z = z}});
  }
  const double t_warm = 5.0 / enskogFrequency(b.phi, THETA3);
  while (warm->time() < t_warm) warm->step(warm->timeStep());
  if (b.e == 1.0) return warm;
  auto dem = emptyBox3d(b, side, depth, t_c);
  const particles::Parcels& p = warm->parcels();
  for (std::size_t k = 0; k < p.size(); ++k)
    dem->add({{.x = p.x()[k], .y = p.y()[k], .u = p.u()[k], .v = p.v()[k], .w = p.w()[k],
               .diameter = D3, .density = RHO3, .z = p.z()[k]}});
  return dem;
}

/// Head-on pair of box b (its t_c and step) at closing speed 0.1 m/s whose contact starts a
/// fraction `phase` in [0, 1) into a step (< 0: the fixed set-up of integratedRestitution);
/// returns the integrated restitution.
inline double headOnRestitution(const Box3d& b, double phase) {
  const double t_c = b.contact_fraction / enskogFrequency(b.phi, THETA3);
  auto pair = emptyBox3d(b, 20.0 * D3, 20.0 * D3, t_c);
  const double g = 0.1;  // m/s; the linear law's e does not depend on it
  const double dt = pair->timeStep();
  // Gap closed after 50 + phase steps (or 0.5 d / g for the fixed set-up).
  const double gap = phase < 0.0 ? 0.5 * D3 : g * dt * (50.0 + phase);
  pair->add({{.x = 9.0 * D3, .y = 10.0 * D3, .u = 0.5 * g, .diameter = D3, .density = RHO3, .z = 10.0 * D3}});
  pair->add({{.x = 10.0 * D3 + gap,
              .y = 10.0 * D3,
              .u = -0.5 * g,
              .diameter = D3,
              .density = RHO3,
              .z = 10.0 * D3}});
  const double t_end = gap / g + 3.0 * t_c + 2.0 * dt;  // meet after gap / g, part after t_c
  while (pair->time() < t_end) pair->step(dt);
  return (pair->parcels().u()[1] - pair->parcels().u()[0]) / g;
}

/// Restitution the integrator gives the linear contact of box b (head-on pair, the box's
/// t_c and step, one fixed onset phase): velocity Verlet errs by O(zeta omega dt) in e
/// (docs/dem.md), which Haff's 1 - e^2 magnifies by 2 e^2/(1 - e^2) (8.5 at e = 0.9).
inline double integratedRestitution(const Box3d& b) { return headOnRestitution(b, -1.0); }

/// The restitution a gas of box b's contacts has: the integrator's e depends on where in a
/// step a contact starts (it jumps by up to 2 zeta omega dt where the contact gains or loses
/// a step: 0.8992-0.9061 at e = 0.9, 0.6948-0.7129 at e = 0.7, 30 steps per contact), and
/// a gas samples that phase uniformly. The linear law's e does not depend on the speed, so
/// each collision loses (1 - e(s)^2) m* g_n^2/2 with s independent of g_n: the gas cools as
/// with e_gas = sqrt(1 - <1 - e(s)^2>_s), averaged here over `phases` onset phases
/// (midpoint rule; e(s) jumps once, so 200 phases put the mean within 5e-5). 30 steps per
/// contact: 0.89987 at e = 0.9, 0.69872 at 0.7 (the fixed phase of integratedRestitution
/// gives 0.89967 and 0.69579, whose 1 - e^2 is 0.2% and 0.8% too large).
inline double phaseAveragedRestitution(const Box3d& b, int phases = 200) {
  double loss = 0.0;
  for (int i = 0; i < phases; ++i) {
    const double e = headOnRestitution(b, (i + 0.5) / phases);
    loss += (1.0 - e * e) / phases;
  }
  return std::sqrt(1.0 - loss);
}

/// Checkpoints `from` into a temporary file `name` and restores it into `into` (a freshly
/// built box of the same case), the way a restart does.
inline void restartInto(const DemStep& from, DemStep& into, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  {
    core::h5::File f(path, core::h5::Mode::Create);
    from.save(core::h5::group(f.id(), "dem").id());
  }
  {
    core::h5::File f(path, core::h5::Mode::Read);
    into.restore(core::h5::openGroup(f.id(), "dem").id());
  }
  std::filesystem::remove(path);
}

/// theta = <u^2 + v^2 + w^2>/3 (the mean velocity is zero: momentum is conserved).
inline double temperature3d(const DemStep& dem) {
  const auto u = dem.parcels().u(), v = dem.parcels().v(), w = dem.parcels().w();
  double s = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) s += u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
  return s / (3.0 * static_cast<double>(u.size()));
}

/// The thermal temperature of a cube: velocities relative to the mean of their cell of a
/// c x c x c partition, pooled unbiased, sum_b sum_k |v_k - <v>_b|^2 / (3 sum_b (n_b - 1)) (as
/// dsmc::PeriodicBox::collisionCellTemperature). A cooling gas in a box larger than the
/// shear-instability length grows vortices (Goldhirsch & Zanetti 1993), whose kinetic energy
/// is flow, not temperature, and is not dissipated by collisions.
inline double localTemperature3d(const DemStep& dem, double side, int c) {
  const particles::Parcels& p = dem.parcels();
  std::vector<double> n(c * c * c, 0.0), su(n), sv(n), sw(n), s2(n);
  for (std::size_t k = 0; k < p.size(); ++k) {
    auto cell = [&](double q) { return std::clamp(static_cast<int>(q / side * c), 0, c - 1); };
    const int b = cell(p.x()[k]) + c * (cell(p.y()[k]) + c * cell(p.z()[k]));
    n[b] += 1.0, su[b] += p.u()[k], sv[b] += p.v()[k], sw[b] += p.w()[k];
    s2[b] += p.u()[k] * p.u()[k] + p.v()[k] * p.v()[k] + p.w()[k] * p.w()[k];
  }
  double num = 0.0, dof = 0.0;
  for (std::size_t b = 0; b < n.size(); ++b) {
    if (n[b] < 2.0) continue;
    num += s2[b] - (su[b] * su[b] + sv[b] * sv[b] + sw[b] * sw[b]) / n[b];
    dof += 3.0 * (n[b] - 1.0);
  }
  return num / dof;
}

/// Elastic cube: collisions per particle per second over `collision_times` mean free times,
/// the counted collisions, and the Enskog value at the measured theta.
struct Frequency3d {
  double measured = 0.0, theory = 0.0, collisions = 0.0;
};
inline Frequency3d elasticFrequency3d(const Box3d& b, double collision_times) {
  auto dem = makeBox3d(b);
  const double theta = temperature3d(*dem);
  const double nu = enskogFrequency(b.phi, theta);
  const std::uint64_t c0 = dem->counters().total_collisions;
  const double t0 = dem->time();
  while (dem->time() - t0 < collision_times / nu) dem->step(dem->timeStep());
  const double n = static_cast<double>(dem->parcels().size());
  const double c = static_cast<double>(dem->counters().total_collisions - c0);
  return {2.0 * c / (n * (dem->time() - t0)), nu, c};
}

}  // namespace riser::dem::test
