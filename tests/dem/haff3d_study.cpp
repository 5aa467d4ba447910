// Diagnostics behind docs/dem.md "3D Haff" (issue #19): not a test; its outputs are
// tests/dem/haff3d_study/*.txt (README there), plotted by scripts/dem3d_haff_study.py.
//   dem_haff3d_study restitution E STEPS     head-on e against the contact's onset phase
//   dem_haff3d_study cool E NSIDE CF STEPS SEED T_TAU0 SAMPLES
//                                            one cooling replica: theta (local, global), collision
//                                            frequency and cooling rate over Enskog, a2, impacts,
//                                            the gas's restitution, the lowest Fourier modes
//   dem_haff3d_study elastic NSIDE CF STEPS SEED TIMES   elastic cube's frequency over Enskog
//   dem_haff3d_study oblique E CF STEPS THETA/THETA0 SAMPLES
//                                            two-body collisions drawn as a gas draws them
//   dem_haff3d_study haff2d NSIDE E CF SEED  the monolayer's fitted tau over Haff's (HaffLong)
//   dem_haff3d_study haff2dlocal NSIDE E CF SEED CELLS   the same with global and local theta
// CF is t_c nu0 (Box3d::contact_fraction). Observers only: nothing here changes a trajectory.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cooling_box.hpp"
#include "cube_box.hpp"

using namespace riser::dem::test;
using riser::dem::DemStep;

namespace {

/// Momentum and density Fourier amplitudes at k = 2 pi n / L for the lattice vectors n with
/// |n|^2 = n2 (one of each +- pair): transverse and longitudinal |j_k|^2 / (N theta) per
/// component and S(k) = |rho_k|^2 / N, averaged over the vectors. Equilibrium: all 1.
struct Modes {
  double transverse = 0.0, longitudinal = 0.0, density = 0.0,
         energy = 0.0;  // energy: sum of (|j_k|^2/N)/2 over modes, per particle, / (3 theta /2 )
};
Modes modes(const DemStep& dem, double side, int n2, double theta) {
  const auto& p = dem.parcels();
  const double n = static_cast<double>(p.size());
  Modes out;
  int count = 0;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int c = -2; c <= 2; ++c) {
        if (a * a + b * b + c * c != n2) continue;
        // one of each +- pair: first non-zero component positive
        const int first = a != 0 ? a : (b != 0 ? b : c);
        if (first < 0) continue;
        const double kx = 2.0 * riser::core::PI * a / side, ky = 2.0 * riser::core::PI * b / side,
                     kz = 2.0 * riser::core::PI * c / side;
        double jr[3] = {0, 0, 0}, ji[3] = {0, 0, 0}, rr = 0.0, ri = 0.0;
        for (std::size_t k = 0; k < p.size(); ++k) {
          const double ph = kx * p.x()[k] + ky * p.y()[k] + kz * p.z()[k];
          const double cs = std::cos(ph), sn = std::sin(ph);
          const double v[3] = {p.u()[k], p.v()[k], p.w()[k]};
          for (int q = 0; q < 3; ++q) jr[q] += v[q] * cs, ji[q] += v[q] * sn;
          rr += cs, ri += sn;
        }
        const double kn = std::sqrt(kx * kx + ky * ky + kz * kz);
        const double e[3] = {kx / kn, ky / kn, kz / kn};
        const double lr = jr[0] * e[0] + jr[1] * e[1] + jr[2] * e[2],
                     li = ji[0] * e[0] + ji[1] * e[1] + ji[2] * e[2];
        double all = 0.0;
        for (int q = 0; q < 3; ++q) all += jr[q] * jr[q] + ji[q] * ji[q];
        const double lon = lr * lr + li * li;
        out.longitudinal += lon / (n * theta);
        out.transverse += (all - lon) / (2.0 * n * theta);
        out.density += (rr * rr + ri * ri) / n;
        out.energy +=
            all / n;  // sum over the mode pair (+-k) of |j_k|^2/(2 N^2) per particle x N... see below
        ++count;
      }
  out.transverse /= count, out.longitudinal /= count, out.density /= count;
  // Kinetic energy per particle of the flow field made of these modes (+-k both): (2/N^2) sum |j_k|^2 / 2,
  // over the thermal energy per particle 3 theta / 2.
  out.energy = out.energy / n / (1.5 * theta);
  return out;
}

