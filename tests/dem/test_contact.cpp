// Two-particle verification of the contact laws: head-on restitution and contact duration
// against the analytic oscillator solutions, and the sliding / sticking limits of an
// oblique impact (seed 001 Table 1 particle and contact parameters).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/Config.hpp"
#include "core/Hdf5.hpp"
#include "dem_test_util.hpp"
#include "dem/ContactLaw.hpp"

namespace riser::dem {
namespace {
using test::DIAMETER;

struct HeadOn {
  double restitution = 0.0;  ///< -(g_n after)/(g_n before)
  double duration = 0.0;     ///< contact time from the interpolated overlap zero crossings, s
  double measured_steps = 0.0;
};

/// Two equal particles approaching along x at relative speed g; runs until they separate.
HeadOn headOn(std::unique_ptr<ContactLaw> law, double g, double steps_per_contact) {
  const double side = 40.0 * DIAMETER;
  DemStep dem(test::periodicSetup(side, std::move(law), steps_per_contact));
  const double gap = 0.2 * DIAMETER;
  dem.add({{.x = 0.5 * side - 0.5 * DIAMETER - 0.5 * gap, .y = 0.5 * side, .u = 0.5 * g, .diameter = DIAMETER,
            .density = test::DENSITY}});
  dem.add({{.x = 0.5 * side + 0.5 * DIAMETER + 0.5 * gap, .y = 0.5 * side, .u = -0.5 * g, .diameter = DIAMETER,
            .density = test::DENSITY}});
  const double dt = dem.timeStep();
  HeadOn out;
  double prev = test::overlapAlongX(dem), t_start = -1.0;
  for (int n = 0; n < 10000000; ++n) {
    dem.step(dt);
    const double now = test::overlapAlongX(dem);
    if (prev <= 0.0 && now > 0.0) t_start = dem.time() - dt * now / (now - prev);
    if (t_start >= 0.0 && prev > 0.0 && now <= 0.0) {
      out.duration = dem.time() - dt * (-now) / (prev - now) - t_start;
      break;
    }
    prev = now;
  }
  const auto u = dem.parcels().u();
  out.restitution = (u[1] - u[0]) / g;
  out.measured_steps = out.duration / dt;
  return out;
}

// Velocity Verlet: the elastic part has a phase error O((omega dt)^2) and the dashpot sees
// the half-step velocity, an O(omega dt (1 - e^2)) error in the dissipated energy. With 200
// steps per contact (omega dt = pi/200) both are < 2e-3 of e, well inside the 1% required.
constexpr double STEPS = 200.0;
constexpr double TOL = 0.01;

class HeadOnRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HeadOnRestitution, LinearSpringDashpotReturnsInputRestitution) {
  const double e = GetParam();
  const HeadOn r = headOn(test::linearLaw(e), 0.5, STEPS);
  EXPECT_NEAR(r.restitution, e, TOL * e);
  RecordProperty("e_measured", std::to_string(r.restitution));
}

TEST_P(HeadOnRestitution, HertzMindlinReturnsInputRestitution) {
  const double e = GetParam();
  const HeadOn r = headOn(test::hertzLaw(e), 0.5, STEPS);
  EXPECT_NEAR(r.restitution, e, TOL * e);
  RecordProperty("e_measured", std::to_string(r.restitution));
}

// seed 002 Eq. (14)'s coefficient: the simulation must reproduce the restitution of the
// dimensionless damped-Hertz ODE with alpha = sqrt(5) beta (an independent RK4 solve).
TEST_P(HeadOnRestitution, HertzSeedDampingFollowsItsOde) {
  const double e = GetParam();
  const double expected = hertzRestitution(std::sqrt(5.0) * dampingRatio(e));
  const HeadOn r = headOn(test::hertzLaw(e, false), 0.5, STEPS);
  EXPECT_NEAR(r.restitution, expected, TOL * expected);
  RecordProperty("seed002_restitution", std::to_string(r.restitution));
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HeadOnRestitution, ::testing::Values(0.96, 0.86, 0.5, 0.3));

TEST(ContactDuration, LinearMatchesDampedOscillator) {
  // t_c = pi / sqrt(k/m* - (c/2m*)^2), seed 001 Table 1 k_n = 1600 N/m, e_n = 0.96.
  const double e = 0.96, k = 1600.0, m_eff = 0.5 * test::particleMass();
  const double zeta = dampingRatio(e);
  const double eta = 2.0 * zeta * std::sqrt(m_eff * k) / (2.0 * m_eff);
  const double expected = core::PI / std::sqrt(k / m_eff - eta * eta);
  const HeadOn r = headOn(test::linearLaw(e), 0.5, STEPS);
  // Zero crossings interpolated linearly: error O(dt^2 a) per crossing << 1% of t_c.
  EXPECT_NEAR(r.duration, expected, 0.01 * expected);
  RecordProperty("duration_ratio", std::to_string(r.duration / expected));
}

TEST(ContactDuration, HertzMatchesElasticHertz) {
  // Elastic Hertz t_c = 2.87 (m*^2 / (R* E*^2 v))^{1/5} (the constant 2.868 is
  // 2 sqrt(pi) Gamma(7/5)/Gamma(9/10) (15/16)^{2/5}); e = 1 so no damping shifts it.
  for (double v : {0.1, 1.0, 5.0}) {
    HertzMindlinParams p;
    p.restitution = 1.0;
    const HertzMindlin law(p);
    const double m_eff = 0.5 * test::particleMass(), r_eff = 0.25 * DIAMETER, e_eff = law.effectiveModulus();
    const double expected = 2.87 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
    DemStepSetup probe = test::periodicSetup(40 * DIAMETER, test::hertzLaw(1.0), STEPS);
    probe.dem.impact_speed = v;  // step from t_c at this speed
    const double side = 40.0 * DIAMETER;
    DemStep dem(std::move(probe));
    const double gap = 0.2 * DIAMETER;
    dem.add({{.x = 0.5 * side - 0.5 * DIAMETER - 0.5 * gap, .y = 0.5 * side, .u = 0.5 * v,
              .diameter = DIAMETER, .density = test::DENSITY}});
    dem.add({{.x = 0.5 * side + 0.5 * DIAMETER + 0.5 * gap, .y = 0.5 * side, .u = -0.5 * v,
              .diameter = DIAMETER, .density = test::DENSITY}});
    double prev = test::overlapAlongX(dem), t0 = -1.0, tc = 0.0;
    const double dt = dem.timeStep();
    while (tc == 0.0) {
      dem.step(dt);
      const double now = test::overlapAlongX(dem);
      if (prev <= 0.0 && now > 0.0) t0 = dem.time() - dt * now / (now - prev);
      if (t0 >= 0.0 && prev > 0.0 && now <= 0.0) tc = dem.time() - dt * (-now) / (prev - now) - t0;
      prev = now;
    }
    // 2.87 vs 2.868: 0.07%; discretisation as above; so 1%.
    EXPECT_NEAR(tc, expected, 0.01 * expected) << "v = " << v;
    RecordProperty("duration_ratio_v" + std::to_string(v), std::to_string(tc / expected));
    EXPECT_NEAR(dem.contactDuration(), tc, 0.01 * tc);
    const double u = dem.parcels().u()[1] - dem.parcels().u()[0];
    EXPECT_NEAR(u, v, 1e-3 * v);  // elastic: energy conserved
  }
}

/// Oblique impact of two equal spheres without spin: normal speed g_n, tangential g_t (y).
/// Returns the change of the rotational part r (omega_i + omega_j) of the contact-point
/// velocity. Only the tangential force has a torque, so this measures the tangential impulse
/// exactly, whatever the direction of the normal impulse; the spring is 1000x seed 001's
/// so that the line of centres turns by only g_t t_c / d < 2e-3 rad during the contact and
/// the impulsive (fixed-normal) theory applies.
double obliqueSpinChange(double mu, double g_n, double g_t, double e_n, double e_t) {
  const double side = 40.0 * DIAMETER;
  DemStep dem(test::periodicSetup(side, test::linearLaw(e_n, mu, e_t, 1.6e6), STEPS));
  const double gap = 1e-4 * DIAMETER;  // the contact starts at once, on the x axis
  const double x0 = 0.5 * side - 0.5 * DIAMETER - 0.5 * gap, x1 = 0.5 * side + 0.5 * DIAMETER + 0.5 * gap;
  dem.add({{.x = x0, .y = 0.5 * side, .u = 0.5 * g_n, .v = 0.5 * g_t, .diameter = DIAMETER, .density = test::DENSITY}});
  dem.add({{.x = x1, .y = 0.5 * side, .u = -0.5 * g_n, .v = -0.5 * g_t, .diameter = DIAMETER, .density = test::DENSITY}});
  bool touched = false;
  for (int n = 0; n < 1000000; ++n) {
    dem.step(dem.timeStep());
    const bool now = dem.touchingContacts() > 0;
    if (touched && !now) break;
    touched = touched || now;
  }
  // omega x (r n) has the in-plane part omega_z r (-n_y, n_x) = omega_z r t.
  return 0.5 * DIAMETER * (dem.omegaZ()[0] + dem.omegaZ()[1]);
}

TEST(ObliqueImpact, SlidingLimitTransfersCoulombImpulse) {
  // Gross sliding: J_t = mu J_n, J_n = m*(1 + e) g_n. For equal solid spheres the contact-point
  // velocity changes by J_t (1/m* + 2 R^2/I) = (7/2) mu (1 + e) g_n, of which the spin carries
  // J_t 2 R^2 / I = (5/2) mu (1 + e) g_n. Sliding throughout needs g_t > (7/2) mu (1 + e) g_n
  // (1 > 0.51). Errors: friction carries only the compressive part of F_n (the dashpot's
  // tensile tail is O(zeta^2) = 2e-4 of J_n), the turn of the normal (2e-3 rad, changes J_n by
  // O(theta g_t/g_n) = 2e-3) and integration (2e-3): tolerance 1%.
  const double mu = 0.075, e = 0.96, g_n = 1.0, g_t = 1.0;
  const double expected = -2.5 * mu * (1.0 + e) * g_n;
  const double measured = obliqueSpinChange(mu, g_n, g_t, e, 0.33);
  EXPECT_NEAR(measured, expected, 0.01 * std::abs(expected));
  RecordProperty("spin_ratio", std::to_string(measured / expected));
}

TEST(ObliqueImpact, StickingLimitReversesWithTangentialRestitution) {
  // mu = 100: never slides. The stuck contact is an oscillator of mass (2/7) m* whose damped
  // half-period equals the normal contact time (k_t chosen so), so the contact-point velocity
  // goes from g_t to -e_t g_t; the spin carries 5/7 of the change: -(5/7)(1 + e_t) g_t.
  // Errors as above (integration 2e-3, normal turn g_t t_c/d = 1e-4): tolerance 1%.
  const double g_n = 1.0, g_t = 0.05, e_t = 0.33;
  const double expected = -5.0 / 7.0 * (1.0 + e_t) * g_t;
  const double measured = obliqueSpinChange(100.0, g_n, g_t, 0.96, e_t);
  EXPECT_NEAR(measured, expected, 0.01 * std::abs(expected));
  RecordProperty("spin_ratio", std::to_string(measured / expected));
}

TEST(ContactLaws, EveryLawIsSelectableByName) {
  for (const std::string& name : contactLaws().names()) {
    const core::Config cfg = core::Config::fromString("model: " + name + "\n");
    const auto law = makeContactLaw(cfg.root());
    ASSERT_TRUE(law);
    EXPECT_EQ(law->name(), name);
    // Contract: no force at zero overlap and rate, repulsive under compression.
    const PairProperties pair{1e-6, 1e-4, Partner::Particle};
    EXPECT_DOUBLE_EQ(law->normalForce(0.0, 0.0, pair), 0.0);
    EXPECT_GT(law->normalForce(1e-6, 0.0, pair), 0.0);
    EXPECT_GT(law->contactDuration(1.0, pair), 0.0);
  }
  const core::Config bad = core::Config::fromString("model: hooke\n");
  EXPECT_THROW(makeContactLaw(bad.root()), core::ConfigError);
}

TEST(TimeStep, TooLargeStepIsAClearError) {
  DemStepSetup s = test::periodicSetup(40 * DIAMETER, test::linearLaw(0.96), 50.0);
  // Seed 001 Table 1: dt_DEM = 5e-6 s with k_n = 1600 N/m: t_c = 5.0e-5 s -> only 10 steps.
  s.dem.time_step = 5.0e-6;
  try {
    DemStep dem(std::move(s));
    FAIL() << "a step of t_c/10 must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
}

TEST(TimeStep, RayleighRule) {
  DemStepSetup s = test::periodicSetup(40 * DIAMETER, test::hertzLaw(0.96), 50.0);
  s.dem.rule = TimeStepRule::Rayleigh;
  const HertzMindlin law{HertzMindlinParams{}};
  const double g = law.effectiveModulus() * 2.0 * (1.0 - 0.09) / (2.0 * 1.3);  // G = E/(2(1 + nu))
  // seed 002 Eq. (20): dt_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
  const double t_r = core::PI * 0.5 * DIAMETER * std::sqrt(test::DENSITY / g) / (0.1631 * 0.3 + 0.8766);
  DemStep dem(std::move(s));
  EXPECT_NEAR(dem.timeStep(), std::min(0.2 * t_r, dem.maxTimeStep()), 1e-9 * t_r);
}

}  // namespace
}  // namespace riser::dem

