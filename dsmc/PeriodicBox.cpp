#include "dsmc/PeriodicBox.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Config.hpp"
#include "core/Random.hpp"

namespace riser::dsmc {

BoxParams BoxParams::fromYaml(const core::Node& node, double diameter) {
  BoxParams b;
  b.parcels = node.integer("parcels", b.parcels, core::Range::closed(2, 1e9), "parcels in the box");
  b.solids_fraction = node.number("solids_fraction", b.solids_fraction, core::Range::closed(1e-6, 0.5),
                                  "solids volume fraction (sets the box size)");
  b.granular_temperature =
      node.quantity("granular_temperature", "m^2/s^2", b.granular_temperature, core::Range::positive(),
                    "initial variance of each velocity component");
  const auto cells = node.numbers("cells", {8.0, 8.0}, core::Range::closed(3, 4096), "gas cells [nx, ny]");
  if (cells.size() != 2) node.fail("cells", "expected [nx, ny]");
  b.cells_x = static_cast<int>(cells[0]);
  b.cells_y = static_cast<int>(cells[1]);
  b.uniform = node.choice("distribution", {"maxwellian", "uniform"}, "maxwellian",
                          "initial velocity distribution of each component") == "uniform";
  b.collision_time_fraction = node.number("collision_time_fraction", 0.0, core::Range::closed(0.0, 1.0),
                                          "> 0: particle step = this fraction of 1/nu(theta)");
  b.cube = node.choice("shape", {"slab", "cube"}, "slab",
                       "slab: square, one particle deep or box.depth; cube: periodic in x, y and z") == "cube";
  b.depth = node.quantity("depth", "m", diameter, core::Range::positive(),
                          "slab depth (default one particle diameter); a cube's depth is its side");
  b.face_walls = node.choice("front_back", {"periodic", "wall"}, "periodic",
                             "the slab's faces z = 0 and z = depth (a cube is periodic)") == "wall";
  b.shear_rate = node.quantity("shear_rate", "1/s", 0.0, core::Range::closed(-1e12, 1e12),
                               "simple shear du_x/dy with Lees-Edwards images across the y faces (0: none)");
  if (b.cube && (node.has("depth") || b.face_walls))
    node.fail("shape", "a cube is periodic with depth = its side: drop box.depth and box.front_back");
  return b;
}

// seed 000 Eq. (19) with 6.77 = 12/sqrt(pi); per particle nu = 2 f_c (derivation in docs/dsmc.md).
double collisionsPerParticle(double phi, double d, double g0, double theta) {
  return 2.0 * 12.0 / std::sqrt(core::PI) * phi / d * g0 * std::sqrt(theta);
}

// van Noije & Ernst (1998), Granular Matter 1:57, first Sonine approximation.
double sonineA2(double e, int dimensions) {
  const double d = dimensions;
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) /
         (9.0 + 24.0 * d + (8.0 * d - 41.0) * e + 30.0 * e * e * (1.0 - e));
}

// van Noije & Ernst (1998): zeta = zeta_Maxwell (1 + 3 a2/16).
double sonineCoolingFactor(double a2) { return 1.0 + 3.0 * a2 / 16.0; }

PeriodicBox::PeriodicBox(const core::Node& root, const agglomeration::CollisionRule& rule) {
  const particles::ParticleParams probe = particles::ParticleParams::fromYaml(root.child("particles"));
  m_box = BoxParams::fromYaml(root.child("box"), probe.diameter);
  const auto seed = static_cast<std::uint64_t>(
      root.child("run").integer("seed", 1, core::Range::atLeast(0), "random seed"));
  m_seed = seed;
  // Geometry from N W V_p = phi V: a square slab, V = L^2 depth, or a cube, V = L^3.
  const double solids = static_cast<double>(m_box.parcels) * probe.real_per_parcel * probe.volume();
  const double side = m_box.cube ? std::cbrt(solids / m_box.solids_fraction)
                                 : std::sqrt(solids / (m_box.solids_fraction * m_box.depth));
  const core::Grid grid =
      core::Grid::uniform(m_box.cells_x, m_box.cells_y, side, side, m_box.cube ? side : m_box.depth);
  core::Boundaries sides = core::Boundaries::periodicBox();
  if (m_box.face_walls) sides.front_back.kind = core::BoundaryKind::Wall;
  auto setup = DsmcStepSetup::fromYaml(root, grid, sides, rule, seed);
  setup.gravity = {0.0, 0.0};
  setup.shear_rate = m_box.shear_rate;
  m_fixed_dt = setup.particles.time_step;
  m_gas = std::make_unique<gas::QuiescentGas>(grid, 1.2, 1.5e-5, true, true);
  m_phase = std::make_unique<DsmcStep>(std::move(setup));
  if (m_box.shear_rate != 0.0) m_phase->collisions().collectShearVirial(true);
  place(seed);
}