/// Excess kurtosis a2 = <c^4>/(<c^2>^2) * 3/5 - 1 of the velocities (3D, van Noije-Ernst's a2).
double sonineA2Measured(const DemStep& dem) {
  const auto u = dem.parcels().u(), v = dem.parcels().v(), w = dem.parcels().w();
  double s2 = 0.0, s4 = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double c2 = u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
    s2 += c2, s4 += c2 * c2;
  }
  const double n = static_cast<double>(u.size());
  s2 /= n, s4 /= n;
  return 3.0 / 5.0 * s4 / (s2 * s2) - 1.0;
}

double kineticEnergyTranslational(const DemStep& dem) {
  const auto u = dem.parcels().u(), v = dem.parcels().v(), w = dem.parcels().w();
  double s = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) s += u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
  return s;  // sum |v|^2 (mass factored out)
}

/// Pairs with centres in [d, 1.05 d) over the ideal-gas count: the contact value of g(r)
/// averaged over the shell (Carnahan-Starling g0 = 1.137 at phi = 0.05, g(r) falls by ~1%
/// across the shell). Brute force with the minimum image.
double contactPairCorrelation(const DemStep& dem, double side) {
  const auto& p = dem.parcels();
  const std::size_t n = p.size();
  const double r_hi = 1.05 * D3;
  std::uint64_t count = 0;
  auto mi = [side](double q) { return q - side * std::round(q / side); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = mi(p.x()[j] - p.x()[i]), dy = mi(p.y()[j] - p.y()[i]), dz = mi(p.z()[j] - p.z()[i]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < r_hi * r_hi && r2 >= D3 * D3) ++count;
    }
  const double shell = 4.0 / 3.0 * riser::core::PI * (r_hi * r_hi * r_hi - D3 * D3 * D3);
  const double rho = static_cast<double>(n) / (side * side * side);
  return static_cast<double>(count) / (0.5 * static_cast<double>(n) * rho * shell);
}

/// Impact statistics of the fresh particle contacts of the last step: the approach rate g_n
/// before the contact's first half-kick (v - F dt/2m undoes it; isolated contacts).
struct Impacts {
  double count = 0.0, g = 0.0, g2 = 0.0;
  void add(const DemStep& dem, double side) {
    const auto& p = dem.parcels();
    const double m = RHO3 * sphereVolume3(), h = 0.5 * dem.timeStep() / m;
    auto mi = [side](double q) { return q - side * std::round(q / side); };
    for (const riser::dem::Contact& c : dem.contacts()) {
      if (!c.fresh || !c.touching || DemStep::isBoundaryKey(c.b)) continue;
      const std::uint32_t i = c.i, j = c.j;
      double dx = mi(p.x()[j] - p.x()[i]), dy = mi(p.y()[j] - p.y()[i]), dz = mi(p.z()[j] - p.z()[i]);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      dx /= r, dy /= r, dz /= r;
      // c.force acts on i (id a), minus it on j.
      const double gu = (p.u()[i] - h * c.force[0]) - (p.u()[j] + h * c.force[0]);
      const double gv = (p.v()[i] - h * c.force[1]) - (p.v()[j] + h * c.force[1]);
      const double gw = (p.w()[i] - h * c.force[2]) - (p.w()[j] + h * c.force[2]);
      const double gn = gu * dx + gv * dy + gw * dz;
      count += 1.0, g += gn, g2 += gn * gn;
    }
  }
};