namespace riser::dem {
namespace {

/// A particle hitting the wall x = 0 head-on at speed v; returns -u_after/u_before.
double wallRestitution(std::unique_ptr<ContactLaw> law, double v) {
  DemStepSetup s = test::periodicSetup(40 * DIAMETER, std::move(law), STEPS);
  s.sides.left.kind = s.sides.right.kind = core::BoundaryKind::Wall;
  DemStep dem(std::move(s));
  dem.add({{.x = 0.6 * DIAMETER, .y = 20 * DIAMETER, .u = -v, .diameter = DIAMETER, .density = test::DENSITY}});
  for (int n = 0; n < 1000000 && !(dem.counters().total_wall_collisions > 0 && dem.contacts().empty()); ++n)
    dem.step(dem.timeStep());
  return dem.parcels().u()[0] / v;
}

// Issue #24, found by UBSan in the sanitizer build: a wall contact's key (WALL_KEY + side,
// above 2^63) is saved as a negative int64 and must come back from a checkpoint unchanged.
TEST(WallContact, CheckpointKeepsTheWallKey) {
  const auto setup = [] {
    DemStepSetup s = test::periodicSetup(40 * DIAMETER, test::linearLaw(0.96), STEPS);
    s.sides.left.kind = s.sides.right.kind = core::BoundaryKind::Wall;
    return s;
  };
  DemStep dem(setup());
  dem.add({{.x = 0.45 * DIAMETER, .y = 20 * DIAMETER, .u = -0.5, .diameter = DIAMETER, .density = test::DENSITY}});
  dem.step(dem.timeStep());  // overlapping the wall x = 0
  ASSERT_EQ(dem.contacts().size(), 1u);
  ASSERT_EQ(dem.contacts()[0].b, DemStep::WALL_KEY);
  const std::string path = (std::filesystem::temp_directory_path() / "riser_dem_wall_contact.h5").string();
  {
    core::h5::File file(path, core::h5::Mode::Create);
    dem.save(file.id());
  }
  DemStep again(setup());
  core::h5::File file(path, core::h5::Mode::Read);
  again.restore(file.id());
  ASSERT_EQ(again.contacts().size(), 1u);
  EXPECT_EQ(again.contacts()[0].b, DemStep::WALL_KEY);
}

TEST(WallContact, WallRestitutionIsSeed001Value) {
  // Seed 001 Table 1 e_w = 0.86; a wall is m* = m, R* = R; same discretisation bound: 1%.
  const double e_w = 0.86;
  EXPECT_NEAR(wallRestitution(test::linearLaw(0.96), 0.5), e_w, 0.01 * e_w);
  EXPECT_NEAR(wallRestitution(test::hertzLaw(0.96), 0.5), e_w, 0.01 * e_w);
}

TEST(Setup, FromYamlSelectsDemContactAndStep) {
  const core::Config cfg = core::Config::fromString(
      "particles: {diameter: 0.85 mm, density: 2500 kg/m^3}\n"
      "collision:\n  model: dem\n  steps_per_contact: 40\n"
      "  contact: {model: hertz_mindlin, young_modulus: 1e7 Pa, restitution: 0.9}\n");
  const core::Grid grid = core::Grid::uniform(4, 4, 40 * DIAMETER, 40 * DIAMETER, DIAMETER);
  DemStepSetup s = DemStepSetup::fromYaml(cfg.root(), grid, core::Boundaries::periodicBox(), nullptr);
  EXPECT_EQ(s.contact->name(), "hertz_mindlin");
  EXPECT_DOUBLE_EQ(s.dem.steps_per_contact, 40.0);
  EXPECT_DOUBLE_EQ(s.reference_diameter, 0.85e-3);
  DemStep dem(std::move(s));
  EXPECT_NEAR(dem.timeStep() * 40.0, dem.contactDuration(), 1e-12 * dem.contactDuration());
}

}  // namespace
}  // namespace riser::dem