void PeriodicBox::place(std::uint64_t seed) {
  const auto& pp = m_phase->particles();
  const auto& grid = m_phase->grid();
  core::RandomStream rng(seed, core::Stream::Verification, 0, 0);
  auto& parcels = m_phase->parcels();
  parcels.reserve(static_cast<std::size_t>(m_box.parcels));
  // The centres' range across the depth: the mid-plane of one layer, [0, depth) between
  // periodic faces, [d/2, depth - d/2] between walls (ParticleBoundaries).
  const double r = 0.5 * pp.diameter;
  const bool planar = particles::oneLayer(grid, pp.diameter);
  const double z_low = planar ? 0.5 * grid.depth : (m_box.face_walls ? r : 0.0);
  const double z_high = planar ? 0.5 * grid.depth : (m_box.face_walls ? grid.depth - r : grid.depth);
  for (long k = 0; k < m_box.parcels; ++k) {
    particles::ParcelState p;
    p.x = rng.uniform(0.0, grid.width);
    p.y = rng.uniform(0.0, grid.height);
    p.z = planar ? z_low : rng.uniform(z_low, z_high);  // one layer draws nothing: the 2D boxes' stream
    p.diameter = pp.diameter;
    p.density = pp.density;
    p.weight = pp.real_per_parcel;
    parcels.add(p);
  }
  drawVelocities(0);
}

void PeriodicBox::drawVelocities(std::uint64_t replica) {
  // Stream::Verification, "step" 1 + replica (0 gave the positions).
  core::RandomStream rng(m_seed, core::Stream::Verification, 1 + replica, 0);
  // Uniform on (-a, a) has variance a^2/3 = theta.
  const double sd = std::sqrt(m_box.granular_temperature), a = std::sqrt(3.0) * sd;
  auto draw = [&] { return m_box.uniform ? rng.uniform(-a, a) : sd * rng.normal(); };
  auto& parcels = m_phase->parcels();
  auto u = parcels.u(), v = parcels.v(), w = parcels.w();
  for (std::size_t k = 0; k < parcels.size(); ++k) {
    u[k] = draw();
    v[k] = draw();
    w[k] = draw();
  }
  // Remove the sampled mean of every collision cell: the box is at rest and has no
  // cell-scale drift (energy theta/n per cell that collisions cannot dissipate and that
  // would leak into the thermal motion as parcels mix; docs/dsmc.md, Haff's law).
  const particles::Binning binning = m_phase->collisions().binning();
  std::vector<double> n(binning.bins(), 0.0), su(n), sv(n), sw(n);
  const auto x = parcels.x(), y = parcels.y(), z = parcels.z();
  for (std::size_t k = 0; k < parcels.size(); ++k) {
    const auto b = binning.binOf(x[k], y[k], z[k]);
    n[b] += 1.0;
    su[b] += u[k];
    sv[b] += v[k];
    sw[b] += w[k];
  }
  for (std::size_t k = 0; k < parcels.size(); ++k) {
    const auto b = binning.binOf(x[k], y[k], z[k]);
    u[k] -= su[b] / n[b];
    v[k] -= sv[b] / n[b];
    w[k] -= sw[b] / n[b];
  }
  if (const auto* shear = m_phase->leesEdwards()) shear->toLab(y, u);  // the peculiar draw on the mean flow
}

double PeriodicBox::meanVelocity(double y) const {
  const auto* shear = m_phase->leesEdwards();
  return shear ? shear->meanVelocity(y) : 0.0;
}

double PeriodicBox::volume() const {
  const auto& grid = m_phase->grid();
  return grid.width * grid.height * grid.depth;
}

PeriodicBox::KineticStress PeriodicBox::kineticStress() const {
  const auto& p = m_phase->parcels();
  const auto y = p.y(), u = p.u(), v = p.v(), w = p.w();
  KineticStress s;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double c = u[k] - meanVelocity(y[k]);
    s.p_xx += c * c;
    s.p_yy += v[k] * v[k];
    s.p_zz += w[k] * w[k];
    s.p_xy += c * v[k];
  }
  const double n = static_cast<double>(p.size());
  s.theta = (s.p_xx + s.p_yy + s.p_zz) / (3.0 * n);
  const double scale = m_phase->particles().real_per_parcel * m_phase->particles().mass() / volume();
  s.p_xx *= scale;
  s.p_yy *= scale;
  s.p_zz *= scale;
  s.p_xy *= scale;
  return s;
}

double PeriodicBox::granularTemperature() const {
  const auto& p = m_phase->parcels();
  const auto u = p.u(), v = p.v(), w = p.w();
  const double n = static_cast<double>(p.size());
  double mu = 0, mv = 0, mw = 0, s2 = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    mu += u[k];
    mv += v[k];
    mw += w[k];
  }
  mu /= n;
  mv /= n;
  mw /= n;
  for (std::size_t k = 0; k < p.size(); ++k)
    s2 += (u[k] - mu) * (u[k] - mu) + (v[k] - mv) * (v[k] - mv) + (w[k] - mw) * (w[k] - mw);
  return s2 / (3.0 * n);
}