/// One cooling replica; one line per sample.
void cool(double e, int n_side, double cf, double steps, std::uint64_t seed, double t_max, int samples) {
  const Box3d b{.n_side = n_side, .phi = 0.05, .e = e, .contact_fraction = cf, .steps = steps, .seed = seed};
  auto dem = makeBox3d(b);
  const double n = static_cast<double>(dem->parcels().size());
  const double side = std::cbrt(n / numberDensity3(0.05));
  const int cells = std::max(1, static_cast<int>(std::lround(n_side / 3.0)));  // ~27 per cell
  const double e_int = integratedRestitution(b);
  const double th_g0 = temperature3d(*dem), th_l0 = localTemperature3d(*dem, side, cells);
  const double tau0 = 6.0 / ((1.0 - e_int * e_int) * enskogFrequency(0.05, th_l0));
  std::printf(
      "# e %g N %g cf %g steps %g seed %llu e_int %.6f cells %d side/d %.3f theta_g0 %.6e theta_l0 %.6e tau0 "
      "%.6e dt %.4e\n",
      e, n, cf, steps, static_cast<unsigned long long>(seed), e_int, cells, side / D3, th_g0, th_l0, tau0,
      dem->timeStep());
  std::printf("# g(contact shell) of the elastic start %.4f\n", contactPairCorrelation(*dem, side));
  std::printf(
      "t_tau0 theta_g theta_l theta_l2 collisions nu_ratio zeta_ratio a2 T1 L1 S1 E1 T2 L2 S2 E2 gn_ratio "
      "gn2_ratio e_gas g_contact\n");
  const double t0 = dem->time();
  std::uint64_t c_prev = dem->counters().total_collisions;
  double t_prev = 0.0, ke_prev = kineticEnergyTranslational(*dem), thl_prev = th_l0;
  for (int k = 1; k <= samples; ++k) {
    Impacts imp;
    while (dem->time() - t0 < t_max * tau0 * k / samples) {
      dem->step(dem->timeStep());
      imp.add(*dem, side);
    }
    const double t = dem->time() - t0;
    const double th_g = temperature3d(*dem), th_l = localTemperature3d(*dem, side, cells);
    const double th_l2 = localTemperature3d(*dem, side, std::max(1, cells / 2));
    const std::uint64_t c = dem->counters().total_collisions;
    const double ke = kineticEnergyTranslational(*dem);
    // Interval averages: theta of the interval from sqrt(theta) mean (nu ~ sqrt theta) and theta^{3/2}
    // mean (the loss rate ~ theta^{3/2}), with theta from the two ends (geometric interpolation).
    const double th_mid = std::sqrt(th_l * thl_prev);
    const double dt = t - t_prev;
    const double nu_meas = 2.0 * static_cast<double>(c - c_prev) / (n * dt);
    const double nu_th = enskogFrequency(0.05, th_mid);
    // Loss of sum|v|^2 per time over 3 N theta: the measured cooling rate of the thermal energy.
    const double zeta_meas = (ke_prev - ke) / dt / (3.0 * n * th_mid);
    const double zeta_th = (1.0 - e_int * e_int) * nu_th / 3.0;
    const Modes m1 = modes(*dem, side, 1, th_l), m2 = modes(*dem, side, 2, th_l);
    // Collision-weighted Maxwell pair: <g_n> = sqrt(pi theta), <g_n^2> = 4 theta; per collision the sum of
    // |v|^2 falls by (1 - e^2) g_n^2 / 2.
    const double e_gas = std::sqrt(std::max(0.0, 1.0 - (ke_prev - ke) / (0.5 * imp.g2)));
    std::printf(
        "%.4f %.6e %.6e %.6e %llu %.5f %.5f %.5f %.4f %.4f %.4f %.5f %.4f %.4f %.4f %.5f %.5f %.5f %.6f "
        "%.4f\n",
        t / tau0, th_g / th_g0, th_l / th_l0, th_l2 / th_l0, static_cast<unsigned long long>(c - c_prev),
        nu_meas / nu_th, zeta_meas / zeta_th, sonineA2Measured(*dem), m1.transverse, m1.longitudinal,
        m1.density, m1.energy, m2.transverse, m2.longitudinal, m2.density, m2.energy,
        imp.g / imp.count / std::sqrt(riser::core::PI * th_mid), imp.g2 / imp.count / (4.0 * th_mid), e_gas,
        contactPairCorrelation(*dem, side));
    std::fflush(stdout);
    c_prev = c, t_prev = t, ke_prev = ke, thl_prev = th_l;
  }
}

/// Elastic cube: collision frequency against Enskog (global theta, conserved) and the impact
/// statistics over `times` mean free times.
void elastic(int n_side, double cf, double steps, std::uint64_t seed, double times) {
  const Box3d b{
      .n_side = n_side, .phi = 0.05, .e = 1.0, .contact_fraction = cf, .steps = steps, .seed = seed};
  auto dem = makeBox3d(b);
  const double n = static_cast<double>(dem->parcels().size());
  const double side = std::cbrt(n / numberDensity3(0.05));
  const double theta = temperature3d(*dem), nu = enskogFrequency(0.05, theta);
  const std::uint64_t c0 = dem->counters().total_collisions;
  const double t0 = dem->time();
  Impacts imp;
  double g_sum = 0.0;
  int g_n = 0;
  for (int k = 1; k <= 10; ++k) {
    while (dem->time() - t0 < times / nu * k / 10) {
      dem->step(dem->timeStep());
      imp.add(*dem, side);
    }
    g_sum += contactPairCorrelation(*dem, side), ++g_n;
  }
  const double c = static_cast<double>(dem->counters().total_collisions - c0);
  std::printf(
      "elastic N %g cf %g steps %g seed %llu collisions %.0f nu/nu_E %.5f +- %.5f <gn>/Maxw %.5f <gn2>/Maxw "
      "%.5f g_contact %.4f theta_end/theta0 %.6f\n",
      n, cf, steps, static_cast<unsigned long long>(seed), c, 2.0 * c / (n * (dem->time() - t0)) / nu,
      1.0 / std::sqrt(c), imp.g / imp.count / std::sqrt(riser::core::PI * theta),
      imp.g2 / imp.count / (4.0 * theta), g_sum / g_n, temperature3d(*dem) / theta);
}

