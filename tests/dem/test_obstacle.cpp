// DEM spheres against geometry.obstacles (issue #22): a body is a wall of the same contact
// law (dem/ObstacleContact.hpp), so a head-on impact on the cylinder rebounds with the wall
// restitution, an oblique one loses the Coulomb impulse of the wall friction, and a JKR
// contact sticks below the analytic sticking velocity of a sphere on a wall.

#include <gtest/gtest.h>

#include <cmath>

#include "core/Obstacle.hpp"
#include "dem_test_util.hpp"

namespace riser::dem {
namespace {
using test::DIAMETER;

constexpr double R_P = 0.5 * DIAMETER;
// A cylinder of 100 particle diameters: its curvature changes R* by R/(R + R_c) = 1 % (the
// model neglects it, dem/ObstacleContact.hpp), and the normal turns by g_t t_c / (R_c + r)
// ~1e-3 rad during an oblique contact (removed below by measuring at the mid-contact normal).
constexpr double D_CYL = 100.0 * DIAMETER;
constexpr double SIDE = 200.0 * DIAMETER;

/// A periodic box with one body at its centre and one particle at angle `angle` on it, a gap
/// of 1e-3 d from touching, moving with normal speed g_n towards the body and tangential g_t.
std::unique_ptr<DemStep> bodyAndParticle(std::unique_ptr<ContactLaw> law, const core::Obstacle& body, double angle, double g_n,
                        double g_t, double steps) {
  DemStepSetup s = test::periodicSetup(SIDE, std::move(law), steps);
  s.grid.obstacles = {body};
  auto dem = std::make_unique<DemStep>(std::move(s));
  const double nx = std::cos(angle), ny = std::sin(angle);
  // Distance rho of the centre from the body's centre along n at which the sphere is 1e-3 d
  // clear of the surface: bisection on the surface query (any shape).
  const double clear = R_P + 1e-3 * DIAMETER;
  double a = 0.0, b = 0.5 * SIDE;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    (body.signedDistance(body.x + m * nx, body.y + m * ny) < clear ? a : b) = m;
  }
  const double rho = 0.5 * (a + b);
  dem->add({{.x = body.x + rho * nx, .y = body.y + rho * ny, .u = -g_n * nx - g_t * ny, .v = -g_n * ny + g_t * nx,
            .diameter = DIAMETER, .density = test::DENSITY}});
  return dem;
}

/// Velocity after one contact with the body, in the frame of the normal at mid-contact.
struct Outcome {
  double normal, tangential;  ///< after: outward normal and tangential (+t = n rotated by +90 degrees)
  double normal_in, tangential_in;  ///< the same components of the velocity before
  std::uint64_t obstacle_collisions, wall_collisions;
};
Outcome impact(DemStep& dem, const core::Obstacle& body) {
  const double u0 = dem.parcels().u()[0], v0 = dem.parcels().v()[0];
  double angle_in = 0.0, angle_out = 0.0;
  bool touched = false;
  for (int n = 0; n < 2000000; ++n) {
    dem.step(dem.timeStep());
    const bool now = !dem.contacts().empty();
    const double angle = std::atan2(dem.parcels().y()[0] - body.y, dem.parcels().x()[0] - body.x);
    if (now && !touched) angle_in = angle;
    if (touched && !now) {
      angle_out = angle;
      break;
    }
    touched = touched || now;
  }
  const double mid = 0.5 * (angle_in + angle_out), nx = std::cos(mid), ny = std::sin(mid);
  const double u = dem.parcels().u()[0], v = dem.parcels().v()[0];
  return {u * nx + v * ny, -u * ny + v * nx, u0 * nx + v0 * ny, -u0 * ny + v0 * nx,
          dem.counters().total_obstacle_collisions,
          dem.counters().total_wall_collisions};
}

core::Obstacle cylinder() { return core::Obstacle::circle(0.5 * SIDE, 0.5 * SIDE, D_CYL); }

TEST(ObstacleContact, HeadOnOnTheCylinderHasTheWallRestitution) {
  // As WallContact.WallRestitutionIsSeed001Value: e_w = 0.86 (both laws), bound 1 %.
  const double e_w = 0.86, v = 0.5;
  for (auto law : {0, 1}) {
    auto dem = bodyAndParticle(law ? test::hertzLaw(0.96) : test::linearLaw(0.96), cylinder(), M_PI, v, 0.0, 50.0);
    const Outcome o = impact(*dem, cylinder());
    EXPECT_NEAR(o.normal / v, e_w, 0.01 * e_w) << (law ? "hertz_mindlin" : "linear_spring_dashpot");
    EXPECT_NEAR(o.tangential, 0.0, 1e-9 * v);
    EXPECT_EQ(o.obstacle_collisions, 1u);  // counted as a body's contact, not a side wall's
    EXPECT_EQ(o.wall_collisions, 0u);
    RecordProperty(law ? "e_hertz" : "e_linear", std::to_string(o.normal / v));
  }
}

TEST(ObstacleContact, HeadOnOnARectangleFaceHasTheWallRestitution) {
  const core::Obstacle box = core::Obstacle::rectangle(0.5 * SIDE, 0.5 * SIDE, 20.0 * DIAMETER, 60.0 * DIAMETER);
  auto dem = bodyAndParticle(test::hertzLaw(0.96), box, 0.5 * M_PI, 0.5, 0.0, 50.0);  // onto the top face
  const Outcome o = impact(*dem, box);
  EXPECT_NEAR(o.normal / 0.5, 0.86, 0.01 * 0.86);
}

TEST(ObstacleContact, ObliqueSlidingImpactLosesTheCoulombImpulse) {
  // Gross sliding on a wall (m* = m): J_t = mu J_n with J_n = m (g_n + v_n'), so the centre's
  // tangential velocity drops by mu (g_n + v_n') while sliding throughout, which needs
  // g_t > (7/2) mu (1 + e) g_n (contact point: 1/m + R^2/I = 7/(2m)); here 1 > 0.33. Errors as in
  // ObliqueImpact.SlidingLimitTransfersCoulombImpulse (the dashpot's tensile tail carries no
  // friction, 2e-3; integration 2e-3) and the normal's turn, second order at mid-contact: 1 %.
  // The normal turns by 3.5e-3 rad over the contact; the components before and after are both
  // taken in the mid-contact frame, in which g_n and g_t differ from those set at the start by
  // g_t sin(1.75e-3) (1e-2 of the loss: first order, so it must not be left in).
  const double mu = 0.1, g_n = 0.5, g_t = 1.0;
  HertzMindlinParams p;  // e_w = 0.86 (seed 001 Table 1), mu at the wall
  p.wall_friction = mu;
  auto dem = bodyAndParticle(std::make_unique<HertzMindlin>(p), cylinder(), 0.3, g_n, g_t, 50.0);
  const Outcome o = impact(*dem, cylinder());
  EXPECT_NEAR(-o.normal / o.normal_in, 0.86, 0.01 * 0.86);  // normal and tangential are independent in Hertz-Mindlin
  const double expected = mu * (-o.normal_in + o.normal), measured = o.tangential_in - o.tangential;
  EXPECT_NEAR(measured, expected, 0.01 * expected);
  RecordProperty("tangential_loss_ratio", std::to_string(measured / expected));
}

/// Elastic (e = e_w = 1) JKR impact on the cylinder at speed v: still touching after 20 t_c.
bool sticksOnCylinder(double v, double gamma) {
  HertzMindlinParams p;
  p.restitution = p.wall_restitution = 1.0;
  p.friction = p.wall_friction = 0.0;
  p.surface_energy = gamma;
  auto dem = bodyAndParticle(std::make_unique<HertzMindlin>(p), cylinder(), M_PI, v, 0.0, 500.0);
  const double t_end = 1e-3 * DIAMETER / v + 20.0 * dem->contactDuration();
  while (dem->time() < t_end) dem->step(dem->timeStep());
  return !dem->contacts().empty();
}

TEST(ObstacleContact, JkrStickingVelocityOnTheCylinderIsTheWallValue) {
  // The reference of Jkr.ElasticStickingVelocityFromHysteresis for a sphere on a wall (m* = m,
  // R* = R): with no damping the only loss is the JKR hysteresis W = -int_{delta_c}^{0} F d delta
  // (Simpson, 2000 intervals), so the particle stays below v_s = sqrt(2 W / m). Bound 2 % as there
  // (the break resolved to one step); the cylinder's curvature, neglected by the model, would
  // move v_s by ~(4/3)(1/2) 1 % = 0.7 % (W ~ R*^{4/3}, JKR), which this test does not see.
  const double gamma = 0.05;
  HertzMindlinParams p;
  p.restitution = p.wall_restitution = 1.0;
  p.surface_energy = gamma;
  const HertzMindlin law(p);
  const PairProperties pair{test::particleMass(), R_P, Partner::Wall};
  const double expected = std::sqrt(2.0 * test::jkrHysteresisWork(law, pair) / pair.m_eff);
  const double measured =
      test::stickingVelocity([&](double v) { return sticksOnCylinder(v, gamma); }, expected, 1e-3);
  ASSERT_FALSE(std::isnan(measured)) << "[0.3, 3] v_s does not bracket the sticking velocity";
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  RecordProperty("vs_ratio", std::to_string(measured / expected));
  RecordProperty("vs", std::to_string(expected));
}

}  // namespace
}  // namespace riser::dem