double PeriodicBox::collisionCellTemperature() const {
  const auto& p = m_phase->parcels();
  m_locate.bind(m_phase->collisions().binning());
  m_moments.assign(m_phase->collisions().binning().bins(), BinMoments{0.0, 0.0, 0.0, 0.0, 0.0});
  const auto x = p.x(), y = p.y(), z = p.z(), u = p.u(), v = p.v(), w = p.w();
  // Parcels are nearly in bin order (sorted at the start of the last step), so the sums run
  // in registers over each run of one bin and are added to the bin when the run ends; adding
  // straight into the bin would chain every parcel's adds through memory.
  BinMoments run{0.0, 0.0, 0.0, 0.0, 0.0};
  std::uint32_t run_bin = 0;
  const particles::LeesEdwards* shear = m_phase->leesEdwards();
  const auto flush = [&] {
    BinMoments& m = m_moments[run_bin];
    m.n += run.n;
    m.su += run.su;
    m.sv += run.sv;
    m.sw += run.sw;
    m.s2 += run.s2;
    run = {0.0, 0.0, 0.0, 0.0, 0.0};
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t b = m_locate(x[k], y[k], z[k]);
    if (b != run_bin) {
      flush();
      run_bin = b;
    }
    const double c = shear ? u[k] - shear->meanVelocity(y[k]) : u[k];  // peculiar in a sheared box
    run.n += 1.0;
    run.su += c;
    run.sv += v[k];
    run.sw += w[k];
    run.s2 += c * c + v[k] * v[k] + w[k] * w[k];
  }
  flush();
  double sum = 0.0, dof = 0.0;
  for (const BinMoments& m : m_moments) {
    if (m.n < 2.0) continue;
    sum += m.s2 - (m.su * m.su + m.sv * m.sv + m.sw * m.sw) / m.n;
    dof += m.n - 1.0;
  }
  return sum / (3.0 * dof);
}

double PeriodicBox::collisionCellSonineA2() const {
  collisionCellTemperature();  // fills m_moments with each bin's sums
  const auto& p = m_phase->parcels();
  const auto x = p.x(), y = p.y(), z = p.z(), u = p.u(), v = p.v(), w = p.w();
  double m2 = 0.0, m4 = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const BinMoments& m = m_moments[m_locate(x[k], y[k], z[k])];
    const double cu = u[k] - meanVelocity(y[k]) - m.su / m.n, cv = v[k] - m.sv / m.n, cw = w[k] - m.sw / m.n;
    const double c2 = cu * cu + cv * cv + cw * cw;
    m2 += c2;
    m4 += c2 * c2;
  }
  const double n = static_cast<double>(p.size());
  // 3D Maxwellian: <c^4> = (5/3) <c^2>^2, so a2 = (3/5) <c^4>/<c^2>^2 - 1.
  return 0.6 * (m4 / n) / ((m2 / n) * (m2 / n)) - 1.0;
}

double PeriodicBox::solidsFraction() const {
  const auto& grid = m_phase->grid();
  const auto& pp = m_phase->particles();
  return static_cast<double>(m_phase->parcels().size()) * pp.real_per_parcel * pp.volume() /
         (grid.width * grid.height * grid.depth);
}

double PeriodicBox::faceNumberDensity() const {
  const auto& grid = m_phase->grid();
  const auto& pp = m_phase->particles();
  return static_cast<double>(m_phase->parcels().size()) * pp.real_per_parcel /
         (grid.width * grid.height * (grid.depth - pp.diameter));
}

double PeriodicBox::depthTemperature() const {
  double s2 = 0.0;
  for (const double w : m_phase->parcels().w()) s2 += w * w;
  return s2 / static_cast<double>(m_phase->parcels().size());
}

double PeriodicBox::theoryCollisionsPerParticle() const {
  const double phi = solidsFraction();
  const double g0 = m_phase->collisions().params().enskog ? carnahanStarling(phi) : 1.0;
  // theta of the velocities relative to each collision cell's mean: what sets the relative
  // velocities of the pairs that can collide.
  return collisionsPerParticle(phi, m_phase->particles().diameter, g0, collisionCellTemperature());
}

double PeriodicBox::nextTimeStep() const {
  if (m_box.collision_time_fraction <= 0.0) return m_fixed_dt;
  return m_box.collision_time_fraction / theoryCollisionsPerParticle();
}

void PeriodicBox::step() {
  const double dt = nextTimeStep();
  m_phase->step(m_gas->view(), dt);
  m_time += dt;
}

void PeriodicBox::runUntil(double t_end) {
  while (m_time < t_end * (1.0 - 1e-12)) {
    const double dt = std::min(nextTimeStep(), t_end - m_time);
    m_phase->step(m_gas->view(), dt);
    m_time += dt;
  }
}

}  // namespace riser::dsmc