/// Two-body collisions drawn as a gas at temperature theta collides: relative velocity from
/// the collision-weighted Maxwell pair distribution (|g| f(g), variance 2 theta per component),
/// impact parameter uniform over the disk pi d^2, onset phase uniform within a step. Returns
/// the effective restitution sqrt(1 - sum loss / sum m* g_n^2/2) and the mean over collisions
/// of the head-on-equivalent e.
void oblique(double e, double cf, double steps, double theta, int samples) {
  const Box3d b{.e = e, .contact_fraction = cf, .steps = steps};
  const double t_c = b.contact_fraction / enskogFrequency(b.phi, THETA3);
  riser::core::RandomStream rng(5, riser::core::Stream::Verification, 1, 0);
  double loss = 0.0, norm = 0.0, loss_head = 0.0;
  const double m = RHO3 * sphereVolume3(), m_eff = 0.5 * m;
  for (int s = 0; s < samples; ++s) {
    // |g| f(g) with f Maxwell (variance 2 theta per component): draw g from f and accept with |g|/g_max.
    double g[3], gm;
    for (;;) {
      for (double& q : g) q = std::sqrt(2.0 * theta) * rng.normal();
      gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (rng.uniform() * 6.0 * std::sqrt(2.0 * theta) < gm) break;
    }
    const double bb = D3 * std::sqrt(rng.uniform());  // impact parameter, uniform over the disk
    // Frame: g along x; the offset along y.
    const double gn = gm * std::sqrt(1.0 - bb * bb / (D3 * D3));
    auto pair = emptyBox3d(b, 20.0 * D3, 20.0 * D3, t_c);
    const double dt = pair->timeStep();
    const double phase = rng.uniform();
    const double s0 = std::sqrt(D3 * D3 - bb * bb) + gm * dt * (3.0 + phase);
    // Particle 1 sits ahead of 0 along +x at distance s0 (y offset bb); 0 moves +g/2, 1 moves -g/2.
    pair->add(
        {{.x = 8.0 * D3, .y = 10.0 * D3, .u = 0.5 * gm, .diameter = D3, .density = RHO3, .z = 10.0 * D3}});
    pair->add({{.x = 8.0 * D3 + s0,
                .y = 10.0 * D3 + bb,
                .u = -0.5 * gm,
                .diameter = D3,
                .density = RHO3,
                .z = 10.0 * D3}});
    const double ke0 = 0.5 * m * 2.0 * (0.25 * gm * gm);
    const double t_end = (3.0 + phase + 2.0) * dt + 2.0 * t_c;
    while (pair->time() < t_end) pair->step(dt);
    const auto& p = pair->parcels();
    double ke = 0.0;
    for (std::size_t k = 0; k < 2; ++k)
      ke += 0.5 * m * (p.u()[k] * p.u()[k] + p.v()[k] * p.v()[k] + p.w()[k] * p.w()[k]);
    loss += ke0 - ke;
    norm += 0.5 * m_eff * gn * gn;
    loss_head += (1.0 - e * e) * 0.5 * m_eff * gn * gn;
  }
  std::printf("oblique e %g cf %g steps %g theta/theta0 %g samples %d: e_eff %.6f (1-e_eff^2)/(1-e^2) %.5f\n",
              e, cf, steps, theta / THETA3, samples, std::sqrt(1.0 - loss / norm), loss / loss_head);
}

