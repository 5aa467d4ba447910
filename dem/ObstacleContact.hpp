#pragma once
/// \file Sphere-obstacle contacts of the DEM path: where each sphere touches a body of
/// `geometry.obstacles`, as the overlap and normal that DemStep's wall contact takes.
///
/// A body is a wall of the same contact law as the sides (Partner::Wall: m* = m, R* = R, the
/// wall restitution and friction, JKR adhesion and `collision.wall_cohesion`): the surface
/// point nearest the centre (core::Obstacle::surface, the gas's geometry) plays the wall. The
/// curvature of a cylinder of diameter D changes R* of a sphere of radius R to R D/(D + 2R)
/// in the plane of the section and leaves it R along the axis; for seed 002 (R <= 10 um,
/// D = 2 mm) that is at most 1 % in one principal curvature, and is neglected (docs/cylinder-wake.md).
/// Each body has its own contact key (DemStep::OBSTACLE_KEY + index), so its tangential
/// spring persists as a wall's does.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "core/Obstacle.hpp"

namespace riser::dem {

/// The overlap of one sphere with one body, in the convention of DemStep's walls.
struct ObstacleTouch {
  double overlap = 0.0;      ///< r - (distance of the centre to the surface), m (> 0: pressed in)
  Eigen::Vector3d normal;    ///< unit vector from the sphere's centre into the body
};

class ObstacleContact {
 public:
  /// Most bodies one run may hold (each needs a contact key).
  static constexpr std::size_t MAX_OBSTACLES = 1024;

  /// Throws std::invalid_argument with more than MAX_OBSTACLES bodies.
  explicit ObstacleContact(std::vector<core::Obstacle> obstacles);

  std::size_t size() const { return m_obstacles.size(); }
  /// Sphere of radius r centred at (x, y) against body k.
  ObstacleTouch touch(std::size_t k, double x, double y, double r) const {
    const core::SurfaceQuery q = m_obstacles[k].surface(x, y);
    return {r - q.distance, Eigen::Vector3d(-q.nx, -q.ny, 0.0)};
  }

 private:
  std::vector<core::Obstacle> m_obstacles;
};

}  // namespace riser::dem
