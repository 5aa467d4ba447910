// Parcels and geometry.obstacles (issue #22): the shared surface query of core/Obstacle, the
// hard-sphere rebound of particles/ObstacleContacts (the side walls' seed 000 Eq. 17 with the
// body's normal), and that no parcel is placed, injected or left inside a body.

#include <gtest/gtest.h>

#include <cmath>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "core/Obstacle.hpp"
#include "core/Random.hpp"
#include "particles/ObstacleContacts.hpp"
#include "particles/ParticleBoundaries.hpp"

namespace riser::particles {
namespace {

constexpr double D_CYL = 2.0e-3;  // seed 002 cylinder
constexpr double D_P = 20.0e-6;   // seed 002's largest particle
constexpr double E_W = 0.7;

TEST(ObstacleSurface, CircleDistanceAndNormal) {
  const core::Obstacle c = core::Obstacle::circle(1.0, 2.0, 2.0);
  const core::SurfaceQuery q = c.surface(1.0 + 3.0 * 0.6, 2.0 + 3.0 * 0.8);
  EXPECT_NEAR(q.distance, 2.0, 1e-15);
  EXPECT_NEAR(q.nx, 0.6, 1e-15);
  EXPECT_NEAR(q.ny, 0.8, 1e-15);
  EXPECT_NEAR(c.surface(1.5, 2.0).distance, -0.5, 1e-15);
  EXPECT_DOUBLE_EQ(c.signedDistance(4.0, 2.0), c.surface(4.0, 2.0).distance);
}

TEST(ObstacleSurface, RectangleFaceCornerAndInside) {
  const core::Obstacle r = core::Obstacle::rectangle(0.0, 0.0, 4.0, 2.0);  // [-2, 2] x [-1, 1]
  const core::SurfaceQuery face = r.surface(0.5, -3.0);  // below the bottom face
  EXPECT_NEAR(face.distance, 2.0, 1e-15);
  EXPECT_EQ(face.nx, 0.0);
  EXPECT_EQ(face.ny, -1.0);
  const core::SurfaceQuery corner = r.surface(5.0, 5.0);  // beyond the corner (2, 1): (3, 4)
  EXPECT_NEAR(corner.distance, 5.0, 1e-15);
  EXPECT_NEAR(corner.nx, 0.6, 1e-15);
  EXPECT_NEAR(corner.ny, 0.8, 1e-15);
  const core::SurfaceQuery inside = r.surface(1.8, 0.1);  // nearest the right face
  EXPECT_NEAR(inside.distance, -0.2, 1e-15);
  EXPECT_EQ(inside.nx, 1.0);
  EXPECT_EQ(inside.ny, 0.0);
}

/// One parcel of the seed 002 size, its centre pressed `overshoot` into the contact distance
/// at the angle `angle` on the cylinder, moving with normal speed g_n (towards the body) and
/// tangential speed g_t; returns it after one ObstacleContacts::apply.
struct Rebound {
  double normal, tangential, distance, hits;
};
Rebound reboundAt(double angle, double g_n, double g_t, double overshoot) {
  const core::Obstacle cyl = core::Obstacle::circle(0.0, 0.0, D_CYL);
  ObstacleContacts contacts({cyl}, E_W);
  const double nx = std::cos(angle), ny = std::sin(angle), tx = -ny, ty = nx;
  const double rho = 0.5 * D_CYL + 0.5 * D_P - overshoot;
  Parcels p;
  p.add({.x = rho * nx, .y = rho * ny, .u = -g_n * nx + g_t * tx, .v = -g_n * ny + g_t * ty, .diameter = D_P,
         .density = 2500.0});
  const double hits = static_cast<double>(contacts.apply(p));
  const double u = p.u()[0], v = p.v()[0];
  return {u * nx + v * ny, u * tx + v * ty, cyl.signedDistance(p.x()[0], p.y()[0]), hits};
}

TEST(ObstacleContacts, HeadOnReboundHasTheWallRestitution) {
  // Seed 000 Eq. (17) along the normal: v_n -> -e_w v_n, exactly (one multiply); the overshoot
  // o = 1 um past the contact distance r is mirrored and scaled: the centre ends at r + e_w o.
  const Rebound r = reboundAt(0.0, 9.0, 0.0, 1e-6);
  EXPECT_EQ(r.hits, 1.0);
  EXPECT_NEAR(r.normal, E_W * 9.0, 1e-14 * 9.0);
  EXPECT_NEAR(r.tangential, 0.0, 1e-14 * 9.0);
  EXPECT_NEAR(r.distance, 0.5 * D_P + E_W * 1e-6, 1e-12 * D_CYL);
}

TEST(ObstacleContacts, ObliqueReboundKeepsTheTangentialVelocityAsTheSideWallsDo) {
  // The side walls are smooth (ParticleBoundaries: tangential components kept); a body is the
  // same wall: at 37 degrees on the cylinder, v_n -> -e_w v_n and v_t unchanged, to round-off.
  const double angle = 37.0 * M_PI / 180.0;
  const Rebound r = reboundAt(angle, 4.0, 3.0, 0.5e-6);
  EXPECT_NEAR(r.normal, E_W * 4.0, 1e-13);
  EXPECT_NEAR(r.tangential, 3.0, 1e-13);
  EXPECT_NEAR(r.distance, 0.5 * D_P + E_W * 0.5e-6, 1e-12 * D_CYL);
}

TEST(ObstacleContacts, SameRuleAsTheSideWall) {
  // The same parcel and overshoot at the side wall x = 0 (ParticleBoundaries) and on the left
  // face of a rectangle: identical normal velocity and overshoot (one model, found by one code).
  core::Grid grid = core::Grid::uniform(10, 10, 10e-3, 10e-3, D_P);
  core::Boundaries sides;
  sides.left.kind = sides.right.kind = core::BoundaryKind::Wall;
  sides.bottom.kind = sides.top.kind = core::BoundaryKind::Periodic;
  ParticleParams pp;
  pp.diameter = D_P;
  pp.wall_restitution = E_W;
  ParticleBoundaries walls(grid, sides, pp);
  Parcels at_wall;
  at_wall.add({.x = -0.3e-6, .y = 5e-3, .u = -2.0, .v = 1.0, .diameter = D_P, .density = 2500.0, .z = 0.5 * D_P});
  walls.apply(at_wall);
  // A rectangle whose left face is at x = 2 mm; the sphere centre r + 0.3 um inside the contact distance.
  const core::Obstacle box = core::Obstacle::rectangle(3e-3, 5e-3, 2e-3, 2e-3);
  ObstacleContacts contacts({box}, E_W);
  Parcels at_box;
  at_box.add({.x = 2e-3 - 0.5 * D_P + 0.3e-6, .y = 5e-3, .u = 2.0, .v = 1.0, .diameter = D_P, .density = 2500.0});
  ASSERT_EQ(contacts.apply(at_box), 1u);
  EXPECT_NEAR(at_box.u()[0], -at_wall.u()[0], 1e-15);
  EXPECT_NEAR(at_box.v()[0], at_wall.v()[0], 1e-15);
  EXPECT_NEAR(2e-3 - 0.5 * D_P - at_box.x()[0], at_wall.x()[0], 1e-15);
}

TEST(ObstacleContacts, NoParcelIsPlacedInjectedOrLeftInsideABody) {
  // 20000 parcels placed uniformly around a cylinder and a rectangle in a periodic box, then
  // 400 free-flight steps of 1 us at up to 10 m/s (10 um, half a diameter, per step) with the
  // rebound after each: none reaches into a body at any step, and none is lost.
  core::Grid grid = core::Grid::uniform(40, 40, 10e-3, 10e-3, D_P);
  grid.obstacles = {core::Obstacle::circle(3e-3, 5e-3, D_CYL), core::Obstacle::rectangle(7e-3, 5e-3, 1e-3, 3e-3)};
  const core::Boundaries sides = core::Boundaries::periodicBox();
  ParticleParams pp;
  pp.diameter = D_P;
  pp.wall_restitution = E_W;
  pp.real_per_parcel = 1.0;
  pp.initial.solids_fraction = 20000.0 * pp.volume() / grid.volume();
  pp.initial.granular_temperature = 25.0;  // sd 5 m/s
  ParticleBoundaries boundaries(grid, sides, pp);
  Parcels parcels;
  boundaries.placeInitial(parcels, 7);
  ASSERT_EQ(parcels.size(), 20000u);
  const auto inside = [&] {
    std::size_t n = 0;
    for (std::size_t k = 0; k < parcels.size(); ++k)
      n += core::overlapsObstacle(grid.obstacles, parcels.x()[k], parcels.y()[k], 0.5 * D_P * (1.0 - 1e-9));
    return n;
  };
  EXPECT_EQ(inside(), 0u);
  ObstacleContacts contacts(grid.obstacles, E_W);
  const double dt = 1e-6;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t k = 0; k < parcels.size(); ++k) {
      parcels.x()[k] += parcels.u()[k] * dt;
      parcels.y()[k] += parcels.v()[k] * dt;
    }
    boundaries.apply(parcels);
    contacts.apply(parcels);
    ASSERT_EQ(inside(), 0u) << "step " << step;
  }
  EXPECT_EQ(parcels.size(), 20000u);
  // The bodies were hit: a 2D Maxwellian gas of density n and mean speed <|v|> = 5 sqrt(pi/2)
  // m/s hits a unit of perimeter n <|v|>/pi times a second, i.e. 2.3e3 times on the 14.3 mm of
  // both perimeters (at r from the surfaces) in 400 us (2474 measured); more than 1000 asserted.
  EXPECT_GT(contacts.hits(), 1000u);
  RecordProperty("hits", std::to_string(contacts.hits()));
}

