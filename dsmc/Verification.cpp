#include "dsmc/Verification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agglomeration/CollisionRules.hpp"
#include "agglomeration/InelasticRebound.hpp"
#include "agglomeration/IwadateHorio.hpp"
#include "core/Config.hpp"
#include "dsmc/CollisionSchemes.hpp"
#include "dsmc/PeriodicBox.hpp"
#include "dsmc/ShearMeasurement.hpp"
#include "dsmc/ShearTheory.hpp"
#include "particles/drag/DragLaws.hpp"
#include "particles/drag/TerminalVelocity.hpp"

namespace riser::dsmc::verification {
namespace {

VerificationResult finish(VerificationResult r) {
  r.passed = r.error <= r.tolerance;
  return r;
}

double tolerance(const core::Node& v, double def) {
  return v.number("tolerance", def, core::Range::positive(),
                  "pass/fail tolerance (derivation in docs/dsmc.md)");
}

// 1. Elastic box: collisions per particle per second vs 2 f_c (seed 000 Eq. 19).
VerificationResult collisionFrequency(core::Config& cfg) {
  const core::Node v = cfg.root().child("verification");
  const double per_particle = v.number("collisions_per_particle", 2.0, core::Range::positive(),
                                       "simulated collisions per particle (sets the statistics)");
  const double tol = tolerance(v, 0.02);
  agglomeration::InelasticRebound elastic(1.0);
  PeriodicBox box(cfg.root(), elastic);
  const double nu_theory = box.theoryCollisionsPerParticle();
  box.runUntil(per_particle / nu_theory);
  const auto events = static_cast<double>(box.phase().collisions().counters().total_collisions);
  const double n = static_cast<double>(box.phase().parcels().size());
  const double nu = 2.0 * events / (n * box.time());
  VerificationResult r{
      "collision_frequency", nu, nu_theory, std::abs(nu / nu_theory - 1.0), tol, false, {}, {}, {}};
  r.description = fmt::format(
      "collisions per particle per second, eps_s = {:.4g}, g0 = {}, scheme {}: {:.0f} events, Poisson "
      "1-sigma {:.2f}%",
      box.solidsFraction(), box.phase().collisions().params().enskog ? "Carnahan-Starling" : "1",
      box.phase().collisions().scheme().name(), events, 100.0 / std::sqrt(std::max(events, 1.0)));
  return finish(r);
}

// 2. Haff's law with the homogeneous cooling state's cooling rate: theta(t)/theta0 =
// 1/(1 + t/tau)^2, tau = tau0/(1 + 3 a2/16), tau0 = 6/((1 - e^2) nu0) (docs/dsmc.md; a2 and the
// factor from van Noije & Ernst 1998, d = 3).
VerificationResult haff(core::Config& cfg) {
  const core::Node v = cfg.root().child("verification");
  const double horizon = v.number("tau0_multiples", 10.0, core::Range::positive(), "run to this many tau0");
  const long samples = v.integer("samples", 20, core::Range::closed(1, 1000), "comparison times");
  const double tol = tolerance(v, 0.03);
  const double e = cfg.root().child("particles").number("restitution", 0.6, core::Range::restitution());
  agglomeration::InelasticRebound rule(e);
  PeriodicBox box(cfg.root(), rule);
  const double theta0 = box.collisionCellTemperature();
  const double tau0 = 6.0 / ((1.0 - e * e) * box.theoryCollisionsPerParticle());
  const double a2 = sonineA2(e, 3), tau = tau0 / sonineCoolingFactor(a2);
  double worst = 0.0, at_measured = 1.0, at_theory = 1.0, a2_sum = 0.0, a2_count = 0.0;
  std::vector<std::array<double, 3>> series{{0.0, 1.0, 1.0}};
  for (long k = 1; k <= samples; ++k) {
    const double t = horizon * tau0 * static_cast<double>(k) / static_cast<double>(samples);
    box.runUntil(t);
    const double ratio = box.collisionCellTemperature() / theta0;
    const double theory = 1.0 / ((1.0 + t / tau) * (1.0 + t / tau));
    series.push_back({t / tau0, ratio, theory});
    if (std::abs(ratio / theory - 1.0) >= worst) {
      worst = std::abs(ratio / theory - 1.0);
      at_measured = ratio;
      at_theory = theory;
    }
    if (t >= 2.0 * tau0) {  // a2 relaxes from the Maxwellian start within a few collisions
      a2_sum += box.collisionCellSonineA2();
      a2_count += 1.0;
    }
  }
  VerificationResult r{"haff", at_measured, at_theory, worst, tol, false, {}, series, {}};
  r.details = {{"a2_theory", a2}, {"a2_measured", a2_count > 0.0 ? a2_sum / a2_count : 0.0}};
  r.description = fmt::format(
      "collision-cell theta/theta0 vs 1/(1+t/tau)^2, tau = tau0/(1 + 3 a2/16), for e = {}, worst of {} "
      "times up to {} tau0 (tau0 = {:.4g} s); Sonine a2 = {:.4f} (van Noije & Ernst, d = 3), measured "
      "{:.4f} after 2 tau0; {} parcels, {} particle steps",
      e, samples, horizon, tau0, a2, r.details.at("a2_measured"), box.phase().parcels().size(),
      box.phase().stepIndex());
  return finish(r);
}

// 3. Elastic collisions drive any distribution to the Maxwellian: kurtosis 3 per component.
VerificationResult maxwellian(core::Config& cfg) {
  const core::Node v = cfg.root().child("verification");
  const double per_particle = v.number("collisions_per_particle", 15.0, core::Range::positive(),
                                       "simulated collisions per particle before measuring");
  const double tol = tolerance(v, 0.05);
  agglomeration::InelasticRebound elastic(1.0);
  PeriodicBox box(cfg.root(), elastic);
  box.runUntil(per_particle / box.theoryCollisionsPerParticle());
  const auto& p = box.phase().parcels();
  double worst = 3.0;
  for (const auto comp : {p.u(), p.v(), p.w()}) {
    double m1 = 0.0, m2 = 0.0, m4 = 0.0;
    for (const double c : comp) m1 += c;
    m1 /= static_cast<double>(comp.size());
    for (const double c : comp) {
      const double d2 = (c - m1) * (c - m1);
      m2 += d2;
      m4 += d2 * d2;
    }
    const double kurt = m4 * static_cast<double>(comp.size()) / (m2 * m2);
    if (std::abs(kurt - 3.0) > std::abs(worst - 3.0)) worst = kurt;
  }
  VerificationResult r{"maxwellian", worst, 3.0, std::abs(worst - 3.0), tol, false, {}, {}, {}};
  r.description = fmt::format(
      "worst velocity-component kurtosis after {} collisions per particle from a {} start; "
      "{} parcels, standard error sqrt(24/N) = {:.4f}",
      per_particle, box.params().uniform ? "uniform" : "Maxwellian", p.size(),
      std::sqrt(24.0 / static_cast<double>(p.size())));
  return finish(r);
}

// 1b. The same in a 3D periodic cube with sub-cells through the depth (issue #19).
VerificationResult collisionFrequency3d(core::Config& cfg) {
  VerificationResult r = collisionFrequency(cfg);
  r.name = "collision_frequency_3d";
  return r;
}

// 2b. Haff's law in a 3D periodic cube (issue #19).
VerificationResult haff3d(core::Config& cfg) {
  VerificationResult r = haff(cfg);
  r.name = "haff_3d";
  return r;
}

// 9. Rebounds on the front and back walls of an elastic slab against the kinetic-theory wall
// flux: the centres that reach a wall per unit area and time are n <w+> = n sqrt(theta_z /
// (2 pi)) (Chapman & Cowling 1970, sec. 3.42, for a Maxwellian), with n the centres' number
// density next to the wall, N/(L^2 (depth - d)) (they fill [d/2, depth - d/2]) and theta_z
// the variance of w. Counted per parcel: hits = 2 faces x L^2 x (n/W) sqrt(theta_z/(2 pi)) t.
VerificationResult faceWallFlux(core::Config& cfg) {
  const core::Node v = cfg.root().child("verification");
  const double crossings = v.number("crossings_per_parcel", 4.0, core::Range::positive(),
                                    "expected wall hits per parcel (sets the statistics)");
  const long samples = v.integer("samples", 10, core::Range::closed(1, 1000), "times theta_z is averaged over");
  const double sigmas = v.number("sigmas", 4.0, core::Range::positive(), "tolerance in Poisson standard errors");
  agglomeration::InelasticRebound elastic(1.0);
  PeriodicBox box(cfg.root(), elastic);
  const auto& grid = box.phase().grid();
  const double weight = box.phase().particles().real_per_parcel, area = grid.width * grid.height;
  const double n = static_cast<double>(box.phase().parcels().size());
  // Per-parcel hit rate 2 sqrt(theta_z/(2 pi))/(depth - d); run until `crossings` each.
  const double rate0 = 2.0 * std::sqrt(box.depthTemperature() / (2.0 * core::PI)) /
                       (grid.depth - box.phase().particles().diameter);
  const double t_end = crossings / rate0;
  double theta_sum = 0.0;
  for (long k = 1; k <= samples; ++k) {
    box.runUntil(t_end * static_cast<double>(k) / static_cast<double>(samples));
    theta_sum += box.depthTemperature();
  }
  const double theta_z = theta_sum / static_cast<double>(samples);
  const auto hits = static_cast<double>(box.phase().boundaries().faceWallHits());
  const double expected = 2.0 * area * box.faceNumberDensity() / weight * std::sqrt(theta_z / (2.0 * core::PI)) * t_end;
  const double sd = 1.0 / std::sqrt(expected);
  VerificationResult r{"face_wall_flux", hits, expected, std::abs(hits / expected - 1.0), sigmas * sd, false, {}, {}, {}};
  r.details = {{"theta_z", theta_z}, {"parcels", n}};
  r.description = fmt::format(
      "front/back wall hits of an elastic slab of depth {:.3g} d vs 2 L^2 (n/W) sqrt(theta_z/(2 pi)) t, "
      "n = N/(L^2 (depth - d)); {:.0f} hits expected, Poisson 1-sigma {:.2f}%, tolerance {} sigma; "
      "{:.0f} parcels, {} particle steps",
      grid.depth / box.phase().particles().diameter, expected, 100.0 * sd, sigmas, n, box.phase().stepIndex());
  return finish(r);
}

// 10. Steady simple shear with Lees-Edwards images: theta/(gamma d)^2 of the peculiar velocities
// against the Grad solution of the Boltzmann USF with the rate times chi (docs/dsmc.md, "Simple
// shear", S1-S7), block-averaged; tolerance = sigmas standard errors + the theory's accuracy:
// the first Sonine truncation (theory_accuracy, 1.6 %: the elastic hard-sphere viscosity's
// first approximation against the converged one) plus |P_zz - P_yy|/p, the normal-stress
// difference the 13-moment closure sets to zero, measured in the same run.
VerificationResult simpleShear(core::Config& cfg) {
  const core::Node v = cfg.root().child("verification");
  ShearRunParams run;
  run.transient = v.number("transient_collisions", run.transient, core::Range::positive(),
                           "collisions per particle (at the theory's theta) before averaging");
  run.block =
      v.number("block_collisions", run.block, core::Range::positive(), "collisions per particle per block");
  run.blocks = v.integer("blocks", run.blocks, core::Range::closed(2, 10000), "averaging blocks");
  run.profile_bins =
      v.integer("profile_bins", run.profile_bins, core::Range::closed(1, 1000), "bins across y");
  const double sigmas = v.number("sigmas", 4.0, core::Range::positive(),
                                 "statistical part of the tolerance, in standard errors");
  const double truncation = v.number("theory_accuracy", 0.016, core::Range::closed(0.0, 1.0),
                                     "Sonine truncation part of the Grad solution's accuracy (docs/dsmc.md)");
  const double e = cfg.root().child("particles").number("restitution", 0.6, core::Range::restitution());
  agglomeration::InelasticRebound rule(e);
  PeriodicBox box(cfg.root(), rule);
  const double gamma = box.params().shear_rate;
  if (gamma == 0.0)
    cfg.root().child("box").fail("shear_rate", "the simple_shear case needs box.shear_rate != 0");
  const double phi = box.solidsFraction(), d = box.phase().particles().diameter;
  const double chi = box.phase().collisions().params().enskog ? carnahanStarling(phi) : 1.0;
  const UniformShear grad = gradUniformShear(e, phi, chi), ns = navierStokesUniformShear(e, phi, chi);
  const double scale = gamma * gamma * d * d;
  const double collision_time = 1.0 / collisionsPerParticle(phi, d, chi, grad.theta * scale);
  const ShearMeasurement m = measureShear(box, run, collision_time);
  const double measured = m.theta / scale, se = m.theta_se / m.theta;
  const double accuracy = truncation + std::abs(m.p_zz - m.p_yy) / m.pressure;
  VerificationResult r{"simple_shear",
                       measured,
                       grad.theta,
                       std::abs(measured / grad.theta - 1.0),
                       sigmas * se + accuracy,
                       false,
                       {},
                       {},
                       {}};
  double worst_slip = 0.0;  // largest |<u - u_x(y)>| / its standard error over the bins
  for (std::size_t j = 0; j < m.bin_slip.size(); ++j)
    worst_slip = std::max(worst_slip, std::abs(m.bin_slip[j]) / m.bin_slip_se[j]);
  const double p = m.pressure;
  r.details = {
      {"theta_se_relative", se},
      {"theory_accuracy", accuracy},
      {"theta_navier_stokes", ns.theta},
      {"reduced_shear_measured", gamma / (shearFrequencyPerSqrtTheta(phi, chi, d) * std::sqrt(m.theta))},
      {"reduced_shear_grad", grad.reduced_shear},
      {"pxy_kinetic_over_p", m.p_xy_kinetic / p},
      {"pxy_kinetic_over_p_se", m.p_xy_kinetic_se / p},
      {"pxy_collisional_over_p", m.p_xy_collisional / p},
      {"pxy_collisional_over_p_se", m.p_xy_collisional_se / p},
      {"pxy_grad_over_p", grad.p_xy},
      {"pxx_over_p", m.p_xx / p},
      {"pyy_over_p", m.p_yy / p},
      {"pzz_over_p", m.p_zz / p},
      {"pxx_grad_over_p", grad.p_xx},
      {"pyy_grad_over_p", grad.p_yy},
      {"profile_worst_slip_in_se", worst_slip},
      {"shear_rate", gamma},
      {"parcels_per_subcell", static_cast<double>(box.phase().parcels().size()) /
                                  static_cast<double>(box.phase().collisions().binning().bins())},
      {"theta", m.theta}};
  r.description = fmt::format(
      "steady theta/(gamma d)^2 of the peculiar velocities, e = {}, phi = {:.4g}, chi = {:.4g}, gamma = "
      "{:.4g} 1/s, vs "
      "the Grad solution {:.4g} (Navier-Stokes {:.4g}); {} blocks of {} collisions after {}, standard error "
      "{:.2f}%, tolerance {} se + {:.2f}% theory (Sonine {:.1f}% + |P_zz - P_yy|/p); P_xy/p = {:.4f} kinetic "
      "(Grad {:.4f}) + {:.2g} +- {:.2g} "
      "collisional; P_xx, P_yy, P_zz / p = {:.4f}, {:.4f}, {:.4f} (Grad {:.4f}, {:.4f}); mean-profile bins "
      "within {:.2f} se of u_x = gamma (y - L_y/2); {} parcels, {} particle steps",
      e, phi, chi, gamma, grad.theta, ns.theta, run.blocks, run.block, run.transient, 100.0 * se, sigmas,
      100.0 * accuracy, 100.0 * truncation, m.p_xy_kinetic / p, grad.p_xy, m.p_xy_collisional / p,
      m.p_xy_collisional_se / p, m.p_xx / p, m.p_yy / p, m.p_zz / p, grad.p_xx, grad.p_yy, worst_slip,
      box.phase().parcels().size(), box.phase().stepIndex());
  return finish(r);
}

// 10b. The same in a 3D periodic cube (issue #19).
VerificationResult simpleShear3d(core::Config& cfg) {
  VerificationResult r = simpleShear(cfg);
  r.name = "simple_shear_3d";
  return r;
}

/// A single parcel falling from rest in quiescent gas (no pressure gradient).
struct Settling {
  double measured = 0.0, root = 0.0, stokes = 0.0, reynolds = 0.0;
  bool stokes_law = false;  ///< the law's D is 3 pi mu d at U_t: Stokes' law is its closed form
  std::string law;
};

Settling settle(core::Config& cfg) {
  const core::Node root = cfg.root();
  const core::Node v = root.child("verification");
  const double rho_g = v.quantity("gas_density", "kg/m^3", 1.2, core::Range::positive(), "gas density");
  const double mu_g = v.quantity("gas_viscosity", "Pa s", 1.5e-5, core::Range::positive(), "gas viscosity");
  const double relax = v.number("relaxation_times", 60.0, core::Range::positive(), "run this many m/D");
  DsmcStepSetup setup;
  setup.particles = particles::ParticleParams::fromYaml(root.child("particles"));
  setup.drag = particles::makeDragLaw(root.child("particles").child("drag"));
  const double d = setup.particles.diameter, m = setup.particles.mass(), g = core::STANDARD_GRAVITY;
  const double big = 1.0;  // m: the parcel never reaches a side in the run
  setup.grid = core::Grid::uniform(3, 3, big, big, d);
  setup.sides = core::Boundaries::periodicBox();
  setup.scheme = makeCollisionScheme(root.child("collision"));  // a single parcel: model none
  agglomeration::InelasticRebound rule(1.0);
  setup.rule = &rule;
  setup.gravity = {0.0, -g};
  Settling s;
  s.law = std::string(setup.drag->name());
  // The root of D(v) v = m g the simulation must reach (no buoyancy: QuiescentGas has no
  // hydrostatic gradient), and Stokes' closed form.
  s.root = particles::terminalVelocity(*setup.drag, {rho_g, mu_g, d, m * g});
  s.stokes = m * g / (3.0 * core::PI * mu_g * d);
  s.reynolds = rho_g * d * s.root / mu_g;
  const particles::DragInput at_root = particles::makeDragInput(rho_g, mu_g, d, 1.0, s.root);
  s.stokes_law =
      std::abs(setup.drag->coefficient(at_root) / particles::stokesCoefficient(at_root) - 1.0) < 1e-12;
  const double tau = m / setup.drag->coefficient(at_root);
  gas::QuiescentGas gas(setup.grid, rho_g, mu_g, true, true);
  const double dt = setup.particles.time_step;
  DsmcStep phase(std::move(setup));
  phase.parcels().add(
      particles::ParcelState{0.5 * big, 0.5 * big, 0.0, 0.0, 0.0, d, phase.particles().density, 1.0});
  const auto steps = static_cast<long>(std::ceil(relax * tau / dt));
  for (long k = 0; k < steps; ++k) phase.step(gas.view(), dt);
  s.measured = -phase.parcels().v()[0];
  return s;
}

// 5a. Terminal velocity of the configured drag law vs the root of D(v) v = m g
// (particles::terminalVelocity); where the law is Stokes' at U_t, vs the closed form
// m g / (3 pi mu d), which the root must match too (a check of the solver itself).
VerificationResult terminalVelocity(core::Config& cfg) {
  const double tol = tolerance(cfg.root().child("verification"), 0.005);
  const Settling s = settle(cfg);
  const double expected = s.stokes_law ? s.stokes : s.root;
  const double root_error = std::abs(s.root / expected - 1.0);
  VerificationResult r{"terminal_velocity",
                       s.measured,
                       expected,
                       std::max(std::abs(s.measured / expected - 1.0), root_error),
                       tol,
                       false,
                       {},
                       {},
                       {}};
  r.description =
      s.stokes_law
          ? fmt::format(
                "settling speed of one parcel, drag law {}, Re = {:.3g}, vs Stokes' law m g / (3 pi "
                "mu d); the solver's root differs from it by {:.2g}",
                s.law, s.reynolds, root_error)
          : fmt::format("settling speed of one parcel, drag law {}, Re = {:.3g}, vs the root of D(v) v = m g",
                        s.law, s.reynolds);
  return finish(r);
}

// 5b. Stokes' law v = m g / (3 pi mu d) at Re < 1e-3.
VerificationResult stokesSettling(core::Config& cfg) {
  const double tol = tolerance(cfg.root().child("verification"), 0.05);
  const Settling s = settle(cfg);
  VerificationResult r{
      "stokes_settling", s.measured, s.stokes, std::abs(s.measured / s.stokes - 1.0), tol, false, {}, {}, {}};
  r.description = fmt::format(
      "settling speed, drag law {}, vs particles::Stokes m g/(3 pi mu d) at Re = {:.3g}", s.law, s.reynolds);
  r = finish(r);
  r.passed = r.passed && s.reynolds < 1e-3;
  return r;
}

// 8. First DSMC step of a Maxwellian box with iwadate_horio: the fraction of accepted
// collisions that agglomerate is P(g_n <= v_cr) = 1 - exp(-v_cr^2 / (4 theta)), since the
// collision-weighted normal relative speed has density (g_n / 2 theta) exp(-g_n^2 / 4 theta).
VerificationResult agglomerationFraction(core::Config& cfg) {
  const core::Node root = cfg.root();
  const core::Node v = root.child("verification");
  const long replicas =
      v.integer("replicas", 10, core::Range::closed(1, 1000), "independent first steps (seeds)");
  const double tol = tolerance(v, 0.01);
  const core::Node particles = root.child("particles");
  const auto pp = particles::ParticleParams::fromYaml(particles);
  agglomeration::IwadateHorioParams ih;
  const auto cohesion = root.child("cohesion");
  ih.hamaker = cohesion.quantity("hamaker", "J", ih.hamaker, core::Range::positive(), "Hamaker constant A");
  ih.contact_distance =
      cohesion.quantity("contact_distance", "m", ih.contact_distance, core::Range::positive(), "z0");
  ih.limiting_contact_pressure = cohesion.quantity(
      "limiting_contact_pressure", "Pa", ih.limiting_contact_pressure, core::Range::positive(), "P_p");
  ih.restitution = pp.restitution;
  ih.density = pp.density;
  const agglomeration::IwadateHorio rule(ih);
  const double v_cr = rule.criticalVelocity(pp.diameter);
  // Replicas redraw the Maxwellian and take one step each: every counted collision is a
  // first-step collision of an uncorrelated state. (Within one step, pairs that already
  // collided meet again with a reduced relative speed: an O(nu dt) excess of sticking, so
  // the step is kept at 1 % of the collision time.)
  PeriodicBox box(root, rule);
  double theta_sum = 0.0;
  for (long r = 0; r < replicas; ++r) {
    if (r > 0) box.drawVelocities(static_cast<std::uint64_t>(r));
    theta_sum += box.granularTemperature();
    box.step();
  }
  const double theta = theta_sum / static_cast<double>(replicas);
  const auto events = box.phase().collisions().counters().total_collisions;
  const auto sticking = box.phase().collisions().counters().total_sticking;
  const double measured = static_cast<double>(sticking) / static_cast<double>(events);
  const double theory = 1.0 - std::exp(-v_cr * v_cr / (4.0 * theta));
  VerificationResult res{
      "agglomeration_fraction", measured, theory, std::abs(measured - theory), tol, false, {}, {}, {}};
  res.description = fmt::format(
      "sticking fraction of first-step collisions, v_cr = {:.4g} m/s (seed 000 Eq. "
      "14), v_cr/sqrt(theta) = {:.4g}; {} events, binomial sd {:.4f} (absolute error)",
      v_cr, v_cr / std::sqrt(theta), events,
      std::sqrt(theory * (1.0 - theory) / static_cast<double>(events)));
  return finish(res);
}

}  // namespace

const VerificationRegistry& verificationCases() {
  // The explicit list, one line per case, in the order `riser verify` runs them.
  static const VerificationRegistry registry{
      {"agglomeration_fraction", &agglomerationFraction},
      {"collision_frequency", &collisionFrequency},
      {"collision_frequency_3d", &collisionFrequency3d},
      {"face_wall_flux", &faceWallFlux},
      {"haff", &haff},
      {"haff_3d", &haff3d},
      {"maxwellian", &maxwellian},
      {"simple_shear", &simpleShear},
      {"simple_shear_3d", &simpleShear3d},
      {"stokes_settling", &stokesSettling},
      {"terminal_velocity", &terminalVelocity},
  };
  return registry;
}

VerificationResult runVerification(const std::string& name, core::Config& cfg) {
  return verificationCases().create(name, cfg);
}

}  // namespace riser::dsmc::verification