/// The monolayer's HaffLong fit (cooling_box.hpp haffTauRatio) with the in-plane temperature
/// taken globally and relative to the mean of each of c x c cells (pooled, unbiased).
void haff2dLocal(int n_side, double e, double cf, std::uint64_t seed, int c) {
  auto dem = makeBox(n_side, e, seed, cf);
  const double side = std::sqrt(n_side * n_side / numberDensity(PHI));
  auto local = [&] {
    const auto& p = dem->parcels();
    std::vector<double> n(c * c, 0.0), su(n), sv(n), s2(n);
    for (std::size_t k = 0; k < p.size(); ++k) {
      auto cell = [&](double q) { return std::clamp(static_cast<int>(q / side * c), 0, c - 1); };
      const int b = cell(p.x()[k]) + c * cell(p.y()[k]);
      n[b] += 1.0, su[b] += p.u()[k], sv[b] += p.v()[k], s2[b] += p.u()[k] * p.u()[k] + p.v()[k] * p.v()[k];
    }
    double num = 0.0, dof = 0.0;
    for (std::size_t b = 0; b < n.size(); ++b) {
      if (n[b] < 2.0) continue;
      num += s2[b] - (su[b] * su[b] + sv[b] * sv[b]) / n[b];
      dof += 2.0 * (n[b] - 1.0);
    }
    return num / dof;
  };
  const double g0 = inPlaneTemperature(*dem), l0 = local();
  const double tau_g = 4.0 / ((1.0 - e * e) * collisionFrequency(PHI, g0));
  const double tau_l = 4.0 / ((1.0 - e * e) * collisionFrequency(PHI, l0));
  const double t0 = dem->time();
  double sxx = 0.0, sxy_g = 0.0, sxy_l = 0.0;
  for (int k = 1; k <= 30; ++k) {
    while (dem->time() - t0 < 1.5 * tau_g * k / 30) dem->step(dem->timeStep());
    const double t = dem->time() - t0;
    sxx += t * t;
    sxy_g += t * (std::sqrt(g0 / inPlaneTemperature(*dem)) - 1.0);
    sxy_l += t * (std::sqrt(l0 / local()) - 1.0);
  }
  std::printf("haff2d n_side %d e %g cf %g seed %llu cells %d tau_ratio global %.5f local %.5f\n", n_side, e,
              cf, static_cast<unsigned long long>(seed), c, sxx / sxy_g / tau_g, sxx / sxy_l / tau_l);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "restitution") {
    const double e = std::atof(argv[2]), steps = std::atof(argv[3]);
    const Box3d b{.e = e, .steps = steps};
    std::printf("# e=%g steps=%g integratedRestitution=%.6f\n", e, steps, integratedRestitution(b));
    double s1 = 0.0, s2 = 0.0;
    const int n = 200;
    for (int i = 0; i < n; ++i) {
      const double ph = (i + 0.5) / n;
      const double ei = headOnRestitution(b, ph);
      s1 += ei / n, s2 += (1.0 - ei * ei) / n;
      if (i % 10 == 0) std::printf("%.4f %.6f\n", ph, ei);
    }
    std::printf("# mean e %.6f, mean 1-e^2 %.6f -> e_eff %.6f ; analytic 1-e^2 %.6f\n", s1, s2,
                std::sqrt(1.0 - s2), 1.0 - e * e);
    return 0;
  }
  if (what == "cool" && argc >= 9) {
    cool(std::atof(argv[2]), std::atoi(argv[3]), std::atof(argv[4]), std::atof(argv[5]),
         std::strtoull(argv[6], nullptr, 10), std::atof(argv[7]), std::atoi(argv[8]));
    return 0;
  }
  if (what == "elastic" && argc >= 7) {
    elastic(std::atoi(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::strtoull(argv[5], nullptr, 10),
            std::atof(argv[6]));
    return 0;
  }
  if (what == "oblique" && argc >= 7) {
    oblique(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]) * THETA3,
            std::atoi(argv[6]));
    return 0;
  }
  if (what == "haff2dlocal" && argc >= 7) {
    haff2dLocal(std::atoi(argv[2]), std::atof(argv[3]), std::atof(argv[4]),
                std::strtoull(argv[5], nullptr, 10), std::atoi(argv[6]));
    return 0;
  }
  if (what == "haff2d" && argc >= 6) {  // the monolayer's HaffLong fit (cooling_box.hpp) at any t_c nu0
    const double r = haffTauRatio(std::atoi(argv[2]), std::atof(argv[3]), std::strtoull(argv[5], nullptr, 10),
                                  std::atof(argv[4]));
    std::printf("haff2d n_side %s e %s cf %s seed %s tau_ratio %.5f\n", argv[2], argv[3], argv[4], argv[5],
                r);
    return 0;
  }
  std::fprintf(stderr,
               "usage: dem_haff3d_study restitution | cool | elastic | oblique | haff2d ... (see the file "
               "header)\n");
  return 2;
}