TEST(ObstacleContacts, InjectionSkipsABodyAtTheInlet) {
  // A body two cells above the bottom would leave the inlet band free; one reaching down to
  // the band (allowed for rectangles only at two cells, so here built directly) is skipped.
  core::Grid grid = core::Grid::uniform(10, 10, 10e-3, 10e-3, D_P);
  grid.obstacles = {core::Obstacle::rectangle(2.5e-3, 0.5e-3, 5e-3, 1e-3)};  // covers x < 5 mm of the band
  core::Boundaries sides;
  sides.left.kind = sides.right.kind = core::BoundaryKind::Wall;
  sides.bottom.kind = core::BoundaryKind::Inlet;
  sides.top.kind = core::BoundaryKind::Outlet;
  ParticleParams pp;
  pp.diameter = D_P;
  pp.real_per_parcel = 1.0;
  pp.inlet.enabled = true;
  pp.inlet.by_mass = false;
  pp.inlet.number_flux = 1e8;
  pp.inlet.velocity = 9.0;
  ParticleBoundaries boundaries(grid, sides, pp);
  Parcels parcels;
  for (std::uint64_t s = 0; s < 20; ++s) boundaries.inject(parcels, 1e-6, 3, s);
  ASSERT_GT(parcels.size(), 1000u);
  for (std::size_t k = 0; k < parcels.size(); ++k) ASSERT_GE(parcels.x()[k], 5e-3 + 0.5 * D_P);
}

}  // namespace
}  // namespace riser::particles
